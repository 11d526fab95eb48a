//! A study checked against the FMU's modelDescription before anything runs: every name, unit,
//! range, law, window, limit and size. Each refusal names the field, its value and what is allowed.

use fmi::model_description::{ModelDescription, RealXml, ScalarVariable};
use fmi::variables::{Causality, Variability};

use super::StudyError;
use super::reducers::Reducer;
use super::schema::{
    DEFAULT_STEP, Law, Study, correlation_factor, discrete_values, finite, limits, shown,
};
use super::start_value::{in_range, known, start_value};
use super::units::{Expected, Quantity, expected};

impl Study {
    /// Check names against the FMU and every number and size against what is allowed; nothing has
    /// been simulated yet. The message names the field, its value and what is allowed.
    pub fn check(&self, md: &ModelDescription) -> Result<(), StudyError> {
        let md = &self.with_starts(md)?;
        let fail = |m: String| Err(StudyError::new(m));
        self.check_algorithm()?;
        if self.design.is_empty() {
            return fail("design: the study needs at least one [[design]] variable".into());
        }
        if self.objective.is_empty() {
            return fail("objective: the study needs at least one [[objective]]".into());
        }
        self.check_designs(md)?;
        self.check_noise()?;
        self.check_laws(md)?;
        correlation_factor(self)?;
        self.check_load_cases(md)?;
        self.check_terms(md)?;
        if let Some(r) = &self.nsga2.reference_point {
            if r.len() != self.objective.len() {
                return fail(format!(
                    "nsga2.reference_point: {} values for {} objectives",
                    r.len(),
                    self.objective.len()
                ));
            }
            for (k, x) in r.iter().enumerate() {
                finite(&format!("nsga2.reference_point[{k}]"), *x, "finite", true)?;
            }
        }
        let runs = self.runs();
        if runs > limits::RUNS {
            return fail(format!(
                "the study asks for {runs:.3e} FMU runs (population × generations × samples × noise repeats × load cases, the parents again when re-estimated); at most {:.0e}",
                limits::RUNS
            ));
        }
        Ok(())
    }

    /// Each design variable: a settable Real parameter, listed once, its bounds in its unit and
    /// range, and the variables it links of the same dimension and in their ranges.
    fn check_designs(&self, md: &ModelDescription) -> Result<(), StudyError> {
        let fail = |m: String| Err(StudyError::new(m));
        for (i, d) in self.design.iter().enumerate() {
            let field = format!("design[{i}] ({})", shown(&d.name));
            let (_, real) = real_parameter(md, &format!("design[{i}].name"), &d.name)?;
            let earlier = |name: &String| {
                self.design[..i]
                    .iter()
                    .any(|e| &e.name == name || e.sets(name))
            };
            if earlier(&d.name) || d.sets(&d.name) {
                return fail(format!("{field}: listed twice"));
            }
            let unit = expected(md, real);
            let mut linked = Vec::new();
            for (j, (list, name, sign)) in d.linked().enumerate() {
                let k = j - if sign < 0.0 { d.also.len() } else { 0 };
                let at = format!("design[{i}].{list}[{k}] ({})", shown(name));
                let other = real_parameter(md, &format!("design[{i}].{list}[{k}]"), name)?.1;
                if earlier(name) || d.linked().take(j).any(|(_, n, _)| n == name) {
                    return fail(format!("{at}: listed twice"));
                }
                if sign < 0.0 && !(name.ends_with(".y") && d.name.ends_with(".y")) {
                    return fail(format!(
                        "{at}: also_mirror negates a lateral coordinate (a name ending in .y) for its mirror image; {} and {} are not both one: link them with also",
                        shown(&d.name),
                        shown(name)
                    ));
                }
                let theirs = expected(md, other);
                let dimension =
                    |e: &Option<super::units::Expected>| e.as_ref().map(|e| e.dimension);
                if !d.also_any_unit && dimension(&theirs) != dimension(&unit) {
                    let name_of = |r: &RealXml| r.unit.clone().unwrap_or_else(|| "1".into());
                    return fail(format!(
                        "{at}: its unit {} is not of the dimension of {}'s {}; linking variables of different dimensions is almost surely a mistake (set also_any_unit = true to link them anyway)",
                        name_of(other),
                        shown(&d.name),
                        name_of(real)
                    ));
                }
                linked.push((at, other, sign));
            }
            let (lo, hi) = (
                d.min.si_as(&format!("{field}.min"), unit.as_ref())?,
                d.max.si_as(&format!("{field}.max"), unit.as_ref())?,
            );
            if lo >= hi {
                return fail(format!("{field}: min {lo} is not below max {hi}"));
            }
            in_range(md, &format!("{field}.min"), lo, real)?;
            in_range(md, &format!("{field}.max"), hi, real)?;
            for (at, r, sign) in linked {
                in_range(md, &format!("{field}.min, for {at}"), sign * lo, r)?;
                in_range(md, &format!("{field}.max, for {at}"), sign * hi, r)?;
            }
        }
        Ok(())
    }

