//! Reading a front axle's hardpoint table (docs/hardpoints.md): an Adams Car subsystem file's
//! `[HARDPOINT]` block, a plain CSV, or a kingpin vehicle file, each turned into named points in
//! ISO 8855 vehicle axes (x forward, y left, z up) and metres, with the side each point is for.
//! Nothing here knows the FMU: `crate::hardpoints` maps the names onto its parameters.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Result, bail};

/// Which corner a row of a table gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Side {
    /// The left corner's point; the right one is its mirror image (Adams' `left/right`).
    Both,
    /// The left corner only.
    Left,
    /// The right corner only.
    Right,
    /// A point on the centre plane (Adams' `single`).
    Single,
}

impl Side {
    /// The word a table writes for it.
    pub fn word(self) -> &'static str {
        match self {
            Side::Both => "left/right",
            Side::Left => "left",
            Side::Right => "right",
            Side::Single => "single",
        }
    }
}

/// A hardpoint table: point name (lower case, without Adams' `hpl_`/`hpr_`/`hps_` prefix) and
/// side, to its position in ISO 8855 axes, m.
pub type Table = BTreeMap<(String, Side), [f64; 3]>;

/// The axes a table is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axes {
    /// ISO 8855: x forward, y left, z up.
    Iso8855,
    /// Adams Car's global axes: x rearward, y to the right, z up.
    Adams,
}

impl Axes {
    fn convert(self, p: [f64; 3]) -> [f64; 3] {
        match self {
            Axes::Iso8855 => p,
            Axes::Adams => [-p[0], -p[1], p[2]],
        }
    }
}

/// The number in `text` (quotes allowed), refused by name where it is not a finite number.
fn number(text: &str, at: &str) -> Result<f64> {
    let t = text.trim().trim_matches(|c| c == '\'' || c == '"');
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => bail!("{at}: {v} is not a finite number"),
        Err(_) => bail!("{at}: \"{}\" is not a number", shorten(t)),
    }
}

/// At most 40 characters of `text`, for messages.
fn shorten(text: &str) -> String {
    let mut s: String = text.chars().take(40).collect();
    if s.len() < text.len() {
        s.push('…');
    }
    s
}

/// A symmetry word as Adams writes it.
fn side(word: &str, at: &str) -> Result<Side> {
    match word.to_ascii_lowercase().as_str() {
        "left/right" | "left_right" | "both" => Ok(Side::Both),
        "left" => Ok(Side::Left),
        "right" => Ok(Side::Right),
        "single" | "centre" | "center" => Ok(Side::Single),
        other => bail!(
            "{at}: symmetry \"{}\" is not one of left/right, left, right, single",
            shorten(other)
        ),
    }
}

/// A name with Adams' older side prefix (`hpl_`, `hpr_`, `hps_`) split off.
fn prefixed(name: &str) -> (String, Option<Side>) {
    let lower = name.to_ascii_lowercase();
    for (prefix, side) in [
        ("hpl_", Side::Both),
        ("hpr_", Side::Right),
        ("hps_", Side::Single),
    ] {
        if let Some(rest) = lower.strip_prefix(prefix) {
            return (rest.to_string(), Some(side));
        }
    }
    (lower, None)
}

/// Insert one row, refusing a point given twice.
fn insert(table: &mut Table, name: String, side: Side, at: [f64; 3], row: &str) -> Result<()> {
    if name.is_empty() {
        bail!("{row}: the point has no name");
    }
    let key = (name, side);
    if table.contains_key(&key) {
        bail!("{row}: {} ({}) is given twice", key.0, key.1.word());
    }
    table.insert(key, at);
    Ok(())
}

/// The length unit of an Adams file's `[UNITS]` block (`LENGTH = 'mm'`), as units per metre (a
/// divisor, so that a millimetre table divides exactly as the preset's decimals do); mm if absent.
fn adams_length_unit(text: &str) -> Result<f64> {
    let mut in_units = false;
    for (n, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.starts_with('[') {
            in_units = t.eq_ignore_ascii_case("[units]");
            continue;
        }
        let lower = t.to_ascii_lowercase();
        if in_units && lower.starts_with("length") {
            let value = lower
                .split_once('=')
                .map(|(_, v)| v.trim().trim_matches(|c| c == '\'' || c == '"'))
                .unwrap_or("");
            return match value {
                "mm" | "millimeter" | "millimetre" => Ok(1000.0),
                "cm" | "centimeter" | "centimetre" => Ok(100.0),
                "meter" | "metre" | "m" => Ok(1.0),
                "inch" | "in" => Ok(1.0 / 0.0254),
                other => bail!(
                    "line {}: LENGTH = '{}' is not a length unit this reader knows (mm, cm, meter, inch)",
                    n + 1,
                    shorten(other)
                ),
            };
        }
    }
    Ok(1000.0)
}

