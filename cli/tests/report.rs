//! `report.html` in a real browser: a small study's report, with a sensitivity table beside it, is
//! opened from a file:// URL in headless Chromium with the network disabled; the rendered DOM must
//! hold every panel and one point per front member in every front panel, and no script error; a
//! screenshot is taken and its size checked. A second test: the file names no web address but the
//! SVG namespace (an identifier, never fetched), and the browser fetched nothing for it. Chromium is Debian's (`.ci/run` installs it); without
//! it the test says so and passes, except under CI, where its absence fails.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn kingpin(args: &[&str]) {
    let out = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args)
        .output()
        .expect("run kingpin");
    assert!(
        out.status.success(),
        "kingpin {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A fresh folder `name` with the small study optimised into `out/`: (the folder, the study file,
/// the output folder).
fn optimised(name: &str) -> (PathBuf, String, PathBuf) {
    let dir = std::env::temp_dir().join(format!("kingpin-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    let study = dir.join("study.toml");
    std::fs::write(&study, common::study(common::SMALL_STUDY)).expect("study");
    let out = dir.join("out");
    let study = study.display().to_string();
    kingpin(&["optimise", &study, "--out", out.to_str().unwrap()]);
    (dir, study, out)
}

/// The K&C section as the browser drew it: one chart per rig chart, each legend entry (its sample
/// and its text, about 6 px a character at 11 px) clear of every vertex of every curve, and every
/// tick label a round number.
fn kinematics_layout(html: &str) {
    let section = html
        .split("id=\"kinematics-panels\"")
        .nth(1)
        .and_then(|s| s.split("id=\"compliance-table\"").next())
        .expect("the K&C panels");
    let number = |tag: &str, name: &str| -> f64 {
        tag.split(&format!(" {name}=\""))
            .nth(1)
            .and_then(|s| s.split('"').next())
            .and_then(|v| v.parse().ok())
            .unwrap_or(f64::NAN)
    };
    let charts: Vec<&str> = section.split("<svg").skip(1).collect();
    assert_eq!(charts.len(), 25, "one panel per rig chart");
    for chart in charts {
        let mut legends = Vec::new();
        for g in chart.split("<g class=\"legend\">").skip(1) {
            let text = g.split("<text").nth(1).expect("legend text");
            let (tag, rest) = text.split_once('>').expect("tag");
            let label = rest.split('<').next().unwrap_or("");
            legends.push((number(tag, "x"), number(tag, "y"), label.len()));
        }
        assert!(legends.len() >= 2, "a legend in every chart: {chart:.300}");
        let mut vertices = Vec::new();
        for path in chart.split("<path d=\"").skip(1) {
            let (d, rest) = path.split_once('"').expect("d");
            if !rest.contains("class=\"line") || d.contains(" h16") {
                continue;
            }
            for xy in d.split(['M', 'L', ' ']).filter(|p| !p.is_empty()) {
                let (x, y) = xy.split_once(',').expect("x,y");
                vertices.push((x.parse::<f64>().unwrap(), y.parse::<f64>().unwrap()));
            }
        }
        assert!(vertices.len() > 20, "the curves are drawn");
        for &(lx, ly, len) in &legends {
            for &(x, y) in &vertices {
                let inside = (lx - 22.0..=lx + 6.0 * len as f64).contains(&x)
                    && (ly - 12.0..=ly + 4.0).contains(&y);
                assert!(
                    !inside,
                    "a legend at ({lx}, {ly}) covers a curve at ({x}, {y})"
                );
            }
        }
        for text in chart.split("<text").skip(1) {
            let label = text
                .split_once('>')
                .map_or("", |t| t.1)
                .split('<')
                .next()
                .unwrap_or("");
            if label.parse::<f64>().is_ok() {
                assert!(
                    !label.contains('e') && label != "-0",
                    "tick label {label:?}"
                );
            }
        }
    }
}

#[test]
fn the_report_makes_no_network_request() {
    if !common::have_chromium() {
        return;
    }
    let (dir, _, out) = optimised("report-net");
    let page = out.join("report.html");
    let text = std::fs::read_to_string(&page).expect("report.html");
    // No web address in the file but the SVG namespace, no external script, style or font.
    let stripped = text.replace("http://www.w3.org/2000/svg", "");
    for what in [
        "http://",
        "https://",
        "//cdn",
        "<link",
        "@import",
        "<script src",
        "url(",
    ] {
        assert!(!stripped.contains(what), "report.html names {what}");
    }
    // With the network disabled the page still draws, and the browser fetched nothing for it.
    let dom = common::chromium(&dir.join("profile"), &["--dump-dom"], &page);
    let html = String::from_utf8_lossy(&dom.stdout);
    assert!(
        html.contains("data-status=\"ok\""),
        "{}",
        String::from_utf8_lossy(&dom.stderr)
    );
    assert!(
        html.contains("data-resources=\"0\""),
        "the page fetched something"
    );
}

#[test]
fn the_report_renders_every_panel_and_point_in_chromium_offline() {
    if !common::have_chromium() {
        return;
    }
    let (dir, study, out) = optimised("report");
    let (s, o) = (study.as_str(), out.to_str().unwrap());
    kingpin(&["sensitivity", s, "--samples", "24", "--out", o]);
    kingpin(&["report", o]);
    let page = out.join("report.html");
    let text = std::fs::read_to_string(&page).expect("report.html");

    let front = csv::Reader::from_path(out.join("pareto.csv"))
        .expect("pareto")
        .records()
        .count();
    let objectives = 2;
    let dom = common::chromium(&dir.join("profile"), &["--dump-dom"], &page);
    let html = String::from_utf8_lossy(&dom.stdout);
    let log = String::from_utf8_lossy(&dom.stderr);
    assert!(dom.status.success(), "{log}");
    assert!(
        html.contains("data-status=\"ok\""),
        "the scripts did not finish: {log}"
    );
    assert!(!log.contains("Uncaught"), "a script error: {log}");
    assert!(html.contains("<div id=\"errors\"></div>"), "{html}");
    for id in [
        "front",
        "parallel",
        "convergence",
        "validation",
        "selected",
        "metrics",
        "histories",
        "kinematics",
        "kinematics-panels",
        "kinematics-summary-table",
        "compliance-table",
        "sensitivity",
        "footer",
    ] {
        assert!(html.contains(&format!("id=\"{id}\"")), "no panel {id}");
    }
    assert!(
        html.contains("lateral force compliance steer") && html.contains("deg/100 N m"),
        "the compliance gradients are in the kinematics section"
    );
    assert!(
        html.contains("bump steer (toe-in)") && html.contains("deg/100 mm"),
        "the summary of the design position is in the kinematics section"
    );
    // The ISO 7401 step metrics of the selected design and the baseline, side by side, each with
    // its unit and the angles in degrees (the DOM as the browser built it).
    assert!(
        html.contains("step: test metrics (nominal run)</th><th>unit</th>")
            && html.contains("<td>yaw_rate.peak_time</td><td>s</td>")
            && html.contains("<td>yaw_rate.steady</td><td>deg/s</td>")
            && html.contains("<td>sideslip</td><td>deg</td>")
            && html.contains("<td>lateral_acceleration_gain</td><td>(m/s2)/deg</td>"),
        "{}",
        html.split("id=\"metrics\"")
            .nth(1)
            .unwrap_or("")
            .get(..1500)
            .unwrap_or("")
    );
    kinematics_layout(&html);
    let pairs = objectives * (objectives - 1) / 2;
    assert!(
        html.contains(&format!("data-points=\"{}\"", front * pairs)),
        "{front} front members, {pairs} panels: {}",
        html.split("data-points=")
            .nth(1)
            .unwrap_or("")
            .get(..12)
            .unwrap_or("")
    );
    for i in 0..front {
        assert!(
            html.contains(&format!("data-index=\"{i}\"")),
            "no point for member {i}"
        );
    }
    let attribute = |name: &str| {
        html.split(&format!("{name}=\""))
            .nth(1)
            .and_then(|s| s.split('"').next())
            .unwrap_or("?")
            .to_string()
    };
    // Timings are printed, never asserted.
    eprintln!(
        "report.html: {} bytes, open in {} ms (drawing {} ms)",
        text.len(),
        attribute("data-open-ms"),
        attribute("data-render-ms")
    );

    // Selecting a design (here through the link's #design=N, the same path as a click) moves the
    // highlight in every panel and fills the table with it.
    let last = front - 1;
    let chosen = common::chromium(
        &dir.join("profile"),
        &["--dump-dom"],
        Path::new(&format!("{}#design={last}", page.display())),
    );
    let chosen = String::from_utf8_lossy(&chosen.stdout);
    assert!(
        chosen.contains(&format!("<th>design {last}</th>")),
        "the table shows design {last}"
    );
    assert!(
        chosen.contains(&format!("class=\"member selected\" data-index=\"{last}\""))
            || chosen.contains(&format!("data-index=\"{last}\" class=\"member selected\"")),
        "the front point of design {last} is highlighted"
    );

    let shot = dir.join("report.png");
    let took = common::chromium(
        &dir.join("profile"),
        &[
            "--hide-scrollbars",
            "--window-size=1300,2400",
            &format!("--screenshot={}", shot.display()),
        ],
        &page,
    );
    assert!(
        took.status.success(),
        "{}",
        String::from_utf8_lossy(&took.stderr)
    );
    let png = std::fs::read(&shot).expect("screenshot");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
    assert_eq!((width, height), (1300, 2400));
    assert!(
        png.len() > 50_000,
        "a {} byte screenshot is a blank page",
        png.len()
    );
}

#[test]
fn report_refuses_a_folder_without_a_study() {
    let dir = std::env::temp_dir().join(format!("kingpin-report-empty-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let out = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .arg("report")
        .arg(&dir)
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("study.toml"), "{err}");
}
