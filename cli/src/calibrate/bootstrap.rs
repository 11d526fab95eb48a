//! `[fit] bootstrap = N`: the moving-block residual bootstrap of the best fit
//! (`optimise::bootstrap`), each measured signal of a test or rig one segment of blocks, the priors
//! kept; its spread against the linearised standard errors, for calibration.json, the printed
//! table, the warnings and the report.

use std::fmt::Write as _;
use std::ops::Range;
use std::sync::atomic::Ordering;

use anyhow::{Result, anyhow};
use optimise::bootstrap::{self, Spread};
use optimise::least_squares::FitError;
use serde_json::{Value, json};

use super::Outcome;
use super::check::Checked;
use super::residuals::Model;

/// A bootstrap's spread disagreeing with the linearised standard error by more than this factor
/// either way is flagged: the linearisation does not describe the fit there.
const DISAGREE: f64 = 1.5;

/// The bootstrap's result, as the outputs read it.
pub struct Replicates {
    /// Replicates drawn.
    pub replicates: usize,
    /// Of those, fits that ran out of iterations (left out).
    pub unconverged: usize,
    /// Each segment's label, residual count and block length.
    pub segments: Vec<(String, usize, usize)>,
    /// Per parameter, over the converged replicates.
    pub spreads: Vec<Spread>,
    /// FMU runs of the bootstrap.
    pub runs: usize,
}

/// The residual ranges of every measured signal, in the order the model writes them, labelled
/// "source: signal".
fn segments(s: &Checked) -> Vec<(String, Range<usize>)> {
    let tests = s.tests.iter().flat_map(|t| {
        t.signals
            .iter()
            .map(move |g| (format!("{}: {}", t.name, g.name), g.samples.len()))
    });
    let rigs = s.rigs.iter().flat_map(|r| {
        r.signals
            .iter()
            .map(move |g| (format!("{}: {}", r.name, g.name), g.rows.len()))
    });
    let mut k = 0;
    tests
        .chain(rigs)
        .map(|(label, n)| {
            k += n;
            (label, k - n..k)
        })
        .collect()
}

/// Run `replicates` refits of the outcome's best fit.
pub fn run(model: &Model, o: &Outcome, replicates: usize) -> Result<Replicates> {
    let s = &model.study;
    let (lower, upper, settings) = super::fit_problem(s);
    let labelled = segments(s);
    let ranges: Vec<Range<usize>> = labelled.iter().map(|(_, r)| r.clone()).collect();
    let before = model.runs.load(Ordering::Relaxed);
    let mut done = 0;
    let mut progress = |k: usize| {
        done = k;
        if k % 10 == 0 || k == replicates {
            let _ = say!("bootstrap: {k} of {replicates} replicates refitted");
        }
    };
    let b = bootstrap::bootstrap(
        model,
        &o.best,
        &ranges,
        &lower,
        &upper,
        &settings,
        replicates,
        s.seed,
        &mut progress,
    )
    .map_err(|e| {
        let runs = model.runs.load(Ordering::Relaxed);
        match (e, optimise::interrupt::received()) {
            (_, Some(signal)) => anyhow!(
                "stopped by {signal} in bootstrap replicate {} of {replicates} after {runs} runs; nothing written",
                done + 1
            ),
            (FitError::Residuals(e), None) => {
                e.context(format!("bootstrap replicate {} of {replicates}", done + 1))
            }
            (FitError::Problem(text), None) => anyhow!("bootstrap: {text}"),
        }
    })?;
    let spreads = b.spreads().ok_or_else(|| {
        anyhow!(
            "bootstrap: {} of {replicates} replicates ran out of fit.iterations = {}; raise it",
            b.unconverged,
            s.fit.iterations
        )
    })?;
    Ok(Replicates {
        replicates,
        unconverged: b.unconverged,
        segments: labelled
            .into_iter()
            .zip(&b.blocks)
            .map(|((label, r), &block)| (label, r.len(), block))
            .collect(),
        spreads,
        runs: model.runs.load(Ordering::Relaxed) - before,
    })
}

/// The bootstrap's spread over the linearised standard error of each parameter.
fn ratios(b: &Replicates, o: &Outcome) -> Vec<f64> {
    b.spreads
        .iter()
        .zip(&o.uncertainty.standard_errors)
        .map(|(s, se)| s.sd / se)
        .collect()
}

