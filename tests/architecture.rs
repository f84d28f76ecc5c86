//! The architecture's guarantees, each against an independent computation: a `Data` knows
//! its model, `Data` fields keep one meaning whatever ran before, the setters agree with a
//! model built from scratch with the new values, the mimic map agrees with the unreduced
//! tree, and the helical joint (added through `ModelBuilder` only) has its closed form.

mod common;

use common::{Rng, check_model, options, random_inertia, random_tree};
use nalgebra::{DMatrix, Vector3};
use urdyn::spatial::{SpatialInertia, Transform, rpy_to_matrix};
use urdyn::{
    BuildOptions, Coupling, Data, InputError, JacobianConvention, JointLimits, JointSpec,
    JointType, MimicMode, MimicSpec, ModelBuilder, ModelError,
};

fn chain(origins: &[Transform]) -> ModelBuilder {
    let mut b = ModelBuilder::new("chain");
    let mut rng = Rng(3);
    b.link("l0", Some(random_inertia(&mut rng)));
    for (i, o) in origins.iter().enumerate() {
        b.link(format!("l{}", i + 1), Some(random_inertia(&mut rng)));
        b.joint(JointSpec {
            name: format!("j{}", i + 1),
            parent: format!("l{i}"),
            child: format!("l{}", i + 1),
            origin: *o,
            joint_type: JointType::Revolute {
                axis: Vector3::new(0.0, 0.0, 1.0),
                limits: JointLimits::UNBOUNDED,
            },
            mimic: None,
        });
    }
    b
}

#[test]
fn a_data_refuses_another_model() {
    let mut rng = Rng(11);
    let a = random_tree(&mut rng, 4, false, true)
        .build(&options(false))
        .unwrap();
    let b = random_tree(&mut rng, 4, false, true)
        .build(&options(false))
        .unwrap();
    let mut data = Data::new(&a);
    let (q, v) = (b.neutral_configuration(), vec![0.0; b.nv()]);
    let wrong = |e: InputError| assert!(matches!(e, InputError::WrongModel { .. }), "{e}");
    wrong(urdyn::rnea(&b, &mut data, &q, &v, &v).unwrap_err());
    wrong(urdyn::mass_matrix(&b, &mut data, &q).unwrap_err());
    wrong(urdyn::coriolis_matrix(&b, &mut data, &q, &v).unwrap_err());
    wrong(urdyn::gravity_torques(&b, &mut data, &q).unwrap_err());
    wrong(urdyn::nonlinear_effects(&b, &mut data, &q, &v).unwrap_err());
    wrong(urdyn::forward_kinematics(&b, &mut data, &q).unwrap_err());
    wrong(urdyn::compute_joint_jacobians(&b, &mut data, &q).unwrap_err());
    wrong(urdyn::frame_jacobian(&b, &mut data, &q, 0, JacobianConvention::World).unwrap_err());
    wrong(urdyn::kinetic_energy(&b, &mut data, &q, &v).unwrap_err());
    wrong(urdyn::potential_energy(&b, &mut data, &q).unwrap_err());
    match urdyn::aba(&b, &mut data, &q, &v, &v).unwrap_err() {
        urdyn::DynamicsError::Input(e) => wrong(e),
        e => panic!("{e}"),
    }
    // A clone is the same model.
    let a2 = a.clone();
    urdyn::rnea(
        &a2,
        &mut data,
        &a.neutral_configuration(),
        &vec![0.0; a.nv()],
        &vec![0.0; a.nv()],
    )
    .unwrap();
}

