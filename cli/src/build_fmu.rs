//! `kingpin build-fmu` and `kingpin describe`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use fmi::model_description::{from_info, utc_timestamp};
use kingpin::fmu::{documentation, model_info};

/// The compiled cdylib next to the running executable (cargo puts both in target/<profile>/).
fn default_library() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("cannot locate the kingpin executable")?;
    let dir = exe.parent().context("the executable has no directory")?;
    Ok(dir.join("libkingpin.so"))
}

/// Package the FMU.
pub fn run(out: &Path, library: Option<PathBuf>) -> Result<()> {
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
    fmi::package::package(&model_info(), &library, &documentation(), out)?;
    say!("wrote {} (from {})", out.display(), library.display())?;
    Ok(())
}

/// Print the modelDescription.
pub fn describe(version: u8) -> Result<()> {
    let (info, at) = (model_info(), utc_timestamp());
    let xml = if version == 3 {
        fmi::model_description::v3::from_info3(&info, &at)?.to_xml()?
    } else {
        from_info(&info, &at).to_xml()?
    };
    print!("{xml}");
    Ok(())
}