    /// Each uncertain parameter's and noise factor's law: one law, in the variable's unit, with
    /// positive spreads and ordered bounds.
    fn check_laws(&self, md: &ModelDescription) -> Result<(), StudyError> {
        let fail = |m: String| Err(StudyError::new(m));
        let tables = [("uncertain", &self.uncertain), ("noise", &self.noise)];
        for (table, (i, u)) in tables
            .iter()
            .flat_map(|(table, list)| list.iter().enumerate().map(move |e| (*table, e)))
        {
            let field = format!("{table}[{i}] ({})", shown(&u.name));
            let list = if table == "noise" {
                &self.noise
            } else {
                &self.uncertain
            };
            if list[..i].iter().any(|e| e.name == u.name) {
                return fail(format!("{field}: listed twice"));
            }
            if let Some(d) = &u.discrete_uniform {
                discrete_values(md, &field, &u.name, d)?;
                if u.normal.is_some()
                    || u.uniform.is_some()
                    || u.lognormal.is_some()
                    || u.truncated_normal.is_some()
                {
                    return fail(format!("{field}: give exactly one law"));
                }
                continue;
            }
            let (_, real) = real_parameter(md, &format!("{table}[{i}].name"), &u.name)?;
            let (law, d) = u.law(&field)?;
            let unit = expected(md, real);
            let q = |x: &Option<Quantity>, what: &str| {
                x.as_ref()
                    .map(|v| v.si_as(&format!("{field}.{}.{what}", law.name()), unit.as_ref()))
                    .transpose()
            };
            // A lognormal's sd is that of the logarithm: a fraction.
            let fraction = Expected::dimensionless();
            let sd = match law {
                Law::Lognormal => {
                    d.sd.as_ref()
                        .map(|v| v.si_as(&format!("{field}.lognormal.sd"), Some(&fraction)))
                        .transpose()?
                }
                _ => q(&d.sd, "sd")?,
            };
            let (mean, sd, min, max, half) = (
                q(&d.mean, "mean")?,
                sd,
                q(&d.min, "min")?,
                q(&d.max, "max")?,
                q(&d.half_width, "half_width")?,
            );
            let at = |what: &str| format!("{field}.{}.{what}", law.name());
            if let Some(sd) = sd {
                finite(&at("sd"), sd, "a positive standard deviation", sd > 0.0)?;
            }
            if let Some(h) = half {
                finite(&at("half_width"), h, "a positive half width", h > 0.0)?;
            }
            if let (Some(lo), Some(hi)) = (min, max) {
                if lo >= hi {
                    return fail(format!("{field}: min {lo} is not below max {hi}"));
                }
            }
            if law == Law::Lognormal {
                if let Some(m) = mean {
                    finite(&at("mean"), m, "a positive median", m > 0.0)?;
                }
            }
        }
        Ok(())
    }

