//! `kingpin hardpoints`: the Logan preset's hardpoint table, written as an Adams Car block (its own
//! axes) and as a CSV, becomes a vehicle file whose rig curves are the built-in preset's; hostile
//! tables are refused by name with exit code 2.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The preset's front-left hardpoints (docs/logan.md), ISO 8855 axes, mm.
const LOGAN: [(&str, [f64; 3]); 8] = [
    ("lca_front", [161.0, 320.9, 236.4]),
    ("lca_rear", [-139.0, 320.9, 236.4]),
    ("lca_outer", [11.0, 679.6, 205.0]),
    ("strut_lower", [11.0, 679.6, 205.0]),
    ("top_mount", [-11.1, 539.6, 836.4]),
    ("tierod_outer", [-129.0, 621.0, 296.4]),
    ("tierod_inner", [-129.0, 270.9, 312.9]),
    ("wheel_center", [0.0, 733.0, 295.0]),
];

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-hp-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    dir
}

fn kingpin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args)
        .output()
        .expect("run kingpin")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// An Adams Car subsystem file's hardpoint block for the preset: Adams' axes (x rearward, y to the
/// right), the left side given, its columns in the order the header says, with a point kingpin
/// does not use and the older `hps_` name of a single point.
fn adams_block() -> String {
    let mut s = String::from(
        "$---MDI_HEADER\n[MDI_HEADER]\n FILE_TYPE = 'sub'\n[UNITS]\n LENGTH = 'mm'\n ANGLE = 'degrees'\n$---HARDPOINT\n[HARDPOINT]\n{symmetry  hardpoint_name  x_value  y_value  z_value}\n",
    );
    for (name, p) in LOGAN {
        s += &format!(" 'left/right'  '{name}'  {}  {}  {}\n", -p[0], -p[1], p[2]);
    }
    s += " 'left/right'  'spring_lower'  -5.0  -650.0  420.0 $ the spring seat\n";
    s += " 'single'  'subframe_front'  -300.0  0.0  250.0\n[PARAMETER]\n 'camber_angle' 'left/right' 'real' 0.0\n";
    s
}

fn csv_table(axes: &str, rows: &[(&str, [f64; 3], &str)]) -> String {
    let mut s = format!("# axes = {axes}\nname,x,y,z,side\n");
    for (name, p, side) in rows {
        s += &format!("{name},{},{},{},{side}\n", p[0], p[1], p[2]);
    }
    s
}

fn logan_rows() -> Vec<(&'static str, [f64; 3], &'static str)> {
    LOGAN.iter().map(|(n, p)| (*n, *p, "left/right")).collect()
}

