//! The `urdyn` binary on the shipped robots: output snapshots and the eval JSON contract.

use std::io::Write;
use std::process::{Command, Stdio};

fn robot(name: &str) -> String {
    format!("{}/../../robots/{name}", env!("CARGO_MANIFEST_DIR"))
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

/// Replaces the absolute robots path so snapshots are machine independent.
fn clean(s: &str) -> String {
    s.replace(&robot(""), "robots/")
}

#[test]
fn inspect_snapshot() {
    let (code, out, _) = urdyn(&["inspect", &robot("branched.urdf")], None);
    assert_eq!(code, 0);
    insta::assert_snapshot!("inspect_branched", clean(&out));
}

#[test]
fn dynamics_snapshot() {
    let (code, out, err) = urdyn(
        &[
            "dynamics",
            &robot("planar_3r.urdf"),
            "--q",
            "0.3,-0.5,0.8",
            "--qd",
            "joint1=0.1,joint3=-0.3",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    insta::assert_snapshot!("dynamics_planar_3r", out);
}

#[test]
fn fk_and_jacobian_snapshots() {
    let (code, out, _) = urdyn(
        &[
            "fk",
            &robot("planar_3r.urdf"),
            "--q",
            "0.3,-0.5,0.8",
            "--frame",
            "tool",
        ],
        None,
    );
    assert_eq!(code, 0);
    insta::assert_snapshot!("fk_planar_3r", out);
    let (code, out, _) = urdyn(
        &[
            "jacobian",
            &robot("planar_3r.urdf"),
            "--q",
            "0.3,-0.5,0.8",
            "--frame",
            "tool",
            "--convention",
            "planar",
        ],
        None,
    );
    assert_eq!(code, 0);
    insta::assert_snapshot!("jacobian_planar_3r", out);
}

#[test]
fn eval_contract() {
    let input = r#"{"joint_names": ["joint2", "joint1"], "gravity": [0, -9.81, 0], "frames": ["tool"],
        "states": [{"q": [0.5, 0.25], "qd": [0.1, -0.2], "tau": [1, 2]}, {"q": [0, 0]}]}"#;
    let (code, out, err) = urdyn(
        &["eval", &robot("planar_2r.urdf"), "--input", "-"],
        Some(input),
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["joint_names"], serde_json::json!(["joint1", "joint2"]));
    assert_eq!((v["nq"].as_u64(), v["nv"].as_u64()), (Some(2), Some(2)));
    let s = &v["states"][0];
    // Reordered to model order.
    assert_eq!(s["q"], serde_json::json!([0.25, 0.5]));
    assert_eq!(s["qd"], serde_json::json!([-0.2, 0.1]));
    assert_eq!(s["tau_in"], serde_json::json!([2.0, 1.0]));
    for key in [
        "M",
        "C",
        "g",
        "h",
        "tau",
        "qdd_fd",
        "kinetic_energy",
        "potential_energy",
        "fk",
        "J_world",
        "J_local",
        "J_world_aligned",
    ] {
        assert!(!s[key].is_null(), "missing {key}");
    }
    assert_eq!(s["J_world"]["tool"].as_array().unwrap().len(), 6);
    assert_eq!(s["fk"]["tool"]["R"].as_array().unwrap().len(), 3);
    // The paper's 2R mass matrix, eq. (13), at q2 = 0.5: M22 = m2 L2².
    assert!((s["M"][1][1].as_f64().unwrap() - 0.64).abs() < 1e-12);
    // Numbers round-trip: every output number equals the library's value bit for bit
    // (computed here independently of the CLI, with the input's gravity).
    let mut model = urdyn::model_from_file(robot("planar_2r.urdf"), &Default::default())
        .unwrap()
        .model;
    model
        .set_gravity(nalgebra::Vector3::new(0.0, -9.81, 0.0))
        .unwrap();
    let mut data = urdyn::Data::new(&model);
    let (q, qd, tau_in) = ([0.25, 0.5], [-0.2, 0.1], [2.0, 1.0]);
    let num = |x: &serde_json::Value| x.as_f64().unwrap();
    let mat = |x: &serde_json::Value, r: usize, c: usize| num(&x[r][c]);
    let m = urdyn::mass_matrix(&model, &mut data, &q).unwrap().clone();
    let c = urdyn::coriolis_matrix(&model, &mut data, &q, &qd)
        .unwrap()
        .clone();
    for r in 0..2 {
        for k in 0..2 {
            assert_eq!(mat(&s["M"], r, k).to_bits(), m[(r, k)].to_bits());
            assert_eq!(mat(&s["C"], r, k).to_bits(), c[(r, k)].to_bits());
        }
    }
    let g = urdyn::gravity_torques(&model, &mut data, &q)
        .unwrap()
        .clone();
    let h = urdyn::nonlinear_effects(&model, &mut data, &q, &qd)
        .unwrap()
        .clone();
    let tau = urdyn::rnea(&model, &mut data, &q, &qd, &[0.0, 0.0])
        .unwrap()
        .clone();
    let a = urdyn::forward_dynamics(&model, &mut data, &q, &qd, &tau_in)
        .unwrap()
        .clone();
    for i in 0..2 {
        assert_eq!(num(&s["g"][i]).to_bits(), g[i].to_bits());
        assert_eq!(num(&s["h"][i]).to_bits(), h[i].to_bits());
        assert_eq!(num(&s["tau"][i]).to_bits(), tau[i].to_bits());
        assert_eq!(num(&s["qdd_fd"][i]).to_bits(), a[i].to_bits());
    }
    let tool = model.link_frame_id("tool").unwrap();
    let jw = urdyn::frame_jacobian(
        &model,
        &mut data,
        &q,
        tool,
        urdyn::JacobianConvention::World,
    )
    .unwrap()
    .clone();
    for r in 0..6 {
        for k in 0..2 {
            assert_eq!(
                mat(&s["J_world"]["tool"], r, k).to_bits(),
                jw[(r, k)].to_bits()
            );
        }
    }
    let p = data.world_x_frame()[tool].translation;
    for i in 0..3 {
        assert_eq!(num(&s["fk"]["tool"]["p"][i]).to_bits(), p[i].to_bits());
    }
}

/// `inspect --json` parsed back equals the library's model: masses, centres of mass, frame
/// placements bit for bit, coordinate indices.
#[test]
fn inspect_json_matches_the_model() {
    let (code, out, err) = urdyn(&["inspect", "--json", &robot("branched.urdf")], None);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let model = urdyn::model_from_file(robot("branched.urdf"), &Default::default())
        .unwrap()
        .model;
    let bodies = v["bodies"].as_array().unwrap();
    assert_eq!(bodies.len(), model.nbodies() - 1);
    for (k, b) in bodies.iter().enumerate() {
        let i = &model.inertias()[k + 1];
        assert_eq!(b["name"], model.body_names()[k + 1].as_str());
        assert_eq!(b["mass"].as_f64().unwrap().to_bits(), i.mass.to_bits());
        assert_eq!(
            b["idx_v"].as_u64().unwrap() as usize,
            model.joints()[k + 1].idx_v()
        );
        if let Some(c) = i.com() {
            assert_eq!(b["com"][0].as_f64().unwrap().to_bits(), c.x.to_bits());
        }
    }
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames.len(), model.frames().len());
    for (f, j) in model.frames().iter().zip(frames) {
        for i in 0..3 {
            assert_eq!(
                j["p"][i].as_f64().unwrap().to_bits(),
                f.placement.translation[i].to_bits()
            );
        }
    }
    assert_eq!(v["report"]["summary"].as_str().unwrap().is_empty(), false);
}

/// `eval`'s regressor and second-order tensors: shapes, and ∂²τ/∂q̇² against differences of
/// `dtau_dqd` (linear in q̇, so a difference of two evaluations is exact up to rounding).
#[test]
fn eval_regressor_and_second_order() {
    let input = r#"{"quantities": ["Y", "d2tau_dqd2", "dtau_dqd"], "states": [
        {"q": [0.3, -0.7], "qd": [0.4, 0.9], "qdd": [0.1, -0.2]},
        {"q": [0.3, -0.7], "qd": [1.4, 0.9], "qdd": [0.1, -0.2]},
        {"q": [0.3, -0.7], "qd": [0.4, 1.9], "qdd": [0.1, -0.2]}]}"#;
    let (code, out, err) = urdyn(
        &["eval", &robot("planar_2r.urdf"), "--input", "-"],
        Some(input),
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let s = &v["states"];
    let y = s[0]["Y"].as_array().unwrap();
    assert_eq!((y.len(), y[0].as_array().unwrap().len()), (2, 20));
    let num = |x: &serde_json::Value| x.as_f64().unwrap();
    for k in 0..2 {
        for i in 0..2 {
            for j in 0..2 {
                let diff = num(&s[k + 1]["dtau_dqd"][i][j]) - num(&s[0]["dtau_dqd"][i][j]);
                let got = num(&s[0]["d2tau_dqd2"][i][j][k]);
                assert!(
                    (got - diff).abs() < 1e-12,
                    "[{i}][{j}][{k}]: {got} vs {diff}"
                );
            }
        }
    }
    // --scalar f32 runs the generic keys in f32 and says so.
    let (code, out, err) = urdyn(
        &[
            "bench",
            &robot("planar_3r.urdf"),
            "--json",
            "--scalar",
            "f32",
            "--keys",
            "rnea,crba",
            "--calls",
            "3",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["scalar"], "f32");
}

#[test]
fn eval_quantities_subset_and_errors() {
    let (code, out, _) = urdyn(
        &["eval", &robot("planar_2r.urdf"), "--input", "-"],
        Some(r#"{"quantities": ["g"], "states": [{"q": [0, 0]}]}"#),
    );
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["states"][0]["M"].is_null() && !v["states"][0]["g"].is_null());

    let mut errors = String::new();
    for (what, input) in [
        ("wrong length", r#"{"states": [{"q": [0, 0]}, {"q": [0]}]}"#),
        (
            "unknown joint",
            r#"{"joint_names": ["joint1", "elbow"], "states": []}"#,
        ),
        (
            "missing joint",
            r#"{"joint_names": ["joint1"], "states": []}"#,
        ),
        (
            "bad qd length",
            r#"{"states": [{"q": [0, 0], "qd": [1, 2, 3]}]}"#,
        ),
        ("unknown quantity", r#"{"quantities": ["Q"], "states": []}"#),
        ("unknown frame", r#"{"frames": ["hand"], "states": []}"#),
        ("not json", r#"{"states": [{"q": [0, NaN]}]}"#),
        ("unknown field", r#"{"state": []}"#),
    ] {
        let (code, out, err) = urdyn(
            &["eval", &robot("planar_2r.urdf"), "--input", "-"],
            Some(input),
        );
        assert_ne!(code, 0, "{what} should fail");
        assert!(out.is_empty(), "{what}: nothing may be written on failure");
        errors += &format!("{what}: {err}");
    }
    insta::assert_snapshot!("eval_errors", errors);
}

/// `urdyn eval` runs τ, M, g, h, q̈, the derivatives and M⁻¹ on the lane engine, a chunk of
/// states at a time: every state's numbers equal the library's one-state (scalar) calls, over
/// more states than one chunk holds and a count no lane width divides; a state where forward
/// dynamics is undefined keeps its `null` and `<key>_error` while the other states of its
/// chunk keep their numbers.
#[test]
fn eval_lane_results_equal_the_scalar_path_state_by_state() {
    let keys = [
        "M", "g", "h", "tau", "qdd_fd", "dtau_dq", "dtau_dqd", "dqdd_dq", "dqdd_dqd", "Minv",
    ];
    let check = |urdf: &str, states: &[[Vec<f64>; 4]], singular: &[usize]| {
        let model = urdyn::model_from_file(urdf, &Default::default())
            .unwrap()
            .model;
        let input = serde_json::json!({
            "quantities": keys,
            "states": states.iter().map(|[q, qd, qdd, tau]| serde_json::json!({"q": q, "qd": qd, "qdd": qdd, "tau": tau})).collect::<Vec<_>>(),
        });
        let (code, out, err) = urdyn(
            &["eval", urdf, "--input", "-", "--threads", "2"],
            Some(&input.to_string()),
        );
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let got = v["states"].as_array().unwrap();
        assert_eq!(got.len(), states.len());
        let mut data = urdyn::Data::new(&model);
        let flat = |x: &serde_json::Value| -> Vec<f64> {
            match x {
                serde_json::Value::Array(a) => a.iter().flat_map(|y| flat_rows(y)).collect(),
                y => vec![y.as_f64().unwrap()],
            }
        };
        fn flat_rows(x: &serde_json::Value) -> Vec<f64> {
            match x {
                serde_json::Value::Array(a) => a.iter().map(|y| y.as_f64().unwrap()).collect(),
                y => vec![y.as_f64().unwrap()],
            }
        }
        let close = |state: usize, key: &str, got: &serde_json::Value, want: &[f64]| {
            let got = flat(got);
            assert_eq!(got.len(), want.len(), "state {state} {key}");
            let scale = want.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            for (g, w) in got.iter().zip(want) {
                assert!(
                    (g - w).abs() <= 1e-12 * scale,
                    "state {state} {key}: {g} vs {w}"
                );
            }
        };
        for (i, ([q, qd, qdd, tau], s)) in states.iter().zip(got).enumerate() {
            let m = urdyn::mass_matrix(&model, &mut data, q)
                .unwrap()
                .transpose();
            close(i, "M", &s["M"], m.as_slice());
            let g = urdyn::gravity_torques(&model, &mut data, q)
                .unwrap()
                .clone();
            close(i, "g", &s["g"], g.as_slice());
            let h = urdyn::nonlinear_effects(&model, &mut data, q, qd)
                .unwrap()
                .clone();
            close(i, "h", &s["h"], h.as_slice());
            let t = urdyn::rnea(&model, &mut data, q, qd, qdd).unwrap().clone();
            close(i, "tau", &s["tau"], t.as_slice());
            let (dq, dv) = urdyn::rnea_derivatives(&model, &mut data, q, qd, qdd).unwrap();
            close(i, "dtau_dq", &s["dtau_dq"], dq.transpose().as_slice());
            close(i, "dtau_dqd", &s["dtau_dqd"], dv.transpose().as_slice());
            if singular.contains(&i) {
                for key in ["qdd_fd", "dqdd_dq", "dqdd_dqd", "Minv"] {
                    assert!(s[key].is_null(), "state {i} {key}");
                    let e = s[format!("{key}_error")].as_str().unwrap();
                    assert!(e.contains("singular"), "state {i}: {e}");
                }
                continue;
            }
            let a = urdyn::forward_dynamics(&model, &mut data, q, qd, tau)
                .unwrap()
                .clone();
            close(i, "qdd_fd", &s["qdd_fd"], a.as_slice());
            let (dq, dv, minv) = urdyn::aba_derivatives(&model, &mut data, q, qd, tau).unwrap();
            close(i, "dqdd_dq", &s["dqdd_dq"], dq.transpose().as_slice());
            close(i, "dqdd_dqd", &s["dqdd_dqd"], dv.transpose().as_slice());
            close(i, "Minv", &s["Minv"], minv.transpose().as_slice());
        }
    };
    let random_states = |model: &urdyn::Model, n: usize, seed: u64| -> Vec<[Vec<f64>; 4]> {
        let mut rng = urdyn::SplitMix64(seed);
        (0..n)
            .map(|_| {
                let q = model.random_configuration(|| rng.next_f64());
                let mut v = || (0..model.nv()).map(|_| rng.uniform(-2.0, 2.0)).collect();
                [q, v(), v(), v()]
            })
            .collect()
    };
    // The branched robot (every joint kind, a mimic pair): more states than a chunk (4096).
    let branched = robot("branched.urdf");
    let model = urdyn::model_from_file(&branched, &Default::default())
        .unwrap()
        .model;
    check(&branched, &random_states(&model, 4096 + 7, 7), &[]);
    // The summary names what ran in lanes (and nothing when no such quantity is asked for).
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("eval_summary.json");
    let out = out.to_str().unwrap();
    for (quantities, expected) in [
        (r#"["C", "tau", "Minv"]"#, Some("; tau, Minv in ")),
        (r#"["C", "kinetic_energy"]"#, None),
    ] {
        let input =
            format!(r#"{{"quantities": {quantities}, "states": [{{"q": [0, 0, 0, 0, 0, 0]}}]}}"#);
        let (code, _, err) = urdyn(
            &["eval", &branched, "--input", "-", "-o", out],
            Some(&input),
        );
        assert_eq!(code, 0, "{err}");
        match expected {
            Some(e) => assert!(err.contains(e) && err.contains(" lanes of "), "{err}"),
            None => assert!(!err.contains(" lanes of "), "{err}"),
        }
    }
    // A point mass swung onto the first joint's axis: M is singular at q2 = π/2 only.
    let urdf = r#"<robot name="s"><link name="base"/><link name="l1"/>
        <link name="l2"><inertial><mass value="1"/><origin xyz="1 0 0"/>
        <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
        <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
        <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/></joint></robot>"#;
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("eval_singular.urdf");
    std::fs::write(&path, urdf).unwrap();
    let path = path.to_str().unwrap();
    let model = urdyn::model_from_file(path, &Default::default())
        .unwrap()
        .model;
    let mut states = random_states(&model, 11, 3);
    for &i in &[2, 9] {
        states[i][0][1] = std::f64::consts::FRAC_PI_2;
    }
    check(path, &states, &[2, 9]);
}

#[test]
fn eval_writes_nothing_on_failure() {
    let dir = std::env::temp_dir().join(format!("urdyn-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("out.json");
    let input = dir.join("in.json");
    std::fs::write(&input, r#"{"states": [{"q": [0, 0]}, {"q": [1]}]}"#).unwrap();
    let (code, _, _) = urdyn(
        &[
            "eval",
            &robot("planar_2r.urdf"),
            "--input",
            input.to_str().unwrap(),
            "--output",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert_ne!(code, 0);
    assert!(!out.exists());
    std::fs::write(&input, r#"{"states": [{"q": [0, 0]}]}"#).unwrap();
    let (code, _, _) = urdyn(
        &[
            "eval",
            &robot("planar_2r.urdf"),
            "--input",
            input.to_str().unwrap(),
            "--output",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0);
    assert!(out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_urdf_is_one_line_and_nonzero() {
    let bad = format!(
        "{}/../../tests/fixtures/bad/word_in_vector.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    let (code, out, err) = urdyn(&["inspect", &bad], None);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("line 2, column 67") && err.contains("'abc' is not a number"),
        "{err}"
    );
    let (code, _, err) = urdyn(&["dynamics", &robot("planar_2r.urdf"), "--q", "0.1"], None);
    assert_eq!(code, 2);
    assert!(err.contains("--q has 1 values, the model needs 2"), "{err}");
}

#[test]
fn derive_and_compare() {
    let (code, out, err) = urdyn(&["derive", &robot("planar_2r.urdf"), "--symbolic"], None);
    assert_eq!(code, 0, "{err}");
    insta::assert_snapshot!("derive_planar_2r_symbolic", out);
    let (code, out, _) = urdyn(
        &["derive", &robot("planar_3r.urdf"), "--symbolic", "--latex"],
        None,
    );
    assert_eq!(code, 0);
    insta::assert_snapshot!("derive_planar_3r_latex", out);
    for r in ["planar_2r.urdf", "planar_3r.urdf"] {
        let (code, out, err) = urdyn(&["compare", &robot(r), "--states", "50"], None);
        assert_eq!(code, 0, "{out}{err}");
        assert!(out.trim_end().ends_with("agree"));
    }
    let (code, _, err) = urdyn(&["derive", &robot("branched.urdf")], None);
    assert_eq!(code, 2);
    assert!(err.contains("the model is not planar"), "{err}");
}

fn planar_fixture(name: &str) -> String {
    format!(
        "{}/../../tests/fixtures/planar/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// Planar URDFs as users write them (vertical planes, joints about y or x, links along z,
/// sliders, a planar joint) pass derive and compare with the default gravity; the symbolic
/// cart-pole and the shipped vertical 2R read as in the textbooks.
#[test]
fn planar_urdfs_in_any_plane() {
    for f in [
        "acrobot.urdf",
        "cartpole.urdf",
        "hopper.urdf",
        "hopper_planar_joint.urdf",
        "rrbot.urdf",
    ] {
        let (code, out, err) = urdyn(&["compare", &planar_fixture(f), "--states", "20"], None);
        assert_eq!(code, 0, "{f}: {out}{err}");
        assert!(out.trim_end().ends_with("\nagree"), "{f}: {out}");
        let (code, _, err) = urdyn(&["derive", &planar_fixture(f)], None);
        assert_eq!(code, 0, "{f}: {err}");
    }
    let (code, out, err) = urdyn(
        &["derive", "--symbolic", &planar_fixture("cartpole.urdf")],
        None,
    );
    assert_eq!(code, 0, "{err}");
    // The classic cart-pole with a uniform pole of length L₂ pivoting at the cart.
    for line in [
        "M11 = m₁ + m₂",
        "M12 = (1/2)m₂L₂c₂",
        "M22 = (1/3)m₂L₂²",
        "C12 = −(1/2)m₂L₂s₂q̇₂",
        "g2 = −(1/2)gm₂L₂s₂",
    ] {
        assert!(out.contains(line), "{line} missing from\n{out}");
    }
    insta::assert_snapshot!("derive_cartpole_symbolic", out);
    let (code, out, err) = urdyn(
        &["derive", "--symbolic", &planar_fixture("rrbot.urdf")],
        None,
    );
    assert_eq!(code, 0, "{err}");
    insta::assert_snapshot!("derive_rrbot_symbolic", out);
    // Trees, planar roots (the hopper on a planar joint, the biped whose planar joint's axis
    // is the world y) and mimics have the symbolic form too, and it agrees.
    for f in [
        "hopper_planar_joint.urdf",
        "biped5.urdf",
        "gripper2.urdf",
        "cart_pendulums.urdf",
    ] {
        let (code, out, err) = urdyn(
            &[
                "compare",
                "--symbolic",
                &planar_fixture(f),
                "--states",
                "20",
            ],
            None,
        );
        assert_eq!(code, 0, "{f}: {out}{err}");
        assert!(out.trim_end().ends_with("\nagree"), "{f}: {out}");
    }
    let (code, out, err) = urdyn(
        &["derive", "--symbolic", &planar_fixture("biped5.urdf")],
        None,
    );
    assert_eq!(code, 0, "{err}");
    insta::assert_snapshot!("derive_biped5_symbolic", out);
}

/// `derive --digits N` rounds the numeric coefficients and says so; the default prints every
/// digit (the shortest decimal that reads back as the same f64).
#[test]
fn derive_prints_every_digit_or_the_digits_asked() {
    let f = planar_fixture("hopper_planar_joint.urdf");
    let (code, full, err) = urdyn(&["derive", &f], None);
    assert_eq!(code, 0, "{err}");
    let (code, short, err) = urdyn(&["derive", &f, "--digits", "3"], None);
    assert_eq!(code, 0, "{err}");
    assert!(
        short
            .lines()
            .next()
            .unwrap()
            .contains("numbers to 3 significant digits"),
        "{short}"
    );
    assert!(
        !full.contains(" - ") && !full.contains("(-"),
        "one minus sign: {full}"
    );
    // Every coefficient of the default output reads back as the f64 that was derived: the
    // longest decimal there has more than 12 significant digits.
    let longest = full
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .map(|t| t.trim_matches('.').len())
        .max()
        .unwrap();
    assert!(longest > 12, "{full}");
    let longest = short
        .lines()
        .skip(1)
        .flat_map(|l| {
            l.split(|c: char| !(c.is_ascii_digit() || c == '.'))
                .map(|t| t.trim_matches('.').trim_start_matches("0.").len())
                .collect::<Vec<_>>()
        })
        .max()
        .unwrap();
    assert!(longest <= 4, "{short}");
    let (code, _, err) = urdyn(&["derive", &f, "--digits", "0"], None);
    assert_eq!(code, 2, "{err}");
}

/// `derive --emit`: bad input gets one clear error, exit 2, and nothing is written.
#[test]
fn derive_emit_refuses_bad_input_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.py");
    let out_s = out.to_str().unwrap();
    let urdf = dir.path().join("arm.urdf");
    std::fs::copy(robot("planar_2r.urdf"), &urdf).unwrap();
    let urdf_s = urdf.to_str().unwrap();
    let branched = robot("branched.urdf");
    let header = urdf_s.replace(".urdf", ".h");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["derive", &branched, "--emit", "python", "-o", out_s],
            "not planar",
        ),
        (
            vec!["derive", urdf_s, "--emit", "fortran", "-o", out_s],
            "fortran",
        ),
        (
            vec!["derive", urdf_s, "--emit", "python", "-o", urdf_s],
            "same file",
        ),
        (
            vec![
                "derive", urdf_s, "--emit", "python", "--frame", "nowhere", "-o", out_s,
            ],
            "nowhere",
        ),
        (
            vec!["derive", urdf_s, "--emit", "c", "-o", &header],
            "header",
        ),
    ];
    let before = std::fs::read(&urdf).unwrap();
    for (args, what) in cases {
        let (code, stdout, err) = urdyn(&args, None);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(what), "{args:?}: {err}");
        assert_eq!(
            err.matches("error").count(),
            1,
            "{args:?}: one error: {err}"
        );
        assert!(stdout.is_empty(), "{args:?}: {stdout}");
        assert!(!out.exists(), "{args:?} wrote {out_s}");
    }
    assert_eq!(std::fs::read(&urdf).unwrap(), before);
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    // A C source and its header, next to each other; the source includes the header by name.
    let c = dir.path().join("arm_dynamics.c");
    let (code, _, err) = urdyn(
        &["derive", urdf_s, "--emit", "c", "-o", c.to_str().unwrap()],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let src = std::fs::read_to_string(&c).unwrap();
    assert!(src.contains("#include \"arm_dynamics.h\""), "{src}");
    assert!(dir.path().join("arm_dynamics.h").exists());
}

/// Models that leave every plane are refused by every planar command, naming the joint.
#[test]
fn non_planar_models_are_refused_with_a_reason() {
    let tilted = planar_fixture("acrobot_tilted.urdf");
    let branched = robot("branched.urdf");
    let planar_2r = robot("planar_2r.urdf");
    let cases: Vec<(&str, Vec<&str>)> = vec![
        ("tilted_derive", vec!["derive", &tilted]),
        ("tilted_compare", vec!["compare", &tilted]),
        (
            "tilted_jacobian",
            vec![
                "jacobian",
                &tilted,
                "--frame",
                "tip",
                "--convention",
                "planar",
            ],
        ),
        ("branched_compare", vec!["compare", &branched]),
        (
            "floating_derive",
            vec!["derive", &planar_2r, "--floating-base"],
        ),
    ];
    let mut report = String::new();
    for (name, args) in cases {
        let (code, out, err) = urdyn(&args, None);
        assert_eq!(code, 2, "{name}: {out}{err}");
        assert!(out.is_empty(), "{name}: {out}");
        report += &format!(
            "{name}:\n{}",
            clean(&err).replace(&planar_fixture(""), "tests/fixtures/planar/")
        );
    }
    insta::assert_snapshot!("planar_refusals", report);
    // The tilted acrobot still draws (isometric), and the planar one is seen along its normal.
    let svg = std::env::temp_dir().join(format!("urdyn-draw-tilted-{}.svg", std::process::id()));
    let (code, out, _) = urdyn(&["draw", &tilted, "-o", svg.to_str().unwrap()], None);
    assert_eq!(code, 0);
    assert!(out.contains("isometric"), "{out}");
    let (code, out, _) = urdyn(
        &[
            "draw",
            &planar_fixture("acrobot.urdf"),
            "-o",
            svg.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0);
    assert!(out.contains("(y, z)-plane"), "{out}");
    std::fs::remove_file(svg).unwrap();
}

/// A model planar up to 1e-11 rad is accepted by every planar command, which say that the
/// closed form idealises it; one tilted beyond the tolerance is refused by all of them.
#[test]
fn nearly_planar_models_are_treated_alike_by_every_planar_command() {
    let text = std::fs::read_to_string(planar_fixture("acrobot.urdf")).unwrap();
    let i = text.find("name=\"elbow\"").unwrap();
    let j = i + text[i..].find("<axis xyz=\"1 0 0\"/>").unwrap();
    let dir = std::env::temp_dir().join(format!("urdyn-near-planar-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (tilt, planar) in [("1e-11", true), ("1e-8", false)] {
        let t = format!(
            "{}<axis xyz=\"1 0 {tilt}\"/>{}",
            &text[..j],
            &text[j + "<axis xyz=\"1 0 0\"/>".len()..]
        );
        let path = dir.join(format!("acrobot_{tilt}.urdf"));
        std::fs::write(&path, t).unwrap();
        let p = path.to_str().unwrap();
        let svg = dir.join("a.svg");
        for args in [
            vec!["derive", p],
            vec!["compare", p, "--states", "10"],
            vec!["jacobian", p, "--frame", "tip", "--convention", "planar"],
        ] {
            let (code, out, err) = urdyn(&args, None);
            if planar {
                assert_eq!(code, 0, "{args:?}: {out}{err}");
                if args[0] != "jacobian" {
                    assert!(out.contains("idealises"), "{args:?}: {out}");
                }
            } else {
                assert_eq!(code, 2, "{args:?}: {out}{err}");
                assert!(err.contains("not planar") && err.contains("elbow"), "{err}");
            }
        }
        let (code, out, _) = urdyn(&["draw", p, "-o", svg.to_str().unwrap()], None);
        assert_eq!(code, 0);
        assert_eq!(out.contains("seen along its normal"), planar, "{out}");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// The shipped 2R arm stands in a vertical plane: with no flags, g is the paper's gravity
/// vector (q = 0 horizontal): g = [(m₁+m₂) g L₁ c₁ + m₂ g L₂ c₁₂, m₂ g L₂ c₁₂].
#[test]
fn shipped_arm_feels_default_gravity() {
    let (code, out, err) = urdyn(
        &[
            "dynamics",
            &robot("planar_2r.urdf"),
            "--q",
            "0.3,-1.2",
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let g: Vec<f64> = v["g"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let (m1, m2, l1, l2, g0) = (1.5, 1.0, 1.0, 0.8, 9.81);
    let (c1, c12) = (0.3f64.cos(), (0.3f64 - 1.2).cos());
    let want = [
        (m1 + m2) * g0 * l1 * c1 + m2 * g0 * l2 * c12,
        m2 * g0 * l2 * c12,
    ];
    for i in 0..2 {
        assert!((g[i] - want[i]).abs() < 1e-12, "g = {g:?}, want {want:?}");
    }
}

/// A pendulum whose last link has no child frame is drawn to its centre of mass.
#[test]
fn draw_shows_every_moving_link() {
    let urdf = r#"<robot name="p"><link name="a"/>
      <link name="b"><inertial><origin xyz="0 0 -0.5"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <link name="c"><inertial><origin xyz="0 0 -0.5"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0 0 2"/><axis xyz="1 0 0"/></joint>
      <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><origin xyz="0 0 -1"/><axis xyz="1 0 0"/></joint></robot>"#;
    let dir = std::env::temp_dir().join(format!("urdyn-draw-links-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (path, svg) = (dir.join("p.urdf"), dir.join("p.svg"));
    std::fs::write(&path, urdf).unwrap();
    let (code, _, err) = urdyn(
        &[
            "draw",
            path.to_str().unwrap(),
            "--q",
            "0.4,0.6",
            "-o",
            svg.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    // world → j1, j1 → j2 and j2 → the last link's centre of mass.
    assert_eq!(text.matches("stroke-width=\"6\"").count(), 3, "{text}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn simulate_draw_bench() {
    let dir = std::env::temp_dir().join(format!("urdyn-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("traj.csv");
    let svg = dir.join("traj.svg");
    let (code, out, err) = urdyn(
        &[
            "simulate",
            &robot("planar_2r.urdf"),
            "--q0",
            "0.3,0",
            "--duration",
            "1",
            "--dt",
            "1e-3",
            "--output",
            csv.to_str().unwrap(),
            "--plot",
            svg.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    // The drift of RK4 at this step is tiny: the report must say so.
    insta::assert_snapshot!("simulate_planar_2r", out);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 1002);
    assert!(text.starts_with(
        "t [s],q_joint1 [rad],q_joint2 [rad],qd_joint1 [rad/s],qd_joint2 [rad/s],kinetic [J],potential [J],total [J]\n0,0.3,0,0,0,0,"
    ));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<polyline"));

    let arm = dir.join("arm.svg");
    let (code, out, _) = urdyn(
        &[
            "draw",
            &robot("planar_3r.urdf"),
            "--q",
            "0.6,-0.9,0.5",
            "-o",
            arm.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0);
    assert!(out.contains("(x, z)-plane"), "{out}");
    let picture = std::fs::read_to_string(&arm).unwrap();
    assert!(
        picture.matches("<circle").count() >= 3 + 3,
        "joints and COM markers"
    );
    assert!(
        picture.contains(">\ntool\n</text>"),
        "the tip frame is labelled"
    );
    let (code, out, _) = urdyn(
        &["draw", &robot("branched.urdf"), "-o", arm.to_str().unwrap()],
        None,
    );
    assert_eq!(code, 0);
    assert!(out.contains("isometric"));

    let (code, out, err) = urdyn(
        &[
            "bench",
            &robot("planar_3r.urdf"),
            "--json",
            "--batches",
            "2",
            "--batch-ms",
            "1",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let keys: Vec<&String> = v["results"].as_object().unwrap().keys().collect();
    assert_eq!(
        keys,
        [
            "fk",
            "jacobian",
            "jacobian_alternating",
            "rnea",
            "crba",
            "gravity",
            "nle",
            "coriolis",
            "aba",
            "rnea_derivatives",
            "rnea_derivatives_full",
            "rnea_vjp",
            "aba_derivatives",
            "minv",
            "com",
            "jacobian_com",
            "ccrba",
            "regressor",
            "rnea_second_order",
            "rnea_derivatives_ad"
        ]
    );
    assert!(v["results"]["rnea"]["median_ns"].as_f64().unwrap() > 0.0);
    // --keys selects, in the fixed output order; --calls counts instead of timing.
    let (code, out, err) = urdyn(
        &[
            "bench",
            &robot("planar_3r.urdf"),
            "--json",
            "--batches",
            "2",
            "--batch-ms",
            "1",
            "--keys",
            "aba,crba",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let keys: Vec<&String> = v["results"].as_object().unwrap().keys().collect();
    assert_eq!(keys, ["crba", "aba"]);
    let (code, out, err) = urdyn(
        &[
            "bench",
            &robot("planar_3r.urdf"),
            "--json",
            "--keys",
            "minv",
            "--calls",
            "5",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["calls"], 5);
    assert_eq!(v["keys"], serde_json::json!(["minv"]));
    let (code, _, err) = urdyn(&["bench", &robot("planar_3r.urdf"), "--keys", "mass"], None);
    assert_eq!(code, 2);
    assert!(err.contains("unknown key 'mass'"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_subcommand_has_help_with_examples() {
    for cmd in [
        "inspect", "dynamics", "fk", "jacobian", "eval", "derive", "compare", "bench", "simulate",
        "draw", "codegen",
    ] {
        let (code, out, _) = urdyn(&[cmd, "--help"], None);
        assert_eq!(code, 0, "{cmd}");
        assert!(out.contains("Example"), "{cmd} --help has no example");
    }
}

#[test]
fn mutated_eval_inputs_never_crash() {
    // A bounded fuzz of the eval input: truncations and byte substitutions of a valid file must
    // give exit status 0 (still valid) or 2 (a clear error), never a panic (101).
    let valid = r#"{"joint_names": ["joint2", "joint1"], "gravity": [0, -9.81, 0], "frames": ["tool"], "quantities": ["M", "g", "qdd_fd"], "states": [{"q": [0.5, 0.25], "qd": [0.1, -0.2], "tau": [1, 2]}, {"q": [0, 0]}]}"#;
    let subs = [
        "",
        "1e999",
        "-",
        "null",
        "[",
        "]",
        "\"",
        "{}",
        "NaN",
        "0.",
        "1e-400",
        "\"joint3\"",
    ];
    let mut state = 12345u64;
    for k in 0..40 {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let at = (state >> 33) as usize % valid.len();
        let sub = subs[k % subs.len()];
        let end = (at + ((state >> 20) as usize % 6)).min(valid.len());
        let input = if k % 3 == 0 {
            valid[..at].to_string()
        } else {
            format!("{}{}{}", &valid[..at], sub, &valid[end..])
        };
        let (code, _, err) = urdyn(
            &["eval", &robot("planar_2r.urdf"), "--input", "-"],
            Some(&input),
        );
        assert!(
            code == 0 || code == 2,
            "input {input:?} gave exit status {code}: {err}"
        );
    }
}

#[test]
fn check_reports_what_is_wrong() {
    let fixtures = format!("{}/../../tests/fixtures", env!("CARGO_MANIFEST_DIR"));
    let mut all = String::new();
    for r in ["planar_2r.urdf", "planar_3r.urdf", "branched.urdf"] {
        let (code, out, _) = urdyn(&["check", &robot(r)], None);
        assert_eq!(code, 0);
        assert!(out.contains("0 error(s), 0 warning(s)"), "{out}");
    }
    let (code, out, _) = urdyn(&["check", &format!("{fixtures}/suspicious.urdf")], None);
    assert_eq!(code, 1);
    all += &out.replace(&fixtures, "tests/fixtures");
    let (code, out, _) = urdyn(
        &["check", &format!("{fixtures}/suspicious.urdf"), "--json"],
        None,
    );
    assert_eq!(code, 1);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["loaded"].as_bool().unwrap() && v["findings"].as_array().unwrap().len() >= 6);
    let (code, out, _) = urdyn(
        &["check", &format!("{fixtures}/bad/zero_axis.urdf"), "--json"],
        None,
    );
    assert_eq!(code, 2);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(!v["loaded"].as_bool().unwrap() && v["error"].as_str().unwrap().contains("zero axis"));
    insta::assert_snapshot!("check_suspicious", all);
}

#[test]
fn compare_eval_draw_snapshots() {
    // compare: deterministic for a seed.
    let (code, out, _) = urdyn(
        &[
            "compare",
            &robot("planar_3r.urdf"),
            "--states",
            "20",
            "--seed",
            "3",
        ],
        None,
    );
    assert_eq!(code, 0);
    insta::assert_snapshot!("compare_planar_3r", out);
    // eval: the whole JSON for one state of the 2R arm.
    let (code, out, _) = urdyn(
        &["eval", &robot("planar_2r.urdf"), "--input", "-"],
        Some(
            r#"{"frames": ["tool"], "states": [{"q": [0.3, -0.5], "qd": [0.1, 0.2], "qdd": [0.5, -0.5], "tau": [1, 0]}]}"#,
        ),
    );
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    insta::assert_snapshot!("eval_planar_2r", serde_json::to_string_pretty(&v).unwrap());
    // draw: the report line.
    let svg = std::env::temp_dir().join(format!("urdyn-draw-{}.svg", std::process::id()));
    let (code, out, _) = urdyn(
        &[
            "draw",
            &robot("planar_2r.urdf"),
            "--q",
            "0.3,-0.5",
            "-o",
            svg.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 0);
    insta::assert_snapshot!(
        "draw_planar_2r",
        out.replace(svg.to_str().unwrap(), "arm.svg")
    );
    std::fs::remove_file(svg).unwrap();
}

/// A file that cannot be read (missing, not text) is named once in the error, not twice; an
/// invalid one is named before the position.
#[test]
fn load_errors_name_the_path_once() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nope.urdf");
    let binary = dir.path().join("binary.urdf");
    std::fs::write(&binary, [0xff, 0xfe, 0x00, 0xd8, 0x00, 0x00, 0x3c]).unwrap();
    let invalid = dir.path().join("invalid.urdf");
    std::fs::write(&invalid, "<robot name='r'><link name='a'/><joint name='j' type='fixed'><parent link='a'/><child link='zz'/></joint></robot>").unwrap();
    for (path, what) in [
        (&missing, "No such file"),
        (&binary, ""),
        (&invalid, "line 1"),
    ] {
        let p = path.to_str().unwrap();
        for cmd in ["inspect", "dynamics"] {
            let (code, _, err) = urdyn(&[cmd, p], None);
            assert_eq!(code, 2, "{cmd} {p}: {err}");
            assert_eq!(
                err.matches(p).count(),
                1,
                "{cmd} {p}: path not named exactly once: {err}"
            );
            assert!(err.starts_with("error: ") && err.contains(what), "{err}");
        }
    }
}

/// What the import assumed or ignored that changes the physics is a `check` warning: a mimic
/// naming no joint (an independent joint instead), a moving joint without `<axis>`.
#[test]
fn check_warns_about_physics_changing_import_assumptions() {
    let ghost = format!(
        "{}/../../tests/fixtures/mimic_missing_master.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    let (_, out, err) = urdyn(&["check", &ghost], None);
    assert!(
        out.contains("warning: joint 'j': <mimic joint=\"ghost\"> names no joint"),
        "{out}{err}"
    );
    assert!(!out.contains("0 warning(s)"), "{out}");
    let dir = tempfile::tempdir().unwrap();
    let no_axis = dir.path().join("no_axis.urdf");
    std::fs::write(
        &no_axis,
        r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
        <joint name="hinge" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#,
    )
    .unwrap();
    let (code, out, _) = urdyn(&["check", no_axis.to_str().unwrap(), "--json"], None);
    assert_eq!(code, 0, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let findings = v["findings"].as_array().unwrap();
    assert!(
        findings.iter().any(|f| f["level"] == "warning"
            && f["subject"] == "joint 'hinge'"
            && f["message"].as_str().unwrap().contains("no <axis>")),
        "{out}"
    );
    let (code, _, _) = urdyn(&["check", no_axis.to_str().unwrap(), "--strict"], None);
    assert_eq!(code, 1);
}

/// `bench --batch N`: the batch path's keys, ns per state, and the extra JSON fields; its
/// errors (a key without a batch path, a bad URDYN_THREADS) exit 2.
#[test]
fn bench_batch_reports_the_batch_path() {
    let (code, out, err) = urdyn(
        &[
            "bench",
            &robot("planar_3r.urdf"),
            "--batch",
            "37",
            "--threads",
            "2",
            "--json",
            "--batches",
            "2",
            "--batch-ms",
            "1",
        ],
        None,
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let keys: Vec<&String> = v["results"].as_object().unwrap().keys().collect();
    assert_eq!(
        keys,
        [
            "fk",
            "jacobian",
            "rnea",
            "crba",
            "gravity",
            "nle",
            "aba",
            "rnea_derivatives",
            "rnea_vjp",
            "aba_derivatives",
            "minv"
        ]
    );
    assert_eq!(v["batch"], 37);
    assert_eq!(v["threads"], 2);
    assert!([2, 4, 8].contains(&v["lanes"].as_u64().unwrap()), "{v}");
    assert!(v["results"]["aba"]["median_ns"].as_f64().unwrap() > 0.0);
    // The physical view: the flops per state (counted), one sin/cos per joint, and the rate.
    let r = &v["results"];
    let flops = |k: &str| r[k]["flops"].as_u64().unwrap();
    assert!(
        flops("gravity") > 0 && flops("rnea") > flops("gravity"),
        "{r}"
    );
    assert!(flops("aba_derivatives") > flops("rnea_derivatives"), "{r}");
    assert_eq!(r["rnea"]["sin_cos"], 3);
    let rate = flops("rnea") as f64 / r["rnea"]["median_ns"].as_f64().unwrap();
    assert!((r["rnea"]["gflops"].as_f64().unwrap() - rate).abs() <= 1e-9 * rate);
    let (code, _, err) = urdyn(
        &[
            "bench",
            &robot("planar_3r.urdf"),
            "--batch",
            "8",
            "--keys",
            "coriolis",
        ],
        None,
    );
    assert_eq!(code, 2);
    assert!(err.contains("'coriolis' has no batch path"), "{err}");
    let status = Command::new(env!("CARGO_BIN_EXE_urdyn"))
        .args(["bench", &robot("planar_3r.urdf"), "--batch", "8"])
        .env("URDYN_THREADS", "0")
        .output()
        .unwrap();
    assert_eq!(status.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&status.stderr).contains("URDYN_THREADS=0"));
}

/// `urdyn codegen` writes a Rust crate or a C pair into `--out`, replaces only files it wrote,
/// never writes through a symbolic link, and refuses bad options before writing anything.
#[test]
fn codegen_writes_only_its_own_files() {
    let dir = std::env::temp_dir().join(format!("urdyn-codegen-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("gen");
    let outs = out.to_str().unwrap();
    let urdf = robot("branched.urdf");
    let (code, _, err) = urdyn(
        &["codegen", &urdf, "--out", outs, "--algorithms", "rnea,crba"],
        None,
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("wrote Cargo.toml, README.md, src/lib.rs (2 functions"),
        "{err}"
    );
    let lib = std::fs::read_to_string(out.join("src/lib.rs")).unwrap();
    assert!(
        lib.contains("pub fn rnea(")
            && lib.contains("pub fn crba(")
            && !lib.contains("pub fn aba(")
    );
    // Its own files are replaced on a second run (the regeneration a build does).
    let (code, _, err) = urdyn(
        &["codegen", &urdf, "--out", outs, "--algorithms", "aba"],
        None,
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        std::fs::read_to_string(out.join("src/lib.rs"))
            .unwrap()
            .contains("pub fn aba(")
    );
    // A file urdyn did not write is kept, and nothing else is written.
    std::fs::write(out.join("Cargo.toml"), "[package]\nname = \"mine\"\n").unwrap();
    let before = std::fs::read_to_string(out.join("src/lib.rs")).unwrap();
    let (code, _, err) = urdyn(
        &["codegen", &urdf, "--out", outs, "--algorithms", "rnea"],
        None,
    );
    assert_eq!(code, 2);
    assert!(err.contains("was not written by urdyn codegen"), "{err}");
    assert_eq!(
        std::fs::read_to_string(out.join("Cargo.toml")).unwrap(),
        "[package]\nname = \"mine\"\n"
    );
    assert_eq!(
        std::fs::read_to_string(out.join("src/lib.rs")).unwrap(),
        before
    );
    // A symbolic link planted where a file goes is not followed.
    #[cfg(unix)]
    {
        let c = dir.join("c");
        std::fs::create_dir_all(&c).unwrap();
        let victim = dir.join("victim.txt");
        std::fs::write(&victim, "keep me").unwrap();
        std::os::unix::fs::symlink(&victim, c.join("branched.c")).unwrap();
        let (code, _, err) = urdyn(
            &[
                "codegen",
                &urdf,
                "--out",
                c.to_str().unwrap(),
                "--lang",
                "c",
            ],
            None,
        );
        assert_eq!(code, 2);
        assert!(err.contains("symbolic link"), "{err}");
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep me");
        assert!(!c.join("branched.h").exists());
        // A symbolic link in place of src/ is not followed either.
        let r = dir.join("r");
        std::fs::create_dir_all(&r).unwrap();
        std::os::unix::fs::symlink(&dir, r.join("src")).unwrap();
        let (code, _, err) = urdyn(&["codegen", &urdf, "--out", r.to_str().unwrap()], None);
        assert_eq!(code, 2, "{err}");
        assert!(!dir.join("lib.rs").exists() && !r.join("Cargo.toml").exists());
    }
    // Bad options: exit 2, one line naming the option, nothing written.
    let fresh = dir.join("fresh");
    let f = fresh.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--algorithms", "rnea,fast"],
            "unknown algorithm `fast`",
        ),
        (vec!["--frames", "nope"], "--frames"),
        (vec!["--convention", "planar"], "planar"),
        (vec!["--max-ops", "10"], "exceed the limit of 10"),
    ] {
        let mut a = vec!["codegen", &urdf, "--out", f];
        a.extend(args);
        let (code, _, err) = urdyn(&a, None);
        assert_eq!(code, 2, "{a:?}: {err}");
        assert!(err.contains(says), "{a:?}: {err}");
        assert!(!fresh.exists(), "{a:?} wrote {f}");
    }
    let (code, _, err) = urdyn(
        &[
            "codegen",
            &urdf,
            "--out",
            dir.join("no/such/dir").to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(code, 2);
    assert!(err.contains("does not exist"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