    /// Each load case: a unique name, its times, grid, tolerance and time limit, and settable
    /// start values.
    fn check_load_cases(&self, md: &ModelDescription) -> Result<(), StudyError> {
        let fail = |m: String| Err(StudyError::new(m));
        let cases: Vec<&str> = self.load_case.iter().map(|c| c.name.as_str()).collect();
        if cases.is_empty() {
            return fail("load_case: the study needs at least one [[load_case]]".into());
        }
        for (i, c) in self.load_case.iter().enumerate() {
            let field = format!("load_case[{i}] ({})", shown(&c.name));
            if c.name.trim().is_empty() {
                return fail(format!("load_case[{i}].name: empty"));
            }
            if !(c.stop_time.is_finite() && c.stop_time > 0.0) {
                return fail(format!(
                    "{field}.stop_time: {} is not a positive finite time",
                    c.stop_time
                ));
            }
            let step = c.step.unwrap_or(DEFAULT_STEP.min(c.stop_time));
            if !(step.is_finite() && step > 0.0 && step <= c.stop_time) {
                return fail(format!(
                    "{field}.step: {step} is not within (0, stop_time = {}]",
                    c.stop_time
                ));
            }
            if c.stop_time / step > limits::STEPS {
                return fail(format!(
                    "{field}: stop_time / step = {:.3e} communication steps; at most {:.0e} per run",
                    c.stop_time / step,
                    limits::STEPS
                ));
            }
            if let Some(tol) = c.tolerance {
                finite(
                    &format!("{field}.tolerance"),
                    tol,
                    &format!("a number in [{:e}, 1)", limits::TOLERANCE),
                    (limits::TOLERANCE..1.0).contains(&tol),
                )?;
            }
            if let Some(limit) = c.time_limit {
                finite(
                    &format!("{field}.time_limit"),
                    limit,
                    "a positive number of seconds",
                    limit > 0.0,
                )?;
            }
            if cases[..i].contains(&c.name.as_str()) {
                return fail(format!(
                    "load_case[{i}].name: \"{}\" names an earlier load case too",
                    shown(&c.name)
                ));
            }
            for (name, value) in &c.set {
                let at = format!("load_case[{i}] ({}).set.{}", shown(&c.name), shown(name));
                known(md, &format!("load_case[{i}].set"), name)?;
                start_value(md, name, value, &at)?;
            }
        }
        Ok(())
    }