/// The rig curves of `kingpin kinematics` (with `--vehicle file` if given): every cell of
/// kinematics.csv.
fn curves(dir: &Path, vehicle: Option<&Path>) -> Vec<Vec<f64>> {
    let out = dir.join(if vehicle.is_some() {
        "kc-file"
    } else {
        "kc-preset"
    });
    let mut args = vec!["kinematics", "--out", out.to_str().expect("utf-8")];
    if let Some(v) = vehicle {
        args.extend(["--vehicle", v.to_str().expect("utf-8")]);
    }
    let run = kingpin(&args);
    assert!(run.status.success(), "{}", text(&run));
    let mut reader = csv::Reader::from_path(out.join("kinematics.csv")).expect("csv");
    reader
        .records()
        .map(|r| {
            r.expect("row")
                .iter()
                .map(|c| c.parse::<f64>().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

#[test]
fn an_adams_block_and_a_csv_of_the_preset_give_the_preset_s_rig_curves() {
    let dir = scratch("logan");
    let preset = curves(&dir, None);
    let csv = csv_table("iso8855", &logan_rows());
    for (name, body, says) in [
        (
            "logan.sub",
            adams_block(),
            "not used by the kingpin corner: spring_lower, subframe_front",
        ),
        ("logan.csv", csv, "front track 1466.0 mm"),
    ] {
        let table = dir.join(name);
        std::fs::write(&table, body).expect("write");
        let car = dir.join(format!("{name}.toml"));
        let run = kingpin(&[
            "hardpoints",
            table.to_str().expect("utf-8"),
            "--out",
            car.to_str().expect("utf-8"),
        ]);
        assert!(run.status.success(), "{}", text(&run));
        let said = text(&run);
        assert!(said.contains(says), "{said}");
        // The static alignment a user compares with their sheet: the preset's 2° of caster and
        // 12.5° of inclination.
        assert!(said.contains("caster") && said.contains("2.005"), "{said}");
        // And the K&C summary's gradients, the preset's bump steer and motion ratio among them.
        assert!(
            said.contains("bump steer (toe-in)")
                && said.contains("0.0247")
                && said.contains("0.9340"),
            "{said}"
        );
        let from_file = curves(&dir, Some(&car));
        assert_eq!(from_file.len(), preset.len());
        let mut checked = 0;
        for (a, b) in from_file.iter().zip(&preset) {
            for (x, y) in a.iter().zip(b) {
                if x.is_finite() || y.is_finite() {
                    assert!(
                        (x - y).abs() <= 1e-9 * y.abs().max(1.0),
                        "{name}: {x} vs {y}"
                    );
                    checked += 1;
                }
            }
        }
        assert!(checked > 1000, "{checked} cells");
        // The vehicle file reads back through `kingpin hardpoints` itself.
        let again = kingpin(&[
            "hardpoints",
            car.to_str().expect("utf-8"),
            "--out",
            dir.join("again.toml").to_str().expect("utf-8"),
        ]);
        assert!(again.status.success(), "{}", text(&again));
        assert_eq!(
            std::fs::read_to_string(dir.join("again.toml"))
                .expect("again")
                .lines()
                .skip(1)
                .collect::<Vec<_>>(),
            std::fs::read_to_string(&car)
                .expect("car")
                .lines()
                .skip(1)
                .collect::<Vec<_>>()
        );
    }
}

#[test]
fn an_asymmetric_table_in_adams_axes_keeps_each_corner_and_moves_the_origin() {
    let dir = scratch("asym");
    // Left and right given one by one, in Adams axes (the left at negative y), the table's origin
    // 40 mm ahead of the axle and 100 mm under the ground.
    let mut rows = Vec::new();
    for (name, p) in LOGAN {
        let left = [-(p[0] + 40.0), -p[1], p[2] - 100.0];
        let mut right = [-(p[0] + 40.0), p[1], p[2] - 100.0];
        if name == "top_mount" {
            right[0] += 3.0; // the right top mount 3 mm further back (Adams x is rearward)
        }
        rows.push((name, left, "left"));
        rows.push((name, right, "right"));
    }
    let table = dir.join("asym.csv");
    std::fs::write(&table, csv_table("adams", &rows)).expect("write");
    let car = dir.join("car.toml");
    let run = kingpin(&[
        "hardpoints",
        table.to_str().expect("utf-8"),
        "--out",
        car.to_str().expect("utf-8"),
        "--ground-height",
        "-100",
    ]);
    assert!(run.status.success(), "{}", text(&run));
    let said = text(&run);
    assert!(said.contains("x by -40.0 mm, z by +100.0 mm"), "{said}");
    let file = std::fs::read_to_string(&car).expect("car");
    let value: toml::Table = file.parse().expect("toml");
    let at = |corner: &str, point: &str, axis: &str| {
        value["suspension"][corner][point][axis]
            .as_float()
            .expect("float")
    };
    assert_eq!(at("fl", "wheel_center", "y"), 0.733);
    assert_eq!(at("fr", "wheel_center", "y"), -0.733);
    assert_eq!(at("fl", "top_mount", "x"), -0.0111);
    assert_eq!(at("fr", "top_mount", "x"), -0.0141);
    assert_eq!(at("fr", "lca_outer", "z"), 0.205);
}

#[test]
fn hostile_tables_are_refused_by_name() {
    let dir = scratch("hostile");
    let rows = logan_rows();
    let without = |skip: &str| {
        csv_table(
            "iso8855",
            &rows
                .iter()
                .copied()
                .filter(|r| r.0 != skip)
                .collect::<Vec<_>>(),
        )
    };
    let with = |name: &str, p: [f64; 3]| {
        csv_table(
            "iso8855",
            &rows
                .iter()
                .map(|r| if r.0 == name { (r.0, p, r.2) } else { *r })
                .collect::<Vec<_>>(),
        )
    };
    let logan = csv_table("iso8855", &rows);
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "missing point",
            without("tierod_inner"),
            "the table has no tierod_inner for the left corner",
        ),
        (
            "duplicate",
            format!("{logan}lca_front,1,2,3,left/right\n"),
            "lca_front (left/right) is given twice",
        ),
        (
            "nan",
            logan.replace("161,320.9,236.4", "NaN,320.9,236.4"),
            "lca_front x: NaN is not a finite number",
        ),
        (
            "text in a number",
            logan.replace("161,320.9", "161,abc"),
            "lca_front y: \"abc\" is not a number",
        ),
        (
            "no axes line",
            logan.lines().skip(1).collect::<Vec<_>>().join("\n"),
            "says its axes first",
        ),
        (
            "unknown side",
            logan.replace("0,733,295,left/right", "0,733,295,middle"),
            "symmetry \"middle\" is not one of",
        ),
        (
            "wrong header",
            logan.replace("name,x,y,z,side", "name,x,y,z"),
            "the columns name,x,y,z,side",
        ),
        (
            "coincident bushings",
            with("lca_rear", [161.0, 320.9, 236.4]),
            "the arm's two pivot points are 0.0 mm apart",
        ),
        (
            "strut far from the ball joint",
            with("strut_lower", [11.0, 279.6, 205.0]),
            "off the strut's axis",
        ),
        // The inner joint on the line from the steering axis through the outer one.
        (
            "tie rod at its toggle",
            with("tierod_inner", [-418.144494, 545.661645, 269.57475]),
            "toggle",
        ),
        (
            "a right-side y",
            with("wheel_center", [0.0, -733.0, 295.0]),
            "wheel_center",
        ),
        (
            "no hardpoint block",
            "[UNITS]\n LENGTH = 'mm'\n".to_string(),
            "no [HARDPOINT] block",
        ),
        (
            "adams unit",
            adams_block().replace("'mm'", "'furlong'"),
            "LENGTH = 'furlong'",
        ),
    ];
    for (what, body, says) in cases {
        let ext =
            if body.starts_with("# axes") || what.contains("axes line") || what == "wrong header" {
                "csv"
            } else {
                "sub"
            };
        let table = dir.join(format!("{}.{ext}", what.replace(' ', "-")));
        std::fs::write(&table, &body).expect("write");
        let run = kingpin(&[
            "hardpoints",
            table.to_str().expect("utf-8"),
            "--out",
            dir.join("x.toml").to_str().expect("utf-8"),
        ]);
        assert_eq!(run.status.code(), Some(2), "{what}: {}", text(&run));
        assert!(text(&run).contains(says), "{what}: {}", text(&run));
    }
    // A table of 10⁹ rows (a sparse file of 30 GB) is refused by its size before it is read.
    let huge = dir.join("huge.csv");
    let file = std::fs::File::create(&huge).expect("create");
    file.set_len(30_000_000_000).expect("sparse file");
    let run = kingpin(&["hardpoints", huge.to_str().expect("utf-8")]);
    assert_eq!(run.status.code(), Some(2), "{}", text(&run));
    assert!(text(&run).contains("30000000000"), "{}", text(&run));
}
