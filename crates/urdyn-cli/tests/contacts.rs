//! `urdyn simulate` with ground contacts and constraints, and `urdyn eval` with contacts,
//! asserting physics (not snapshots): a box at rest stays put, friction holds below the
//! friction angle and lets go above it at `g (sin θ − μ cos θ)`, a dropped box does not gain
//! energy, the four-bar's loop stays closed; and bad constraint input exits 2 with nothing
//! written.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn path(rel: &str) -> String {
    format!("{}/../../{rel}", env!("CARGO_MANIFEST_DIR"))
}

fn urdyn(args: &[&str], stdin: Option<&str>) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(s) = stdin {
        child.stdin.take().unwrap().write_all(s.as_bytes()).unwrap();
    }
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("urdyn-contacts-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The CSV's header and rows.
fn csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.trim_matches('"').to_string())
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h.starts_with(name))
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

const CORNERS: &str = "c1,c2,c3,c4";

/// The box aligned with a slope of `deg` degrees, friction `mu`, for `secs`: its displacement.
fn slide(deg: f64, mu: f64, secs: f64) -> f64 {
    let half = deg.to_radians() / 2.0;
    let q0 = format!("0,0,0,0,{},0,{}", half.sin(), half.cos());
    let (code, out, err) = urdyn(
        &[
            "simulate",
            &path("tests/fixtures/box.urdf"),
            "--floating-base",
            "--q0",
            &q0,
            "--contacts",
            CORNERS,
            "--ground",
            &format!("z=0,slope={deg}"),
            "--friction",
            &mu.to_string(),
            "--duration",
            &secs.to_string(),
            "--dt",
            "1e-3",
            "--output",
            "-",
            "--every",
            "100",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let (h, rows) = csv(&out);
    let (x, z) = (col(&h, "q_root_joint.x"), col(&h, "q_root_joint.z"));
    let (a, b) = (&rows[0], rows.last().unwrap());
    ((b[x] - a[x]).powi(2) + (b[z] - a[z]).powi(2)).sqrt()
}

#[test]
fn a_box_at_rest_stays_within_a_millimetre() {
    let (code, out, err) = urdyn(
        &[
            "simulate",
            &path("tests/fixtures/box.urdf"),
            "--floating-base",
            "--contacts",
            CORNERS,
            "--ground",
            "z=0",
            "--duration",
            "2",
            "--dt",
            "1e-3",
            "--output",
            "-",
            "--every",
            "50",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("raised by 0.050000 m"), "{err}");
    let (h, rows) = csv(&out);
    let base: Vec<usize> = ["q_root_joint.x", "q_root_joint.y", "q_root_joint.z"]
        .iter()
        .map(|c| col(&h, c))
        .collect();
    let worst = rows
        .iter()
        .flat_map(|r| base.iter().map(|&k| (r[k] - rows[0][k]).abs()))
        .fold(0.0f64, f64::max);
    assert!(worst < 1e-3, "the box moved {worst} m");
    // Each corner carries a quarter of the weight.
    let fz = col(&h, "fz_c1");
    let last = rows.last().unwrap();
    assert!(
        (last[fz] - 2.0 * 9.81 / 4.0).abs() < 1e-6,
        "corner force {}",
        last[fz]
    );
}

#[test]
fn friction_holds_below_the_friction_angle_and_slips_above_it() {
    let mu: f64 = 0.5; // friction angle atan(0.5) = 26.57°
    for deg in [10.0, 20.0, 26.0] {
        let d = slide(deg, mu, 1.0);
        assert!(
            d < 1e-6,
            "{deg}°: the box slid {d} m below the friction angle"
        );
    }
    for deg in [28.0, 35.0, 45.0] {
        let t: f64 = 1.0;
        let th = f64::to_radians(deg);
        let a = 9.81 * (th.sin() - mu * th.cos());
        // Semi-implicit Euler over n steps: ½ a t² (1 + Δt/t).
        let expected = 0.5 * a * t * t * (1.0 + 1e-3 / t);
        let d = slide(deg, mu, t);
        assert!(
            (d - expected).abs() < 0.01 * expected,
            "{deg}°: slid {d} m, expected {expected} m"
        );
    }
}

#[test]
fn a_dropped_box_does_not_gain_energy() {
    // Tilted and 0.3 m up: it lands on one corner, bounces on the others, settles.
    let (code, out, err) = urdyn(
        &[
            "simulate",
            &path("tests/fixtures/box.urdf"),
            "--floating-base",
            "--q0",
            "0,0,0.3,0.1,0.2,0,0.9746794344808963",
            "--qd0",
            "0.5,0,0,0,2,1",
            "--contacts",
            CORNERS,
            "--ground",
            "z=0",
            "--duration",
            "1.5",
            "--dt",
            "1e-3",
            "--output",
            "-",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let (h, rows) = csv(&out);
    let (total, f1) = (col(&h, "total"), col(&h, "fz_c1"));
    let first_contact = rows
        .iter()
        .position(|r| (0..4).any(|k| r[f1 + 4 * k] > 0.0))
        .expect("the box lands");
    let before = rows[first_contact - 1][total];
    let worst = rows[first_contact..]
        .iter()
        .map(|r| r[total])
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(
        worst <= before + 1e-9 * before.abs().max(1.0),
        "energy {before} J before impact, up to {worst} J after"
    );
    let end = rows.last().unwrap()[total];
    assert!(
        end < before - 0.5,
        "the impacts dissipate: {before} -> {end} J"
    );
}

#[test]
fn the_four_bar_loop_stays_closed() {
    let dir = scratch("four-bar");
    let out = dir.join("traj.csv");
    let plot = dir.join("traj.svg");
    let (code, stdout, err) = urdyn(
        &[
            "simulate",
            &path("robots/four_bar.urdf"),
            "--constraints",
            &path("robots/four_bar.constraints.json"),
            "--q0",
            "0,0,0",
            "--duration",
            "2",
            "--dt",
            "1e-3",
            "--output",
            out.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("energy: E(0)"), "{stdout}");
    // Released from the closed configuration at rest, gravity drives the crank-rocker; check
    // the loop every 0.1 s by evaluating both tips.
    let (h, rows) = csv(&std::fs::read_to_string(&out).unwrap());
    let qs: Vec<String> = rows
        .iter()
        .step_by(100)
        .map(|r| {
            format!(
                "{{\"q\":[{},{},{}]}}",
                r[col(&h, "q_crank")],
                r[col(&h, "q_coupler")],
                r[col(&h, "q_rocker")]
            )
        })
        .collect();
    let input = format!(
        "{{\"quantities\":[\"fk\"],\"frames\":[\"coupler_tip\",\"rocker_tip\"],\"states\":[{}]}}",
        qs.join(",")
    );
    let (code, json, err) = urdyn(
        &["eval", &path("robots/four_bar.urdf"), "--input", "-"],
        Some(&input),
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let moved = rows
        .iter()
        .map(|r| r[col(&h, "q_crank")].abs())
        .fold(0.0f64, f64::max);
    assert!(moved > 0.1, "the linkage did not move ({moved} rad)");
    for (k, s) in v["states"].as_array().unwrap().iter().enumerate() {
        let p = |f: &str| -> Vec<f64> {
            s["fk"][f]["p"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        let (a, b) = (p("coupler_tip"), p("rocker_tip"));
        let gap = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        assert!(gap < 1e-6, "sample {k}: the loop opened by {gap} m");
    }
    assert!(std::fs::read_to_string(&plot).unwrap().contains("<svg"));
}

#[test]
fn contact_plots_show_the_forces() {
    let dir = scratch("plot");
    let plot = dir.join("p.svg");
    let (code, _, err) = urdyn(
        &[
            "simulate",
            &path("tests/fixtures/box.urdf"),
            "--floating-base",
            "--contacts",
            CORNERS,
            "--ground",
            "z=0",
            "--duration",
            "0.2",
            "--dt",
            "1e-3",
            "--plot",
            plot.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("normal contact forces") && svg.contains("c4"),
        "plot without the force panel"
    );
}

#[test]
fn eval_contacts_give_qdd_c_and_lambda_in_their_order() {
    let input = r#"{"contacts": [{"frame": "c1", "type": "3d"}, {"frame": "box", "type": "6d", "reference": "world"}],
        "states": [{"q": [0,0,0,0,0,0,1]}]}"#;
    let (code, out, err) = urdyn(
        &[
            "eval",
            &path("tests/fixtures/box.urdf"),
            "--floating-base",
            "--input",
            "-",
        ],
        Some(input),
    );
    // A point contact of a corner and a weld of the box: the corner's rows repeat the weld's.
    assert_eq!(code, 2, "{out}");
    assert!(
        err.contains("constraint 'box'") && err.contains("redundant") && out.is_empty(),
        "{err}"
    );
    let input = r#"{"contacts": [{"frame": "box", "type": "6d", "reference": "world"}],
        "states": [{"q": [0,0,0,0,0,0,1], "tau": [0,0,19.62,0,0,0]}]}"#;
    let (code, out, err) = urdyn(
        &[
            "eval",
            &path("tests/fixtures/box.urdf"),
            "--floating-base",
            "--input",
            "-",
        ],
        Some(input),
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let s = &v["states"][0];
    let qdd: Vec<f64> = s["qdd_c"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(qdd.iter().all(|a| a.abs() < 1e-12), "a weld holds: {qdd:?}");
    // The weld carries the weight minus the push τ: λ_z = 2·9.81 − 19.62 = 0.
    let lambda: Vec<f64> = s["lambda"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(lambda.iter().all(|l| l.abs() < 1e-9), "{lambda:?}");
}

#[test]
fn bad_constraint_input_exits_2_and_writes_nothing() {
    let dir = scratch("bad");
    let out = dir.join("out.json");
    let o = out.to_str().unwrap();
    let four_bar = path("robots/four_bar.urdf");
    let cases: &[(&str, &str)] = &[
        (
            r#"{"contacts":[{"frame":"coupler_tp","type":"3d"}],"states":[{"q":[0,0,0]}]}"#,
            "closest: coupler_tip",
        ),
        (
            r#"{"contacts":[{"frame":"crank","type":"2d"}],"states":[{"q":[0,0,0]}]}"#,
            "not one of",
        ),
        (
            r#"{"contacts":[{"frame":"crank","type":"3d","reference":"global"}],"states":[{"q":[0,0,0]}]}"#,
            "reference 'global'",
        ),
        (
            r#"{"contacts":[{"frame":"crank","type":"3d","kp":-1}],"states":[{"q":[0,0,0]}]}"#,
            "kp = -1",
        ),
        (
            r#"{"contacts":[{"frame":"crank","type":"3d","kd":-0.5}],"states":[{"q":[0,0,0]}]}"#,
            "kd = -0.5",
        ),
        (
            r#"{"contacts":[{"frame":"coupler_tip","type":"3d","frame2":"rocker_tip"}],"states":[{"q":[0,0,0]}]}"#,
            "redundant",
        ),
        (
            r#"{"contacts":[{"frame":"crank","type":"3d"}],"proximal":{"mu":-1},"states":[{"q":[0,0,0]}]}"#,
            "mu",
        ),
        (
            r#"{"quantities":["qdd_c"],"states":[{"q":[0,0,0]}]}"#,
            "needs constraints",
        ),
        (
            r#"{"contacts":[{"frame":"coupler","frame2":"coupler_tip","type":"6d"}],"states":[{"q":[0,0,0]}]}"#,
            "one rigid body",
        ),
    ];
    for (input, needle) in cases {
        let (code, stdout, err) = urdyn(
            &["eval", &four_bar, "--input", "-", "--output", o],
            Some(input),
        );
        assert_eq!(code, 2, "{input}: {err}");
        assert!(err.contains(needle), "{input}: {err}");
        assert!(
            stdout.is_empty() && !out.exists(),
            "{input}: something was written"
        );
    }
    // A constraints file and the input's contacts at once; a file that is not JSON.
    let file = dir.join("c.json");
    std::fs::write(&file, r#"{"constraints":[{"frame":"crank","type":"3d"}]}"#).unwrap();
    let (code, _, err) = urdyn(
        &[
            "eval",
            &four_bar,
            "--input",
            "-",
            "--constraints",
            file.to_str().unwrap(),
            "--output",
            o,
        ],
        Some(r#"{"contacts":[],"states":[{"q":[0,0,0]}]}"#),
    );
    assert_eq!(code, 2);
    assert!(err.contains("both"), "{err}");
    std::fs::write(&file, "not json").unwrap();
    let (code, _, err) = urdyn(
        &[
            "simulate",
            &four_bar,
            "--constraints",
            file.to_str().unwrap(),
            "--duration",
            "0.01",
            "--dt",
            "1e-3",
        ],
        None,
    );
    assert_eq!(code, 2);
    assert!(err.contains("invalid constraints JSON"), "{err}");
    // simulate: unknown contact frame, bad ground, rk4 with contacts, a bad --pd; nothing written.
    let traj = dir.join("t.csv");
    for (args, needle) in [
        (vec!["--contacts", "c9", "--ground", "z=0"], "closest"),
        (
            vec!["--contacts", "c1", "--ground", "height=0"],
            "expected z=H",
        ),
        (vec!["--contacts", "c1@1:2", "--ground", "z=0"], "X:Y:Z"),
        (
            vec!["--contacts", "c1", "--ground", "z=0", "--integrator", "rk4"],
            "semi-implicit",
        ),
        (
            vec!["--contacts", "c1", "--ground", "z=0", "--pd", "1,nan"],
            "--pd",
        ),
        (
            vec!["--contacts", "c1", "--ground", "z=0", "--friction", "-0.1"],
            "--friction",
        ),
    ] {
        let mut a = vec![
            "simulate",
            "BOX",
            "--floating-base",
            "--duration",
            "0.01",
            "--dt",
            "1e-3",
            "--output",
            traj.to_str().unwrap(),
        ];
        let b = path("tests/fixtures/box.urdf");
        a[1] = &b;
        a.extend(args.iter());
        let (code, _, err) = urdyn(&a, None);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!traj.exists(), "{args:?}: the CSV was written");
    }
}