    /// Each objective and constraint: its load case, window, output and the signals its reducer
    /// needs, its statistic and its limits.
    fn check_terms(&self, md: &ModelDescription) -> Result<(), StudyError> {
        let fail = |m: String| Err(StudyError::new(m));
        let cases: Vec<&str> = self.load_case.iter().map(|c| c.name.as_str()).collect();
        let check_term = |kind: &str,
                          i: usize,
                          case: &str,
                          output: &str,
                          reduce: Reducer,
                          (reference, sideslip): (Option<&str>, Option<&str>),
                          window: (Option<f64>, Option<f64>)|
         -> Result<(), StudyError> {
            let Some(load_case) = self.load_case.iter().find(|c| c.name == case) else {
                return fail(format!(
                    "{kind}[{i}].load_case: no load case \"{}\" (the study has {})",
                    shown(case),
                    cases.join(", ")
                ));
            };
            let stop = load_case.stop_time;
            for (what, at) in [("from", window.0), ("to", window.1)] {
                if let Some(x) = at {
                    finite(
                        &format!("{kind}[{i}].{what}"),
                        x,
                        &format!("a time within the load case's 0 to {stop} s"),
                        (0.0..=stop).contains(&x),
                    )?;
                }
            }
            if let (Some(a), Some(b)) = window {
                if a >= b {
                    return fail(format!(
                        "{kind}[{i}]: the window from {a} s to {b} s is empty: from must be below to"
                    ));
                }
            }
            let v = known(md, &format!("{kind}[{i}].output"), output)?;
            if v.real.is_none() {
                return fail(format!(
                    "{kind}[{i}].output: \"{output}\" is {}; a reducer needs a Real variable",
                    v.type_name()
                ));
            }
            match (reduce.needs_sideslip(), sideslip) {
                (true, None) => {
                    return fail(format!(
                        "{kind}[{i}].sideslip: reduce = \"tb\" multiplies the yaw rate's peak time by the steady sideslip angle: name it (e.g. sideslip = \"handling.sideslip\")"
                    ));
                }
                (false, Some(b)) => {
                    return fail(format!(
                        "{kind}[{i}].sideslip: \"{}\" is only used by tb, not by \"{reduce}\"",
                        shown(b)
                    ));
                }
                (true, Some(b)) => {
                    let v = known(md, &format!("{kind}[{i}].sideslip"), b)?;
                    if v.real.is_none() {
                        return fail(format!(
                            "{kind}[{i}].sideslip: \"{}\" is {}; the sideslip signal must be a Real variable",
                            shown(b),
                            v.type_name()
                        ));
                    }
                }
                (false, None) => {}
            }
            match (reduce.needs_reference(), reference) {
                (true, None) if reduce == Reducer::Gradient => fail(format!(
                    "{kind}[{i}].reference: reduce = \"gradient\" is a slope against another signal: name it (e.g. reference = \"handling.lateral_acceleration\")"
                )),
                (true, None) => fail(format!(
                    "{kind}[{i}].reference: reduce = \"{reduce}\" measures a response to an input: name the input signal (e.g. reference = \"steering.wheel_angle_applied\")"
                )),
                (false, Some(r)) => fail(format!(
                    "{kind}[{i}].reference: \"{}\" is only used by response_time, peak_time, overshoot, tb and gradient, not by \"{reduce}\"",
                    shown(r)
                )),
                (true, Some(r)) => {
                    let v = known(md, &format!("{kind}[{i}].reference"), r)?;
                    if v.real.is_none() {
                        return fail(format!(
                            "{kind}[{i}].reference: \"{}\" is {}; the reference signal must be a Real variable",
                            shown(r),
                            v.type_name()
                        ));
                    }
                    Ok(())
                }
                (false, None) => Ok(()),
            }
        };
        for (i, o) in self.objective.iter().enumerate() {
            check_term(
                "objective",
                i,
                &o.load_case,
                &o.output,
                o.reduce,
                (o.reference.as_deref(), o.sideslip.as_deref()),
                (o.from, o.to),
            )?;
            o.statistic.check(&format!("objective[{i}].statistic"))?;
        }
        for (i, c) in self.constraint.iter().enumerate() {
            check_term(
                "constraint",
                i,
                &c.load_case,
                &c.output,
                c.reduce,
                (c.reference.as_deref(), c.sideslip.as_deref()),
                (c.from, c.to),
            )?;
            c.statistic.check(&format!("constraint[{i}].statistic"))?;
            for (what, limit) in [("min", c.min), ("max", c.max)] {
                if let Some(x) = limit {
                    finite(
                        &format!("constraint[{i}].{what}"),
                        x,
                        "a finite limit",
                        true,
                    )?;
                }
            }
            match (c.min, c.max) {
                (None, None) => return fail(format!("constraint[{i}]: give max, min or both")),
                (Some(lo), Some(hi)) if lo > hi => {
                    return fail(format!(
                        "constraint[{i}]: min {lo} is above max {hi}: no design could satisfy it"
                    ));
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// The FMU runs the optimisation asks for (the validation comes on top): the initial
    /// population, then per generation its offspring (and, re-estimating, its parents again), each
    /// on every sample, noise draw and load case.
    pub fn runs(&self) -> f64 {
        let n = &self.nsga2;
        let per_generation = if self.sampling.reestimate_parents {
            2.0
        } else {
            1.0
        };
        let designs =
            n.population as f64 * (1.0 + per_generation * (n.generations as f64 - 1.0).max(0.0));
        // `repeats` is 1 without noise factors (`check_noise` refuses more).
        let repeats = self.sampling.repeats as f64;
        designs * self.sampling.samples as f64 * repeats * self.load_case.len() as f64
    }

    /// The noise table against the rest: a variable is the product's (a design variable or
    /// `[[uncertain]]`) or the test's (`[[noise]]`), never both; `sampling.repeats` is in
    /// 1..=[`limits::REPEATS`] and above 1 only with noise to repeat.
    fn check_noise(&self) -> Result<(), StudyError> {
        let fail = |m: String| Err(StudyError::new(m));
        let repeats = self.sampling.repeats;
        if !(1..=limits::REPEATS).contains(&repeats) {
            return fail(format!(
                "sampling.repeats: {repeats} noise draws per sample; give 1 to {}",
                limits::REPEATS
            ));
        }
        if repeats > 1 && self.noise.is_empty() {
            return fail(format!(
                "sampling.repeats: {repeats} repeats noise draws, but the study has no [[noise]]; add the test's noise factors (e.g. road.seed) or remove repeats"
            ));
        }
        for (i, n) in self.noise.iter().enumerate() {
            let field = format!("noise[{i}] ({})", shown(&n.name));
            if self.uncertain.iter().any(|u| u.name == n.name) {
                return fail(format!(
                    "{field}: also an [[uncertain]] parameter; a variable varies with the product (uncertain) or with the test (noise), not both"
                ));
            }
            if let Some(d) = self
                .design
                .iter()
                .position(|d| d.name == n.name || d.sets(&n.name))
            {
                return fail(format!(
                    "{field}: set by design[{d}]; a design variable cannot be the test's noise"
                ));
            }
        }
        Ok(())
    }

    /// The algorithm's and the sampling's settings, which need no FMU.
    pub fn check_algorithm(&self) -> Result<(), StudyError> {
        let fail = |m: String| Err(StudyError::new(m));
        let n = &self.nsga2;
        super::run::settings(self)
            .check()
            .map_err(|e| StudyError::new(format!("nsga2.{e}")))?;
        if n.population.saturating_mul(n.generations) > limits::EVALUATIONS {
            return fail(format!(
                "nsga2: population × generations = {} evaluations; at most {} (each is kept for evaluations.csv and the checkpoint)",
                n.population.saturating_mul(n.generations),
                limits::EVALUATIONS
            ));
        }
        let s = &self.sampling;
        for (what, count) in [
            ("sampling.samples", s.samples),
            ("sampling.validation_samples", s.validation_samples),
        ] {
            if !(1..=limits::SAMPLES).contains(&count) {
                return fail(format!(
                    "{what}: {count} is not within 1 … {}",
                    limits::SAMPLES
                ));
            }
        }
        Ok(())
    }
}

/// A Real parameter of the FMU that may be given a start value: the only kind a design variable or
/// an uncertain parameter can be.
fn real_parameter<'m>(
    md: &'m ModelDescription,
    field: &str,
    name: &str,
) -> Result<(&'m ScalarVariable, &'m RealXml), StudyError> {
    let v = known(md, field, name)?;
    let Some(real) = v.real.as_ref() else {
        return Err(StudyError::new(format!(
            "{field}: \"{name}\" is {}; it must be a Real parameter (discrete_uniform draws Integer and Enumeration parameters)",
            v.type_name()
        )));
    };
    if v.causality != Causality::Parameter || v.variability == Variability::Constant {
        return Err(StudyError::new(format!(
            "{field}: \"{name}\" has causality {:?} and variability {:?}; it must be a Real parameter (fixed or tunable) the FMU lets you set",
            v.causality, v.variability
        )));
    }
    Ok((v, real))
}