/// Frame Jacobians from the joint Jacobians mean the same after CRBA and Coriolis ran on a
/// floating base far from the origin (they once shared a base-centred buffer).
#[test]
fn joint_jacobians_keep_their_meaning_after_other_algorithms() {
    let mut rng = Rng(5);
    for _ in 0..10 {
        let model = random_tree(&mut rng, 6, true, false)
            .build(&options(true))
            .unwrap();
        let mut q = model.random_configuration(|| rng.next_f64());
        q[0] += 120.0;
        q[2] -= 40.0;
        let v = rng.vector(model.nv(), 1.0);
        let mut data = Data::new(&model);
        let frame = model.frames().len() - 1;
        for conv in [
            JacobianConvention::World,
            JacobianConvention::Local,
            JacobianConvention::WorldAligned,
        ] {
            let direct = urdyn::frame_jacobian(&model, &mut data, &q, frame, conv)
                .unwrap()
                .clone();
            urdyn::compute_joint_jacobians(&model, &mut data, &q).unwrap();
            urdyn::mass_matrix(&model, &mut data, &q).unwrap();
            urdyn::coriolis_matrix(&model, &mut data, &q, &v).unwrap();
            urdyn::aba(&model, &mut data, &q, &v, &v).ok();
            let from =
                urdyn::frame_jacobian_from_joint_jacobians(&model, &mut data, frame, conv).unwrap();
            let err = (from - &direct).abs().max();
            assert!(err <= 1e-9 * (1.0 + direct.abs().max()), "{conv:?}: {err}");
        }
    }
    // Before any compute_joint_jacobians there is nothing to read: an error, not zeros.
    let model = random_tree(&mut rng, 3, false, false)
        .build(&options(false))
        .unwrap();
    let mut data = Data::new(&model);
    assert!(
        urdyn::frame_jacobian_from_joint_jacobians(&model, &mut data, 0, JacobianConvention::World)
            .is_err()
    );
}

/// `frame_jacobian` clears only the columns its previous call wrote: Jacobians of frames on
/// different branches, one after another on one `Data` (and after the joint-Jacobian path,
/// which writes every column), equal each one computed on a fresh `Data`.
#[test]
fn frame_jacobians_in_turn_equal_fresh_ones() {
    let mut rng = Rng(11);
    for case in 0..12 {
        let model = random_tree(&mut rng, 9, case % 3 == 0, case % 4 == 1)
            .build(&options(case % 2 == 0))
            .unwrap();
        let q = model.random_configuration(|| rng.next_f64());
        let mut data = Data::new(&model);
        let nf = model.frames().len();
        for step in 0..3 * nf {
            let frame = (step * 7 + case) % nf;
            let conv = [
                JacobianConvention::World,
                JacobianConvention::Local,
                JacobianConvention::WorldAligned,
            ][step % 3];
            if step % 5 == 4 {
                urdyn::compute_joint_jacobians(&model, &mut data, &q).unwrap();
                urdyn::frame_jacobian_from_joint_jacobians(
                    &model,
                    &mut data,
                    (frame + 1) % nf,
                    conv,
                )
                .unwrap();
            }
            // This frame, then (same support path) another frame on its body if there is one.
            let body = model.frames()[frame].body;
            let sibling = (0..nf)
                .find(|&f| f != frame && model.frames()[f].body == body)
                .unwrap_or(frame);
            for f in [frame, sibling] {
                let got = urdyn::frame_jacobian(&model, &mut data, &q, f, conv)
                    .unwrap()
                    .clone();
                let mut fresh = Data::new(&model);
                let want = urdyn::frame_jacobian(&model, &mut fresh, &q, f, conv).unwrap();
                assert_eq!(&got, want, "case {case}, step {step}, frame {f}");
            }
        }
    }
}