/// The `[HARDPOINT]` block of an Adams Car subsystem (or template) file: rows of
/// `'name' 'symmetry' x y z` in the order its `{…}` header line gives, or `'hpl_name' x y z`;
/// `$` starts a comment. Coordinates in the `[UNITS]` block's length (mm if absent), Adams axes.
pub fn read_adams(text: &str) -> Result<Table> {
    let unit = adams_length_unit(text)?;
    let mut table = Table::new();
    let mut in_block = false;
    let mut found = false;
    let mut columns: Option<Vec<String>> = None;
    for (n, line) in text.lines().enumerate() {
        let row = format!("line {}", n + 1);
        let t = line.split('$').next().unwrap_or("").trim();
        if t.is_empty() {
            continue;
        }
        if t.starts_with('[') {
            in_block = t.eq_ignore_ascii_case("[hardpoint]");
            found |= in_block;
            columns = None;
            continue;
        }
        if !in_block {
            continue;
        }
        if let Some(header) = t.strip_prefix('{') {
            columns = Some(
                header
                    .trim_end_matches('}')
                    .split_whitespace()
                    .map(|c| c.to_ascii_lowercase())
                    .collect(),
            );
            continue;
        }
        let tokens: Vec<&str> = t
            .split_whitespace()
            .map(|w| w.trim_matches(|c| c == '\'' || c == '"'))
            .collect();
        let order: Vec<String> = match &columns {
            Some(c) => c.clone(),
            None if tokens.len() == 5 => ["hardpoint_name", "symmetry", "x", "y", "z"]
                .map(String::from)
                .to_vec(),
            None => ["hardpoint_name", "x", "y", "z"].map(String::from).to_vec(),
        };
        if tokens.len() != order.len() {
            bail!(
                "{row}: {} fields where the block's columns are {} ({})",
                tokens.len(),
                order.len(),
                order.join(" ")
            );
        }
        let field = |want: &[&str]| {
            order
                .iter()
                .position(|c| want.contains(&c.as_str()))
                .map(|i| tokens[i])
        };
        let Some(name) = field(&["hardpoint_name", "name"]) else {
            bail!("{row}: the block's header names no hardpoint_name column");
        };
        let mut at = [0.0; 3];
        for (k, axis) in [["x_value", "x"], ["y_value", "y"], ["z_value", "z"]]
            .iter()
            .enumerate()
        {
            let Some(value) = field(axis) else {
                bail!("{row}: the block's header names no {} column", axis[0]);
            };
            at[k] = number(value, &format!("{row}, {name} {}", axis[1]))? / unit;
        }
        let (name, implied) = prefixed(name);
        let side = match (field(&["symmetry"]), implied) {
            (Some(word), _) => side(word, &row)?,
            (None, Some(s)) => s,
            (None, None) => {
                bail!("{row}: {name} has neither a symmetry column nor an hpl_/hpr_/hps_ prefix")
            }
        };
        insert(&mut table, name, side, Axes::Adams.convert(at), &row)?;
    }
    if !found {
        bail!("no [HARDPOINT] block: an Adams Car subsystem file lists its hardpoints there");
    }
    Ok(table)
}

/// A CSV table: a first line `# axes = iso8855` or `# axes = adams`, then the header
/// `name,x,y,z,side` (mm; side left/right, left, right or single) and one row per point.
pub fn read_csv(text: &str) -> Result<Table> {
    let first = text.lines().next().unwrap_or("").trim();
    let axes = match first
        .strip_prefix('#')
        .and_then(|r| r.split_once('='))
        .filter(|(k, _)| k.trim().eq_ignore_ascii_case("axes"))
        .map(|(_, v)| v.trim().to_ascii_lowercase())
        .as_deref()
    {
        Some("iso8855") | Some("iso 8855") => Axes::Iso8855,
        Some("adams") => Axes::Adams,
        _ => bail!(
            "line 1 is \"{}\": a CSV hardpoint table says its axes first, \"# axes = iso8855\" (x forward, y left) or \"# axes = adams\" (x rearward, y right)",
            shorten(first)
        ),
    };
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header: Vec<String> = reader
        .headers()?
        .iter()
        .map(|h| h.to_ascii_lowercase())
        .collect();
    if header != ["name", "x", "y", "z", "side"] {
        bail!(
            "the header is \"{}\": a CSV hardpoint table has the columns name,x,y,z,side (mm)",
            shorten(&header.join(","))
        );
    }
    let mut table = Table::new();
    for record in reader.records() {
        let record = record?;
        let row = format!("line {}", record.position().map_or(0, |p| p.line()));
        let name = record.get(0).unwrap_or("");
        let mut at = [0.0; 3];
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            at[k] = number(
                record.get(k + 1).unwrap_or(""),
                &format!("{row}, {name} {axis}"),
            )? / 1000.0;
        }
        let (name, _) = prefixed(name);
        let side = side(record.get(4).unwrap_or(""), &row)?;
        insert(&mut table, name, side, axes.convert(at), &row)?;
    }
    Ok(table)
}

