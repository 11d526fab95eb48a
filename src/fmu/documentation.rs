//! The FMU's documentation page beyond the variable table: the model, its manoeuvres (from the
//! `manoeuvre` enumeration) and the solver, as HTML for `documentation/index.html`.

use fmi::documentation::escape;

use super::variables::enumeration_types;

/// Extra HTML for the FMU's documentation page; the manoeuvre list comes from the enumeration.
pub fn documentation() -> String {
    let manoeuvres: Vec<String> = enumeration_types()
        .into_iter()
        .filter(|e| e.name == "Manoeuvre")
        .flat_map(|e| e.items)
        .map(|(name, value, description)| {
            let (name, description) = (escape(&name), escape(&description));
            format!("<li>{value} <code>{name}</code>: {description}</li>")
        })
        .collect();
    format!(
        r#"<h2>Model</h2>
<p>Coupled full-vehicle model: body heave, pitch and roll; Macpherson front corners as rigid 3-D
mechanisms from their hardpoints (vehicle axes, ISO 8855), the control-arm rotation as coordinate, with
compliant bushings, top mounts and rack mount; twist-beam rear; driver seat;
lateral and yaw motion on the same roll (seed Appendix 4); the steering axis lifting the car and
returning the wheel (seed Appendix 3); a tie-rod and rack linkage from its hardpoints, steered by angle
or by torque; ISO 8608 road.</p>
<h2>Manoeuvres</h2>
<p><code>manoeuvre</code> selects (the default is iso7401_step):</p>
<ul>
{}
</ul>
<p>Their settings are the <code>manoeuvre.*</code> parameters; closed-loop ones use a preview driver
(<code>manoeuvre.driver_preview</code>, <code>manoeuvre.driver_gain</code>).</p>
<pre>fmpy simulate kingpin.fmu --start-values manoeuvre 6 --stop-time 9 --show-plot
fmpy simulate kingpin.fmu --start-values manoeuvre 8 road.class 4 --stop-time 10</pre>
<h2>Solver</h2>
<p><code>solver.method</code> = tsit5 (the default) integrates with Tsitouras' 5(4) pair, dopri5 with
Dormand-Prince's (the pair of ode45 and SciPy's RK45), at the
tolerance the importer gives with the experiment (fmi2SetupExperiment, fmi3EnterInitializationMode;
the DefaultExperiment's 1e-6 when none is), steps up to
<code>solver.max_step</code> chosen by its error control, not by the communication points: they land on
the manoeuvre's events (steering ramp and sine starts and ends, the release) and may pass a communication
point, where the state is the pair's fourth-order continuous extension; rk4 uses the fixed step
<code>solver.step</code>, landing on each communication point. So results do not depend on the
communication step or on the importer's clock rounding; the road is a function of
<code>road.seed</code> and <code>path.distance</code> only. A communication step that would need more than
<code>solver.max_steps</code> internal steps returns fmi2Error with a message.</p>
<p>The model diverging (roll over, spin, a wheel far into the ground, non-finite state) makes fmi2DoStep
return fmi2Discard with a message naming the quantity and the time.</p>"#,
        manoeuvres.join("\n")
    )
}
