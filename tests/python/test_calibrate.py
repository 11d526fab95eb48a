"""`kingpin calibrate` against an independent fit: the oscillator FMU's stiffness and damping
identified from a noisy free decay by kingpin, and by scipy's `least_squares` on the same FMU run in
FMPy, with the covariance (JᵀJ)⁻¹ of scipy's own Jacobian. The estimates must agree to 1e-6 relative
and the standard errors to 1 %."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy.optimize import least_squares

ROOT = pathlib.Path(__file__).resolve().parents[2]
TRUTH = {"stiffness": 40.0, "damping": 0.8}
START = {"stiffness": 30.0, "damping": 1.5}
SD = 1e-3  # sensor noise on the position, m
STEP, STOP = 0.05, 10.0


@pytest.fixture(scope="session")
def oscillator():
    path = pathlib.Path(os.environ.get("OSCILLATOR_FMU", ROOT / "target/fmu/oscillator.fmu"))
    assert path.is_file(), f"{path} missing: scripts/test packages it before pytest runs"
    return str(path)


def decay(fmu, stiffness, damping):
    result = simulate_fmu(
        fmu,
        start_values={"stiffness": stiffness, "damping": damping, "initial_position": 0.1,
                      "excitation": 1},
        output=["position"], step_size=STEP, output_interval=STEP, stop_time=STOP,
    )
    return result["time"], result["position"]


def test_calibrate_agrees_with_scipy_least_squares_on_the_oscillator(oscillator, kingpin_bin, tmp_path):
    t, x = decay(oscillator, **TRUTH)
    assert len(t) == int(round(STOP / STEP)) + 1
    measured = x + SD * np.random.default_rng(0).standard_normal(len(x))
    table = tmp_path / "decay.csv"
    table.write_text("time [s],position [m]\n" + "".join(
        f"{a!r},{b!r}\n" for a, b in zip(t.tolist(), measured.tolist())))
    study = tmp_path / "calibrate.toml"
    study.write_text(f"""fmu = "{oscillator}"
[fit]
iterations = 50
[[parameter]]
name = "stiffness"
min = 10
max = 100
start = {START["stiffness"]}
[[parameter]]
name = "damping"
min = 0.1
max = 5
start = {START["damping"]}
[[test]]
name = "free decay"
measured = "{table}"
step = {STEP}
set = {{ excitation = "free", initial_position = 0.1 }}
[[test.signal]]
name = "position"
noise = {SD}
""")
    out = tmp_path / "out"
    run = subprocess.run([kingpin_bin, "calibrate", str(study), "--out", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    ours = json.loads((out / "calibration.json").read_text())

    names = ["stiffness", "damping"]

    def residuals(p):
        _, y = decay(oscillator, p[0], p[1])
        return (y - measured) / SD

    fit = least_squares(residuals, [START[n] for n in names], bounds=([10, 0.1], [100, 5]),
                        x_scale="jac", xtol=1e-14, ftol=1e-14, gtol=1e-14, diff_step=1e-7,
                        method="trf")
    assert fit.success, fit.message
    covariance = np.linalg.inv(fit.jac.T @ fit.jac)
    theirs_se = np.sqrt(np.diag(covariance))
    for j, name in enumerate(names):
        p = ours["parameters"][j]
        assert p["name"] == name
        print(f"{name}: kingpin {p['estimate']!r} ± {p['standard_error']:.6e}, scipy {fit.x[j]!r} ± "
              f"{theirs_se[j]:.6e}: estimates {abs(p['estimate'] / fit.x[j] - 1):.2e} apart, "
              f"standard errors {abs(p['standard_error'] / theirs_se[j] - 1):.2e}")
        np.testing.assert_allclose(p["estimate"], fit.x[j], rtol=1e-6, err_msg=name)
        np.testing.assert_allclose(p["standard_error"], theirs_se[j], rtol=0.01, err_msg=name)
        # The truth near the estimate (one noise draw: a sanity check; cli/tests/calibrate.rs
        # checks the intervals' coverage over 20 draws).
        assert abs(p["estimate"] - TRUTH[name]) < 4 * p["standard_error"], (name, p)
    rho = covariance[0, 1] / (theirs_se[0] * theirs_se[1])
    np.testing.assert_allclose(ours["correlation"][0][1], rho, atol=0.01)
    assert ours["flags"] == [], ours["flags"]