/// A kingpin vehicle file's front hardpoints (`suspension.fl.lca_front.x = 0.161`, …, SI): each
/// corner's points as given, nothing mirrored. The file's other values are left to it.
pub fn read_vehicle(values: &[(String, f64)]) -> Table {
    let mut table = Table::new();
    for (name, value) in values {
        let parts: Vec<&str> = name.split('.').collect();
        if let [
            "suspension",
            corner @ ("fl" | "fr"),
            point,
            axis @ ("x" | "y" | "z"),
        ] = parts[..]
        {
            let side = if corner == "fl" {
                Side::Left
            } else {
                Side::Right
            };
            let k = ["x", "y", "z"].iter().position(|a| *a == axis).unwrap_or(0);
            table
                .entry((point.to_string(), side))
                .or_insert([f64::NAN; 3])[k] = *value;
        }
    }
    table
}

/// Where a table came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// An Adams Car `[HARDPOINT]` block.
    Adams,
    /// A CSV.
    Csv,
    /// A kingpin vehicle file, with all its values (SI) by name.
    Vehicle(Vec<(String, f64)>),
}

impl Source {
    /// The format's name, for messages and the written file's header.
    pub fn label(&self) -> &'static str {
        match self {
            Source::Adams => "Adams Car hardpoint block",
            Source::Csv => "CSV",
            Source::Vehicle(_) => "kingpin vehicle file",
        }
    }
}

/// The table at `path`, its format from the extension: `.csv`, `.toml`, else an Adams file (a
/// byte-order mark, as spreadsheet exports write one, is skipped).
pub fn read(path: &Path, text: &str) -> Result<(Table, Source)> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
    {
        Some(e) if e == "csv" => Ok((read_csv(text)?, Source::Csv)),
        Some(e) if e == "toml" => {
            let shown = path.display().to_string();
            let values = crate::vehicle_file::numbers(
                optimise::study::starts::parse(text, &shown)?,
                &shown,
            )?;
            Ok((read_vehicle(&values), Source::Vehicle(values)))
        }
        _ => Ok((read_adams(text)?, Source::Adams)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_adams_block_reads_in_its_header_s_order_and_converts_the_axes() {
        let text = "[UNITS]\n LENGTH = 'mm'\n$----\n[HARDPOINT]\n{symmetry hardpoint_name x_value y_value z_value}\n'left/right' 'lca_front' -161.0 -320.9 236.4 $ a comment\n'single' 'rack_house' 0 0 300\n";
        let t = read_adams(text).unwrap_or_else(|e| panic!("{e}"));
        let p = t[&("lca_front".to_string(), Side::Both)];
        let want = [0.161, 0.3209, 0.2364];
        assert!((0..3).all(|k| (p[k] - want[k]).abs() < 1e-15), "{p:?}");
        assert!(t.contains_key(&("rack_house".to_string(), Side::Single)));
    }

    #[test]
    fn older_prefixed_names_say_their_side() {
        let t = read_adams(
            "[HARDPOINT]\n'hpl_top_mount' 11.1 -539.6 836.4\n'hpr_top_mount' 12 539 836\n",
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert!(t.contains_key(&("top_mount".to_string(), Side::Both)));
        assert_eq!(t[&("top_mount".to_string(), Side::Right)][1], -0.539);
    }

    #[test]
    fn a_byte_order_mark_and_windows_line_ends_are_read() {
        let text = "\u{feff}# axes = iso8855\r\nname,x,y,z,side\r\nlca_front,161,320.9,236.4,left/right\r\n";
        let (t, _) = read(Path::new("t.csv"), text).unwrap_or_else(|e| panic!("{e}"));
        assert!(t.contains_key(&("lca_front".to_string(), Side::Both)));
        let text = "\u{feff}[HARDPOINT]\r\n'hpl_lca_front' -161 -320.9 236.4\r\n";
        let (t, _) = read(Path::new("t.sub"), text).unwrap_or_else(|e| panic!("{e}"));
        assert!(t.contains_key(&("lca_front".to_string(), Side::Both)));
    }

    #[test]
    fn a_csv_must_say_its_axes() {
        let body = "name,x,y,z,side\nlca_front,161,320.9,236.4,left/right\n";
        assert!(read_csv(body).is_err());
        let t = read_csv(&format!("# axes = iso8855\n{body}")).unwrap_or_else(|e| panic!("{e}"));
        let p = t[&("lca_front".to_string(), Side::Both)];
        assert!(
            (p[1] - 0.3209).abs() < 1e-15 && (p[2] - 0.2364).abs() < 1e-15,
            "{p:?}"
        );
        let t = read_csv(&format!("# axes = adams\n{body}")).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(t[&("lca_front".to_string(), Side::Both)][0], -0.161);
    }
}