/// `set_joint_placement`, `set_body_inertia` and `set_gravity` against models built with the
/// new values: bit-for-bit the same quantities, whichever placement fast path applies before
/// and after the change.
#[test]
fn setters_agree_with_a_model_built_from_scratch() {
    let rotations = [
        nalgebra::Matrix3::identity(),
        rpy_to_matrix(0.0, 0.7, 0.0),
        rpy_to_matrix(0.3, -0.4, 1.2),
    ];
    let mut rng = Rng(9);
    for from in &rotations {
        for to in &rotations {
            let o = |r: &nalgebra::Matrix3<f64>| Transform::new(*r, Vector3::new(0.1, -0.2, 0.3));
            let mut model = chain(&[o(from), o(from), o(from)])
                .build(&BuildOptions::default())
                .unwrap();
            let target = chain(&[o(from), o(to), o(from)]);
            let inertia = random_inertia(&mut rng);
            let gravity = Vector3::new(1.0, -2.0, -9.0);
            model.set_joint_placement(2, o(to)).unwrap();
            model.set_body_inertia(3, inertia).unwrap();
            model.set_gravity(gravity).unwrap();
            let mut target = target
                .build(&BuildOptions {
                    gravity,
                    ..Default::default()
                })
                .unwrap();
            target.set_body_inertia(3, inertia).unwrap();
            assert_eq!(
                model.joints()[2].placement_with_class(),
                target.joints()[2].placement_with_class()
            );
            let q = model.random_configuration(|| rng.next_f64());
            let v = rng.vector(3, 1.0);
            let (mut d1, mut d2) = (Data::new(&model), Data::new(&target));
            assert_eq!(
                urdyn::rnea(&model, &mut d1, &q, &v, &v).unwrap(),
                urdyn::rnea(&target, &mut d2, &q, &v, &v).unwrap()
            );
            assert_eq!(
                urdyn::mass_matrix(&model, &mut d1, &q).unwrap(),
                urdyn::mass_matrix(&target, &mut d2, &q).unwrap()
            );
            let f = model.frames().len() - 1;
            assert_eq!(
                urdyn::frame_jacobian(&model, &mut d1, &q, f, JacobianConvention::World).unwrap(),
                urdyn::frame_jacobian(&target, &mut d2, &q, f, JacobianConvention::World).unwrap()
            );
        }
    }
    let mut model = chain(&[Transform::identity()])
        .build(&BuildOptions::default())
        .unwrap();
    let bad_rotation = Transform::new(nalgebra::Matrix3::identity() * 1.01, Vector3::zeros());
    assert!(matches!(
        model.set_joint_placement(1, bad_rotation),
        Err(ModelError::NotARotation { .. })
    ));
    let nan = Transform::new(
        nalgebra::Matrix3::identity(),
        Vector3::new(f64::NAN, 0.0, 0.0),
    );
    assert!(matches!(
        model.set_joint_placement(1, nan),
        Err(ModelError::NonFinite { .. })
    ));
    assert!(matches!(
        model.set_joint_placement(0, Transform::identity()),
        Err(ModelError::BodyIndex { .. })
    ));
    assert!(matches!(
        model.set_joint_placement(7, Transform::identity()),
        Err(ModelError::BodyIndex { .. })
    ));
    let negative = SpatialInertia::from_mass_com_inertia(
        -1.0,
        Vector3::zeros(),
        nalgebra::Matrix3::identity(),
    );
    assert!(matches!(
        model.set_body_inertia(1, negative),
        Err(ModelError::NegativeMass { .. })
    ));
    assert!(matches!(
        model.set_gravity(Vector3::new(0.0, f64::INFINITY, 0.0)),
        Err(ModelError::NonFinite { .. })
    ));
}

