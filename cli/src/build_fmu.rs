//! `kingpin build-fmu` and `kingpin describe`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use fmi::FmiVersion;
use fmi::model_description::{from_info, utc_timestamp};
use kingpin::fmu::{documentation, model_info};

/// The compiled cdylib next to the running executable (cargo puts both in target/<profile>/).
fn default_library() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("cannot locate the kingpin executable")?;
    let dir = exe.parent().context("the executable has no directory")?;
    Ok(dir.join("libkingpin.so"))
}

/// Where `build-fmu` writes the FMU of `version` unless told.
pub fn default_out(version: FmiVersion) -> PathBuf {
    PathBuf::from(match version {
        FmiVersion::V2 => "target/fmu/kingpin.fmu",
        FmiVersion::V3 => "target/fmu/kingpin-fmi3.fmu",
    })
}

/// The FMI version of a `--fmi` argument (clap has bounded it to 2 or 3).
pub fn version(fmi: u8) -> FmiVersion {
    if fmi == 3 {
        FmiVersion::V3
    } else {
        FmiVersion::V2
    }
}

/// The start values of the vehicle file at `path` as the FMU ships them: numbers, booleans and
/// Enumeration item names by variable name.
fn start_values(path: &Path) -> Result<serde_json::Map<String, serde_json::Value>> {
    let mut map = serde_json::Map::new();
    for (name, value) in crate::vehicle_file::read(path)? {
        let json = match value {
            toml::Value::Float(v) => serde_json::Value::from(v),
            toml::Value::Integer(i) => serde_json::Value::from(i),
            toml::Value::Boolean(b) => serde_json::Value::from(b),
            toml::Value::String(s) => serde_json::Value::from(s),
            other => bail!(
                "{}: {name} = {other}: a start value is a number, a boolean or an Enumeration item",
                path.display()
            ),
        };
        map.insert(name, json);
    }
    Ok(map)
}

/// Package the FMU, with the start values of the vehicle file `vehicle` if given.
pub fn run(
    out: &Path,
    library: Option<PathBuf>,
    version: FmiVersion,
    vehicle: Option<&Path>,
) -> Result<()> {
    let library = match library {
        Some(l) => l,
        None => default_library()?,
    };
    if !library.is_file() {
        bail!(
            "{} not found: build it first with `cargo build --release` (or pass --library)",
            library.display()
        );
    }
    let values = vehicle.map(start_values).transpose()?;
    if let (Some(v), Some(map)) = (vehicle, &values) {
        // The car must assemble before an FMU ships it.
        let reals: Vec<(String, f64)> = map
            .iter()
            .filter(|(_, x)| x.is_number())
            .filter_map(|(n, x)| x.as_f64().map(|x| (n.clone(), x)))
            .collect();
        kingpin::fmu::vehicle_with(&reals)
            .map_err(anyhow::Error::msg)
            .and_then(|car| car.statics().map_err(|e| anyhow::anyhow!("{e}")))
            .with_context(|| format!("--vehicle {}", v.display()))?;
    }
    fmi::package::package(
        &model_info(),
        &library,
        &documentation(),
        out,
        version,
        values.as_ref(),
    )
    .map_err(|e| match vehicle {
        Some(v) => anyhow::anyhow!("--vehicle {}: {e}", v.display()),
        None => e.into(),
    })?;
    match vehicle {
        Some(v) => say!(
            "wrote {} (from {}), its start values the car of {}",
            out.display(),
            library.display(),
            v.display()
        )?,
        None => say!("wrote {} (from {})", out.display(), library.display())?,
    }
    Ok(())
}

/// Print the modelDescription.
pub fn describe(version: FmiVersion) -> Result<()> {
    let (info, at) = (model_info(), utc_timestamp());
    let xml = match version {
        FmiVersion::V3 => fmi::model_description::v3::from_info3(&info, &at)?.to_xml()?,
        FmiVersion::V2 => from_info(&info, &at).to_xml()?,
    };
    print!("{xml}");
    Ok(())
}
