//! The K&C rig's charts and sweeps as a user meets them: `kinematics.svg` is a page of small
//! multiples whose legends stand clear of every curve and whose tick labels are round numbers;
//! `--travel`, `--roll` and `--steer` set the rig's sweeps, and a sweep the rig cannot run is
//! refused with exit 2, naming the option, its value and what is allowed.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::Path;
use std::process::Command;

fn kingpin(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args)
        .output()
        .expect("run kingpin")
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The value of attribute `name` in the tag text `tag`.
fn attribute(tag: &str, name: &str) -> Option<f64> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    tag[start..].split('"').next()?.parse().ok()
}

/// One `<text>` of the SVG: where it is anchored, how, and what it says.
struct Label {
    x: f64,
    y: f64,
    anchor: String,
    text: String,
}

/// A point in the SVG's pixels.
type Xy = (f64, f64);

/// Every text, marker centre and line vertex the SVG draws.
fn parse(svg: &str) -> (Vec<Label>, Vec<Xy>, Vec<Vec<Xy>>) {
    let mut labels = Vec::new();
    for piece in svg.split("<text").skip(1) {
        let (tag, rest) = piece.split_once('>').unwrap();
        let text = rest.split("</text>").next().unwrap().trim().to_string();
        let anchor = tag
            .split("text-anchor=\"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .unwrap_or("")
            .to_string();
        labels.push(Label {
            x: attribute(tag, "x").unwrap(),
            y: attribute(tag, "y").unwrap(),
            anchor,
            text,
        });
    }
    let circles = svg
        .split("<circle")
        .skip(1)
        .map(|c| (attribute(c, "cx").unwrap(), attribute(c, "cy").unwrap()))
        .collect();
    let lines = svg
        .split("<polyline")
        .skip(1)
        .map(|p| {
            let points = p
                .split("points=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            points
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect();
    (labels, circles, lines)
}

/// Checks the page: `charts` titles, every legend entry's box (its sample and its text) free of
/// every data marker and line vertex, and every tick label a round number. Returns the legend
/// entries' texts.
fn check_page(path: &Path, charts: usize) -> Vec<String> {
    let svg = std::fs::read_to_string(path).expect("svg");
    let (labels, circles, lines) = parse(&svg);
    // Titles are the centred texts at the top of each panel's strip.
    let titles = labels
        .iter()
        .filter(|l| l.anchor == "middle" && l.y % 340.0 == 8.0)
        .count();
    assert_eq!(titles, charts, "{}: one title per chart", path.display());
    let legends: Vec<&Label> = labels
        .iter()
        .filter(|l| {
            l.anchor == "start" && (l.text.starts_with("design") || l.text.starts_with("baseline"))
        })
        .collect();
    assert!(
        legends.len() >= 2 * charts,
        "{} legend entries",
        legends.len()
    );
    // A legend's own sample: a marker 15 px left of its text, or a two-point stroke ending 6 px
    // before it, on its line.
    let sample = |x: f64, y: f64| {
        legends
            .iter()
            .any(|l| (l.y - y).abs() < 0.5 && (l.x - 15.0 - x).abs() < 0.5)
    };
    let data_markers: Vec<&(f64, f64)> = circles.iter().filter(|c| !sample(c.0, c.1)).collect();
    let data_lines: Vec<&Vec<(f64, f64)>> = lines
        .iter()
        .filter(|l| {
            !(l.len() == 2
                && l[0].1 == l[1].1
                && legends
                    .iter()
                    .any(|g| (g.y - l[0].1).abs() < 0.5 && (g.x - 6.0 - l[1].0).abs() < 0.5))
        })
        .collect();
    assert!(data_markers.len() > 20 * charts && data_lines.len() >= charts);
    let vertices: Vec<(f64, f64)> = data_markers
        .iter()
        .map(|c| **c)
        .chain(data_lines.iter().flat_map(|l| l.iter().copied()))
        .collect();
    for l in &legends {
        // The entry's box: its sample (24 px before the text) to the text's end, ±8 px; 7 px a
        // character over-estimates the 9.7 px font.
        let (x0, x1) = (l.x - 28.0, l.x + 7.0 * l.text.len() as f64);
        let (y0, y1) = (l.y - 8.0, l.y + 8.0);
        for &(x, y) in &vertices {
            assert!(
                !(x0..=x1).contains(&x) || !(y0..=y1).contains(&y),
                "{}: the legend \"{}\" at ({}, {}) covers a data point at ({x}, {y})",
                path.display(),
                l.text,
                l.x,
                l.y
            );
        }
    }
    // Tick labels: the right-anchored (y axis) and bottom-centred (x axis) numbers.
    let ticks: Vec<&Label> = labels
        .iter()
        .filter(|l| l.text.parse::<f64>().is_ok())
        .collect();
    assert!(ticks.len() > 8 * charts, "{} tick labels", ticks.len());
    for t in &ticks {
        let decimals = t.text.split('.').nth(1).map_or(0, str::len);
        assert!(
            !t.text.contains('e') && t.text != "-0" && decimals <= 4,
            "{}: tick label {:?} is not a round number",
            path.display(),
            t.text
        );
    }
    assert!(
        ticks.iter().any(|t| t.text == "0"),
        "a tick at zero reads 0"
    );
    legends.iter().map(|l| l.text.clone()).collect()
}

#[test]
fn the_rig_pages_are_small_multiples_with_their_legends_off_the_curves_and_round_ticks() {
    let dir = scratch("rig-charts");
    let out = dir.to_str().unwrap();
    let run = kingpin(&[
        "kinematics",
        "--set",
        "suspension.fl.tierod_outer.z=267 mm",
        "--out",
        out,
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let legends = check_page(&dir.join("kinematics.svg"), 25);
    // Pairs of corners are told apart by the corner; other pairs by the part of their names that
    // differs; one quantity by the car alone.
    for entry in [
        "design fl",
        "baseline fr",
        "design front",
        "baseline rear",
        "design total",
        "baseline bar",
        "design",
    ] {
        assert!(
            legends.iter().any(|l| l == entry),
            "no legend entry {entry:?}"
        );
    }
    check_page(&dir.join("compliance.svg"), 8);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_rig_sweeps_are_the_user_s_and_a_sweep_it_cannot_run_is_refused_by_name() {
    let dir = scratch("rig-sweeps");
    let out = dir.to_str().unwrap();
    let run = kingpin(&[
        "kinematics",
        "--travel",
        "-40:40:10",
        "--roll",
        "-2:2:0.5",
        "--steer",
        "-90:90:45",
        "--out",
        out,
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let mut reader = csv::Reader::from_path(dir.join("kinematics.csv")).expect("csv");
    let header = reader.headers().expect("header").clone();
    let (test, input) = (
        header.iter().position(|h| h == "test").unwrap(),
        header.iter().position(|h| h == "input").unwrap(),
    );
    let records: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    let inputs = |name: &str| -> Vec<f64> {
        records
            .iter()
            .filter(|r| &r[test] == name && &r[0] == "design")
            .map(|r| r[input].parse().unwrap())
            .collect()
    };
    let close = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    };
    assert!(close(
        &inputs("parallel_travel"),
        &[-40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0]
    ));
    assert!(close(
        &inputs("roll"),
        &[-2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0]
    ));
    assert!(close(&inputs("steer"), &[-90.0, -45.0, 0.0, 45.0, 90.0]));
    let _ = std::fs::remove_dir_all(&dir);

    let lock = {
        let run = kingpin(&["kinematics", "--steer", "-5000:5000:100", "--out", out]);
        assert_eq!(run.status.code(), Some(2));
        String::from_utf8_lossy(&run.stderr).to_string()
    };
    assert!(
        lock.contains("the rig's steer")
            && lock.contains("-5000 deg")
            && lock.contains("to the lock"),
        "{lock}"
    );
    for (option, value, says) in [
        ("--travel", "-80:80", "MIN:MAX:STEP, three numbers in mm"),
        (
            "--travel",
            "-80:80:abc",
            "MIN:MAX:STEP, three numbers in mm",
        ),
        ("--travel", "80:-80:5", "min is at most max"),
        ("--travel", "-80:80:0", "the step is positive"),
        ("--travel", "-80:80:-5", "the step is positive"),
        ("--travel", "-80:80:1e-6", "a sweep has at most 2001"),
        ("--travel", "nan:80:5", "each is a finite number"),
        ("--roll", "-4:4:0", "the step is positive"),
        ("--roll", "-4:inf:1", "each is a finite number"),
        ("--travel", "-900:0:100", "the corner cannot reach -900 mm"),
    ] {
        let run = kingpin(&["kinematics", option, value, "--out", out]);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{option} {value}: {err}");
        // A sweep is checked as given; one the car cannot reach, by the rig on the car.
        let named = if says.contains("cannot reach") {
            "the rig's travel".to_string()
        } else {
            format!("{option} {value}")
        };
        assert!(
            err.contains(&named) && err.contains(says),
            "{option} {value}: {err}"
        );
        assert!(
            !dir.join("kinematics.csv").exists(),
            "{option} {value} wrote a file"
        );
    }
}