/// Follow mode against the unreduced tree of the same builder (independent mode):
/// `M = Gᵀ M_tree G`, `τ(q, v, a) = Gᵀ τ_tree(Gq + q₀, Gv, Ga)`, `J = J_tree G`, with `G` read
/// off the couplings the builder was given, not from the map under test.
#[test]
fn the_mimic_map_matches_the_unreduced_tree() {
    let mut rng = Rng(21);
    let mut checked = 0;
    for _ in 0..40 {
        let builder = random_tree(&mut rng, 7, true, false);
        let follow = builder.build(&BuildOptions::default()).unwrap();
        if !follow.has_mimic() {
            continue;
        }
        checked += 1;
        let tree = builder
            .build(&BuildOptions {
                mimic: MimicMode::Independent,
                ..Default::default()
            })
            .unwrap();
        // G and q₀ from the specs: tree coordinate of each joint ← (master, k, b).
        let (nt, n) = (tree.nv(), follow.nv());
        let mut g = DMatrix::zeros(nt, n);
        let mut q0 = vec![0.0; nt];
        for (b, j) in tree.joints().iter().enumerate().skip(1) {
            let t = j.idx_v();
            let spec = builder.joints.iter().find(|s| s.name == j.name()).unwrap();
            let fj = &follow.joints()[b];
            match (fj.mimic(), &spec.mimic) {
                (Some(m), Some(_)) => {
                    g[(t, fj.idx_v())] = m.coupling.multiplier;
                    q0[t] = m.coupling.offset;
                }
                _ => {
                    for k in 0..j.nv() {
                        g[(t + k, fj.idx_v() + k)] = 1.0;
                    }
                }
            }
        }
        let q = follow.random_configuration(|| rng.next_f64());
        let (v, a) = (rng.vector(n, 1.0), rng.vector(n, 1.0));
        let expand = |x: &[f64], off: &[f64]| -> Vec<f64> {
            (&g * nalgebra::DVector::from_column_slice(x))
                .iter()
                .zip(off)
                .map(|(y, o)| y + o)
                .collect()
        };
        let zeros = vec![0.0; nt];
        let (qt, vt, at) = (expand(&q, &q0), expand(&v, &zeros), expand(&a, &zeros));
        let (mut df, mut dt) = (Data::new(&follow), Data::new(&tree));
        let mt = urdyn::mass_matrix(&tree, &mut dt, &qt).unwrap().clone();
        let mf = urdyn::mass_matrix(&follow, &mut df, &q).unwrap();
        assert!((mf - g.transpose() * &mt * &g).abs().max() < 1e-10);
        let tt = urdyn::rnea(&tree, &mut dt, &qt, &vt, &at).unwrap().clone();
        let tf = urdyn::rnea(&follow, &mut df, &q, &v, &a).unwrap();
        assert!((tf - g.transpose() * tt).abs().max() < 1e-10);
        let ct = urdyn::coriolis_matrix(&tree, &mut dt, &qt, &vt)
            .unwrap()
            .clone();
        let cf = urdyn::coriolis_matrix(&follow, &mut df, &q, &v).unwrap();
        assert!((cf - g.transpose() * &ct * &g).abs().max() < 1e-10);
        let f = follow.frames().len() - 1;
        let jt = urdyn::frame_jacobian(&tree, &mut dt, &qt, f, JacobianConvention::World)
            .unwrap()
            .clone();
        let jf = urdyn::frame_jacobian(&follow, &mut df, &q, f, JacobianConvention::World).unwrap();
        let jtg = DMatrix::from_iterator(6, nt, jt.iter().copied()) * &g;
        assert!(
            (DMatrix::from_iterator(6, n, jf.iter().copied()) - jtg)
                .abs()
                .max()
                < 1e-12
        );
    }
    assert!(checked >= 10, "only {checked} models with mimic joints");
}