/// Its warnings: a parameter whose bootstrap spread disagrees with its linearised standard error,
/// replicates that did not converge.
pub fn flags(s: &Checked, o: &Outcome, b: &Replicates) -> Vec<String> {
    let mut flags: Vec<String> = s
        .parameters
        .iter()
        .zip(ratios(b, o))
        .filter(|(_, r)| !(1.0 / DISAGREE..=DISAGREE).contains(r))
        .map(|(p, r)| {
            format!(
                "bootstrap: {}'s refits spread {r:.2} times its linearised standard error; the linearised interval does not describe this fit, read the bootstrap's",
                p.name
            )
        })
        .collect();
    if b.unconverged * 10 > b.replicates {
        flags.push(format!(
            "bootstrap: {} of {} replicates ran out of fit.iterations (left out of its spread)",
            b.unconverged, b.replicates
        ));
    }
    flags
}

/// calibration.json's `bootstrap`.
pub fn json(s: &Checked, o: &Outcome, b: &Replicates) -> Value {
    json!({
        "method": "moving-block residual bootstrap, refits from the estimate",
        "replicates": b.replicates,
        "unconverged": b.unconverged,
        "seed": s.seed,
        "runs": b.runs,
        "segments": b.segments.iter().map(|(label, n, block)| json!({
            "signal": label, "residuals": n, "block": block,
        })).collect::<Vec<_>>(),
        "parameters": s.parameters.iter().zip(&b.spreads).zip(ratios(b, o)).map(|((p, sp), r)| json!({
            "name": p.name,
            "sd": sp.sd,
            "interval_95": [sp.interval.0, sp.interval.1],
            "sd_over_standard_error": r,
        })).collect::<Vec<_>>(),
    })
}

/// The rows printed and shown in the report: name, display unit, bootstrap sd, percentile
/// interval (display units) and the ratio to the linearised standard error.
fn rows(s: &Checked, o: &Outcome, b: &Replicates) -> Vec<[String; 5]> {
    s.parameters
        .iter()
        .zip(&b.spreads)
        .zip(ratios(b, o))
        .map(|((p, sp), r)| {
            let f = p.display.1;
            [
                p.name.clone(),
                p.display.0.clone(),
                format!("{:.4e}", sp.sd / f),
                format!("[{:.6}, {:.6}]", sp.interval.0 / f, sp.interval.1 / f),
                format!("{r:.3}"),
            ]
        })
        .collect()
}

/// The table on standard output.
pub fn print(s: &Checked, o: &Outcome, b: &Replicates) -> Result<()> {
    say!(
        "bootstrap ({} replicates, {} converged, blocks of {}):",
        b.replicates,
        b.replicates - b.unconverged,
        b.segments
            .iter()
            .map(|(_, _, block)| block.to_string())
            .collect::<Vec<_>>()
            .join("/")
    )?;
    say!(
        "  {:<36} {:>9} {:>12} {:>27} {:>8}",
        "parameter",
        "unit",
        "sd",
        "95 % percentile interval",
        "sd / se"
    )?;
    for [name, unit, sd, interval, ratio] in rows(s, o, b) {
        say!("  {name:<36} {unit:>9} {sd:>12} {interval:>27} {ratio:>8}")?;
    }
    Ok(())
}

/// The report's section.
pub fn html(s: &Checked, o: &Outcome, b: &Replicates, escape: &dyn Fn(&str) -> String) -> String {
    let mut h = format!(
        "<h2>Bootstrap</h2><p>{} refits from the estimate with each signal's residuals resampled in blocks ({} converged); their spread against the linearised standard error.</p>\
         <table><tr><th>parameter</th><th>unit</th><th>sd</th><th>95 % percentile interval</th><th>sd / se</th></tr>",
        b.replicates,
        b.replicates - b.unconverged
    );
    for row in rows(s, o, b) {
        h.push_str("<tr>");
        for cell in row {
            let _ = write!(h, "<td>{}</td>", escape(&cell));
        }
        h.push_str("</tr>");
    }
    h.push_str("</table>");
    h
}
