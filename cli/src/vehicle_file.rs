//! A vehicle file: one car as a TOML table of an FMU's start values by name, shared by
//! `kingpin kinematics --vehicle` and `kingpin simulate --vehicle`.
//!
//! Names are the FMU's variable names, written as dotted keys or as nested tables (both
//! `suspension.fl.strut_stiffness = 49000.0` and `[suspension.fl] strut_stiffness = 49000.0`);
//! values are in the variable's SI unit: numbers for Real and Integer variables, an item name for
//! an Enumeration, `true`/`false` for a Boolean. The file is read with a size limit and flattened
//! here; the command that applies the values checks each name and range against the FMU.

use std::path::Path;

use anyhow::{Context, Result, bail};

/// The largest vehicle file read, bytes: a car is a few hundred values.
const MAX_BYTES: u64 = 1 << 20;

/// One start value of a vehicle file.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number (Real or Integer variable).
    Number(f64),
    /// An Enumeration item or String value.
    Text(String),
    /// A Boolean.
    Flag(bool),
}

impl Value {
    /// The value as `kingpin simulate --set` writes it (a number's shortest exact decimal: an
    /// integral one without a fraction, as an Integer variable reads it).
    pub fn assignment(&self) -> String {
        match self {
            Value::Number(v) => format!("{v}"),
            Value::Text(t) => t.clone(),
            Value::Flag(b) => b.to_string(),
        }
    }
}

/// The start values of the vehicle file at `path`, by dotted name, in the file's order of keys
/// (sorted within each table). Errors name the file, the key and what is allowed.
pub fn read(path: &Path) -> Result<Vec<(String, Value)>> {
    let text = fmi::files::read_text(path, "a vehicle file", MAX_BYTES)?;
    let table: toml::Table = text
        .parse()
        .with_context(|| format!("{}: not a TOML vehicle file", path.display()))?;
    let mut out = Vec::new();
    flatten(path, "", &table, &mut out)?;
    if out.is_empty() {
        bail!("{}: holds no start values", path.display());
    }
    Ok(out)
}

/// The numeric values of the vehicle file at `path` (a kingpin car's Real parameters), refusing
/// any other kind of value by name.
pub fn read_numbers(path: &Path) -> Result<Vec<(String, f64)>> {
    read(path)?
        .into_iter()
        .map(|(name, value)| match value {
            Value::Number(v) => Ok((name, v)),
            other => bail!(
                "{}: {name} = {}: a car's parameters are numbers in SI units",
                path.display(),
                other.assignment()
            ),
        })
        .collect()
}

fn flatten(
    path: &Path,
    prefix: &str,
    table: &toml::Table,
    out: &mut Vec<(String, Value)>,
) -> Result<()> {
    for (key, value) in table {
        let name = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        let leaf = match value {
            toml::Value::Table(t) => {
                flatten(path, &name, t, out)?;
                continue;
            }
            toml::Value::Float(v) if v.is_finite() => Value::Number(*v),
            toml::Value::Float(v) => {
                bail!("{}: {name} = {v} is not a finite number", path.display())
            }
            // Integers as large as an f64 holds exactly: beyond that the value is not what it says.
            toml::Value::Integer(i) if i.unsigned_abs() <= 1 << 53 => Value::Number(*i as f64),
            toml::Value::Integer(i) => bail!(
                "{}: {name} = {i} is beyond ±2^53, where a number is no longer exact",
                path.display()
            ),
            toml::Value::Boolean(b) => Value::Flag(*b),
            toml::Value::String(s) => Value::Text(s.clone()),
            toml::Value::Array(_) | toml::Value::Datetime(_) => bail!(
                "{}: {name} is {}; a start value is a number, a string or a boolean",
                path.display(),
                value.type_str()
            ),
        };
        out.push((name, leaf));
    }
    Ok(())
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
        let (a, b) = (read(&a).unwrap(), read(&b).unwrap());
        assert_eq!(a, b);
        assert_eq!(
            a[0],
            (
                "suspension.fl.strut_stiffness".into(),
                Value::Number(49000.0)
            )
        );
    }

    #[test]
    fn what_is_not_a_start_value_is_refused_by_name() {
        for (text, says) in [
            ("a = [1, 2]", "a is array"),
            ("a.b = 1979-05-27", "a.b is datetime"),
            ("a = nan", "a = NaN is not a finite number"),
            ("a = 9007199254740993", "beyond"),
            ("a = ", "not a TOML vehicle file"),
            ("", "holds no start values"),
        ] {
            let e = read(&file("bad.toml", text)).expect_err(text).to_string();
            let chain = format!("{e} {:?}", read(&file("bad.toml", text)).err());
            assert!(chain.contains(says), "{text}: {chain}");
        }
        let e = read_numbers(&file("text.toml", "manoeuvre = \"iso7401_step\""))
            .expect_err("text")
            .to_string();
        assert!(e.contains("manoeuvre = iso7401_step"), "{e}");
    }
}