/// A helical joint about z with pitch p carrying a point mass m at radius r: the mass moves
/// at speed √(r² + p²) θ̇, so M = m (r² + p²); under gravity −g along z it rises p per radian,
/// so g(q) = ∂V/∂q = m g p.
#[test]
fn helical_joint_has_its_closed_form() {
    let (m, r, p, gz) = (2.5, 0.4, 0.03, 9.81);
    let mut b = ModelBuilder::new("screw");
    b.link("base", None);
    b.link(
        "nut",
        Some(SpatialInertia::from_mass_com_inertia(
            m,
            Vector3::new(r, 0.0, 0.0),
            nalgebra::Matrix3::zeros(),
        )),
    );
    b.joint(JointSpec {
        name: "screw".into(),
        parent: "base".into(),
        child: "nut".into(),
        origin: Transform::identity(),
        joint_type: JointType::Helical {
            axis: Vector3::z(),
            pitch: p,
            limits: JointLimits::UNBOUNDED,
        },
        mimic: None,
    });
    let model = b.build(&BuildOptions::default()).unwrap();
    let mut data = Data::new(&model);
    for q in [-2.0, 0.0, 0.7, 3.0] {
        let mm = urdyn::mass_matrix(&model, &mut data, &[q]).unwrap()[(0, 0)];
        assert!((mm - m * (r * r + p * p)).abs() < 1e-14, "{mm}");
        let g = urdyn::gravity_torques(&model, &mut data, &[q]).unwrap()[0];
        assert!((g - m * gz * p).abs() < 1e-13, "{g}");
        urdyn::forward_kinematics(&model, &mut data, &[q]).unwrap();
        let x = data.world_x_frame()[model.link_frame_id("nut").unwrap()];
        assert!((x.translation.z - p * q).abs() < 1e-15);
    }
    // Inspection text and planarity come from the joint itself.
    assert!(urdyn::MotionPlane::of(&model).is_err());
    let _ = Coupling::IDENTITY;
    let _ = MimicSpec {
        joint: String::new(),
        coupling: Coupling::IDENTITY,
    };
}

/// Random trees with helical joints (and mimic helical joints) satisfy every identity; the
/// property test in identities.rs draws them too, this one makes sure they are there.
#[test]
fn random_trees_with_helical_joints_satisfy_identities() {
    let mut rng = Rng(77);
    let mut with_helical = 0;
    for k in 0..60 {
        let floating = k % 2 == 0;
        let builder = random_tree(&mut rng, 6, k % 3 == 0, !floating);
        if !builder
            .joints
            .iter()
            .any(|j| matches!(j.joint_type, JointType::Helical { .. }))
        {
            continue;
        }
        with_helical += 1;
        let model = builder.build(&options(floating)).unwrap();
        check_model(&model, &mut rng, 2);
    }
    assert!(with_helical >= 20, "{with_helical}");
}

