//! A vehicle file for the commands that run one car: `kingpin kinematics --vehicle` and
//! `kingpin simulate --vehicle` read the same TOML of start values by name that a study names as
//! `vehicle = "car.toml"` (`optimise::study::starts`: dotted keys or nested tables, values in the
//! variable's unit, or quantities with a unit). Each command reads the values as its `--set` reads
//! them (`optimise::study::start_value`), against the FMU it drives.

use std::path::Path;

use anyhow::{Result, bail};

/// The start values of the vehicle file at `path`, by dotted name.
pub fn read(path: &Path) -> Result<Vec<(String, toml::Value)>> {
    let text = fmi::files::read_text(
        path,
        "a vehicle file",
        optimise::study::limits::VEHICLE_BYTES,
    )?;
    parse(&text, &path.display().to_string())
}

/// [`read`] of a vehicle file's text, named `origin` in messages.
pub fn parse(text: &str, origin: &str) -> Result<Vec<(String, toml::Value)>> {
    Ok(optimise::study::starts::parse(text, origin)?)
}

/// A start value as `kingpin simulate --set` reads it (a number's shortest exact decimal, so an
/// integral one reads as an Integer too).
pub fn assignment(value: &toml::Value) -> String {
    match value {
        toml::Value::Float(v) => format!("{v}"),
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// The start values `values` of the vehicle file `shown` as numbers, refusing any other kind of
/// value by name.
pub fn numbers(values: Vec<(String, toml::Value)>, shown: &str) -> Result<Vec<(String, f64)>> {
    values
        .into_iter()
        .map(|(name, value)| match value {
            toml::Value::Float(v) => Ok((name, v)),
            toml::Value::Integer(i) => Ok((name, i as f64)),
            other => bail!(
                "{shown}: {name} = {}: a car's parameters are numbers in SI units",
                assignment(&other)
            ),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, text: &str) -> std::path::PathBuf {
        let p = std::env::temp_dir().join(format!("kingpin-vehicle-{}-{name}", std::process::id()));
        std::fs::write(&p, text).unwrap_or_else(|e| panic!("{e}"));
        p
    }

    #[test]
    fn dotted_keys_and_tables_flatten_to_the_same_names() {
        let a = file(
            "a.toml",
            "suspension.fl.strut_stiffness = 49000.0\nvehicle.mass = 1100\n",
        );
        let b = file(
            "b.toml",
            "[suspension.fl]\nstrut_stiffness = 4.9e4\n[vehicle]\nmass = 1100.0\n",
        );
        let numbers = |p| numbers(read(p).unwrap(), "car").unwrap();
        let (a, b) = (numbers(&a), numbers(&b));
        assert_eq!(a, b);
        assert_eq!(a[0], ("suspension.fl.strut_stiffness".into(), 49000.0));
    }

    #[test]
    fn what_is_not_a_start_value_is_refused_by_name() {
        for (text, says) in [
            ("a = [1, 2]", "a is array"),
            ("a.b = 1979-05-27", "a.b is datetime"),
            ("a = nan", "a = NaN is not finite"),
            ("a = 9007199254740993", "beyond"),
            ("a = ", "not a TOML file of start values"),
            ("", "holds no start values"),
        ] {
            let e = format!("{:#}", read(&file("bad.toml", text)).expect_err(text));
            assert!(e.contains(says), "{text}: {e}");
        }
        let text = read(&file("text.toml", "manoeuvre = \"iso7401_step\"")).unwrap();
        let e = numbers(text, "text").expect_err("text").to_string();
        assert!(e.contains("manoeuvre = iso7401_step"), "{e}");
    }
}