/// `docs/architecture.md`'s diagram names every crate and every module of the algorithm and
/// closed-form crates, so a new file cannot land without its place in the picture.
#[test]
fn the_architecture_diagram_names_every_crate_and_module() {
    let root = env!("CARGO_MANIFEST_DIR");
    let doc = std::fs::read_to_string(format!("{root}/docs/architecture.md")).unwrap();
    let start = doc.find("```\n").unwrap() + 4;
    let diagram = &doc[start..start + doc[start..].find("```").unwrap()];
    let words: std::collections::HashSet<&str> = diagram
        .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-'))
        .collect();
    let mut missing = Vec::new();
    for entry in std::fs::read_dir(format!("{root}/crates")).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if !words.contains(name.as_str()) {
            missing.push(name);
        }
    }
    for dir in [
        "crates/urdyn-algorithms/src",
        "crates/urdyn-reference/src",
        "crates/urdyn-codegen/src",
    ] {
        for entry in std::fs::read_dir(format!("{root}/{dir}")).unwrap() {
            let file = entry.unwrap().file_name().into_string().unwrap();
            let Some(module) = file.strip_suffix(".rs") else {
                continue;
            };
            if !["lib", "data"].contains(&module) && !words.contains(module) {
                missing.push(format!("{dir}/{file}"));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "docs/architecture.md's diagram does not name {missing:?}"
    );
}

/// Mass and centre of mass count the same bodies: `total_mass` is the URDF masses of the links
/// that move (summed from the link frames, not from the merged bodies), `fixed_mass` those
/// welded to the world, and the centroidal linear momentum is `total_mass · ċ` with ċ from the
/// COM velocity algorithm.
#[test]
fn total_mass_counts_the_bodies_the_com_counts() {
    let base = r#"<robot name="r">
      <link name="base"><inertial><mass value="7"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <link name="plate"><inertial><mass value="0.5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <link name="arm"><inertial><origin xyz="0.3 0 0"/><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <link name="hand"><inertial><mass value="0.25"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
      <joint name="weld" type="fixed"><parent link="base"/><child link="plate"/></joint>
      <joint name="shoulder" type="revolute"><parent link="plate"/><child link="arm"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="wrist" type="fixed"><origin xyz="0.6 0 0"/><parent link="arm"/><child link="hand"/></joint>
    </robot>"#;
    let mut rng = Rng(5);
    for floating in [false, true] {
        let model = urdyn::model_from_str(base, &options(floating))
            .unwrap()
            .model;
        let (mut moving, mut fixed) = (0.0, 0.0);
        for (_, frame) in model.link_frames() {
            let m = frame.inertia.map_or(0.0, |i| i.mass);
            if frame.body == 0 {
                fixed += m
            } else {
                moving += m
            }
        }
        assert_eq!(moving + fixed, 9.75);
        assert_eq!(model.total_mass(), moving, "floating {floating}");
        assert_eq!(model.fixed_mass(), fixed, "floating {floating}");
        assert_eq!(model.total_mass(), if floating { 9.75 } else { 2.25 });
        let mut data = Data::new(&model);
        let q = model.random_configuration(|| rng.next_f64());
        let v = rng.vector(model.nv(), 1.0);
        let cdot = *urdyn::center_of_mass_velocity(&model, &mut data, &q, &v)
            .unwrap()
            .1;
        let (_, hg) = urdyn::ccrba(&model, &mut data, &q, &v).unwrap();
        let linear = Vector3::new(hg[0], hg[1], hg[2]);
        assert!((linear - model.total_mass() * cdot).norm() < 1e-12 * (1.0 + linear.norm()));
    }
}

/// `Data::v()` and `Data::a()` keep RNEA's meaning — every body's velocity and acceleration
/// *with the gravity offset*, body frame — whatever frame-motion function runs after it; and that
/// meaning is checked independently: `a_b` equals the gravity-free spatial acceleration of the
/// body's own link frame (`frame_acceleration`, Local) plus `[R_bᵀ(−g); 0]`.
#[test]
fn rnea_body_accelerations_keep_their_meaning_after_frame_motion() {
    let mut rng = Rng(17);
    for _ in 0..10 {
        let model = random_tree(&mut rng, 6, false, false)
            .build(&options(true))
            .unwrap();
        let q = model.random_configuration(|| rng.next_f64());
        let (v, a) = (rng.vector(model.nv(), 1.0), rng.vector(model.nv(), 1.0));
        let mut data = Data::new(&model);
        urdyn::rnea(&model, &mut data, &q, &v, &a).unwrap();
        let (vs, accs) = (data.v().to_vec(), data.a().to_vec());
        let g = model.gravity();
        for b in 1..model.nbodies() {
            let frame = model.link_frame_id(&model.body_names()[b]).unwrap();
            let local = urdyn::frame_acceleration(
                &model,
                &mut data,
                &q,
                &v,
                &a,
                frame,
                JacobianConvention::Local,
            )
            .unwrap();
            urdyn::frame_velocity(&model, &mut data, &q, &v, frame, JacobianConvention::World)
                .unwrap();
            urdyn::frame_jacobian_time_variation(
                &model,
                &mut data,
                &q,
                &v,
                frame,
                JacobianConvention::Local,
            )
            .unwrap();
            urdyn::forward_kinematics(&model, &mut data, &q).unwrap();
            let r = data.world_x_body()[b].rotation;
            let offset = r.transpose() * (-g);
            let want = (local.linear + offset, local.angular);
            let got = (accs[b].linear, accs[b].angular);
            let scale = 1.0 + got.0.norm() + got.1.norm();
            assert!(
                (got.0 - want.0).norm() + (got.1 - want.1).norm() <= 1e-10 * scale,
                "body {b}"
            );
            assert_eq!(data.v(), &vs[..], "v changed by the frame-motion functions");
            assert_eq!(
                data.a(),
                &accs[..],
                "a changed by the frame-motion functions"
            );
        }
    }
}
