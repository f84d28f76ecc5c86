//! Numerical robustness: long chains, extreme mass ratios, near-singular configurations,
//! quaternions off unit norm, non-finite inputs.

mod common;

use common::{Rng, random_inertia};
use nalgebra::{DMatrix, Vector3};
use urdyn::spatial::{SpatialInertia, Transform, rpy_to_matrix};
use urdyn::{BuildOptions, Data, InputError, JointLimits, JointSpec, JointType, ModelBuilder};

fn chain(n: usize, rng: &mut Rng, mass: impl Fn(usize) -> f64) -> urdyn::Model {
    let mut b = ModelBuilder::new("chain");
    b.link("l0", None);
    for i in 1..=n {
        let m = mass(i);
        let mut inertia = random_inertia(rng);
        let s = m / inertia.mass;
        inertia = SpatialInertia {
            mass: m,
            first_moment: inertia.first_moment * s,
            rotational: inertia.rotational * s,
        };
        b.link(format!("l{i}"), Some(inertia));
        let axis = rng.vec3(1.0) + Vector3::new(0.0, 0.0, 0.2);
        b.joint(JointSpec {
            name: format!("j{i}"),
            parent: format!("l{}", i - 1),
            child: format!("l{i}"),
            origin: Transform::new(
                rpy_to_matrix(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                ),
                rng.vec3(0.1),
            ),
            joint_type: JointType::Revolute {
                axis,
                limits: JointLimits::UNBOUNDED,
            },
            mimic: None,
        });
    }
    b.build(&BuildOptions::default()).unwrap()
}

/// ABA inverts RNEA with a residual `‖M q̈ + h − τ‖` at round-off level relative to the terms.
fn check_inverse(model: &urdyn::Model, rng: &mut Rng) -> f64 {
    let mut data = Data::new(model);
    let q = model.random_configuration(|| rng.next_f64());
    let qd = rng.vector(model.nv(), 1.0);
    let qdd = rng.vector(model.nv(), 1.0);
    let tau = urdyn::rnea(model, &mut data, &q, &qd, &qdd)
        .unwrap()
        .clone();
    let a = urdyn::forward_dynamics(model, &mut data, &q, &qd, tau.as_slice())
        .unwrap()
        .clone();
    let m = urdyn::mass_matrix(model, &mut data, &q).unwrap().clone();
    assert!(
        m.clone().cholesky().is_some(),
        "M must stay positive definite"
    );
    let h = urdyn::nonlinear_effects(model, &mut data, &q, &qd)
        .unwrap()
        .clone();
    let resid = &m * &a + &h - &tau;
    let scale = m.norm() * a.norm() + h.norm() + tau.norm();
    let rel = resid.norm() / scale;
    assert!(rel < 1e-11, "residual {rel:e}");
    rel
}

#[test]
fn a_200_dof_chain_stays_accurate() {
    let mut rng = Rng(11);
    let model = chain(200, &mut rng, |_| 1.0);
    assert_eq!(model.nv(), 200);
    check_inverse(&model, &mut rng);
}

#[test]
fn mass_ratios_of_1e6() {
    let mut rng = Rng(12);
    let model = chain(12, &mut rng, |i| if i % 2 == 0 { 1e3 } else { 1e-3 });
    check_inverse(&model, &mut rng);
}

#[test]
fn stretched_arm_singular_jacobian_regular_dynamics() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/planar_3r.urdf");
    let model = urdyn::model_from_file(path, &BuildOptions::default())
        .unwrap()
        .model;
    let mut data = Data::new(&model);
    let plane = urdyn::MotionPlane::of(&model).unwrap();
    let q = [0.4, 0.0, 0.0]; // fully stretched: the task Jacobian loses rank
    let tool = model.link_frame_id("tool").unwrap();
    let j = urdyn::planar_jacobian(&model, &mut data, &plane, &q, tool).unwrap();
    let jj = DMatrix::from_fn(3, 3, |r, c| j[(r, c)]);
    assert!(jj.determinant().abs() < 1e-12);
    let mut rng = Rng(13);
    let qd = rng.vector(3, 1.0);
    let a = urdyn::forward_dynamics(&model, &mut data, &q, &qd, &[1.0, 2.0, 3.0]).unwrap();
    assert!(a.iter().all(|x| x.is_finite()));
}

#[test]
fn quaternions_near_unit_are_normalised_and_far_ones_rejected() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/branched.urdf");
    let model = urdyn::model_from_file(
        path,
        &BuildOptions {
            floating_base: true,
            ..Default::default()
        },
    )
    .unwrap()
    .model;
    let mut data = Data::new(&model);
    let mut rng = Rng(14);
    let q = model.random_configuration(|| rng.next_f64());
    let v = rng.vector(model.nv(), 1.0);
    let exact = urdyn::rnea(&model, &mut data, &q, &v, &v).unwrap().clone();
    let mut off = q.clone();
    for k in 3..7 {
        off[k] *= 1.0 + 1e-7;
    }
    let near = urdyn::rnea(&model, &mut data, &off, &v, &v)
        .unwrap()
        .clone();
    assert!((exact - near).norm() < 1e-9);
    for k in 3..7 {
        off[k] = q[k] * 1.01;
    }
    assert!(matches!(
        urdyn::rnea(&model, &mut data, &off, &v, &v),
        Err(InputError::Quaternion { .. })
    ));
}

#[test]
fn non_finite_and_wrong_length_inputs_are_typed_errors() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/planar_2r.urdf");
    let model = urdyn::model_from_file(path, &BuildOptions::default())
        .unwrap()
        .model;
    let mut data = Data::new(&model);
    let e = urdyn::rnea(&model, &mut data, &[0.0, f64::NAN], &[0.0; 2], &[0.0; 2]).unwrap_err();
    assert!(matches!(e, InputError::NonFinite { name: "q", index: 1, value } if value.is_nan()));
    assert!(matches!(
        urdyn::mass_matrix(&model, &mut data, &[0.0]),
        Err(InputError::Length {
            name: "q",
            expected: 2,
            got: 1
        })
    ));
    assert!(matches!(
        urdyn::coriolis_matrix(&model, &mut data, &[0.0; 2], &[0.0, f64::INFINITY]),
        Err(InputError::NonFinite {
            name: "qd",
            index: 1,
            ..
        })
    ));
    assert!(matches!(
        urdyn::forward_dynamics(&model, &mut data, &[0.0; 2], &[0.0; 2], &[1.0]),
        Err(urdyn::DynamicsError::Input(InputError::Length {
            name: "tau",
            ..
        }))
    ));
    assert!(matches!(
        urdyn::frame_jacobian(
            &model,
            &mut data,
            &[0.0; 2],
            999,
            urdyn::JacobianConvention::World
        ),
        Err(InputError::FrameIndex(999))
    ));
    assert!(matches!(
        model.frame_id("nope"),
        Err(InputError::UnknownFrame(_))
    ));
}

/// M, C, h and q̈ of a floating-base robot do not depend on where the base is. The world-frame
/// recursions (CRBA, Coriolis) work at the base's position, so they stay exact kilometres away
/// from the origin (with the world origin as reference M lost ε·|p|²: 1e-8 at 10 km).
#[test]
fn dynamics_do_not_depend_on_the_base_position() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/branched.urdf");
    let options = BuildOptions {
        floating_base: true,
        mimic: urdyn::MimicMode::Independent,
        ..Default::default()
    };
    let model = urdyn::model_from_file(path, &options).unwrap().model;
    let mut data = Data::new(&model);
    let mut rng = Rng(27);
    let q = model.random_configuration(|| rng.next_f64());
    let v = rng.vector(model.nv(), 1.0);
    let tau = rng.vector(model.nv(), 1.0);
    let eval = |data: &mut Data, q: &[f64]| {
        let m = urdyn::mass_matrix(&model, data, q).unwrap().clone();
        let c = urdyn::coriolis_matrix(&model, data, q, &v).unwrap().clone();
        let h = DMatrix::from_column_slice(model.nv(), 1, {
            urdyn::nonlinear_effects(&model, data, q, &v)
                .unwrap()
                .as_slice()
        });
        let a = DMatrix::from_column_slice(model.nv(), 1, {
            urdyn::forward_dynamics(&model, data, q, &v, &tau)
                .unwrap()
                .as_slice()
        });
        [m, c, h, a]
    };
    let at_origin = eval(&mut data, &q);
    for offset in [1e2, 1e4] {
        let mut far = q.clone();
        far[0] += offset;
        far[1] -= 0.5 * offset;
        far[2] += 0.25 * offset;
        for (a, b) in eval(&mut data, &far).iter().zip(&at_origin) {
            let rel = (a - b).abs().max() / b.abs().max();
            assert!(rel < 1e-14, "offset {offset} m: relative change {rel:e}");
        }
        // The stored placements are the true world ones.
        urdyn::mass_matrix(&model, &mut data, &far).unwrap();
        assert!((data.world_x_body()[1].translation.x - (q[0] + offset)).abs() < 1e-9);
    }
}

/// A prismatic–revolute–prismatic chain with its last slider 10 000 km out: the hinge sees
/// an inertia ~1e14 kg·m², the first slider ~2 kg. The singularity test compares each pivot
/// with its own scale, so forward dynamics succeeds and agrees with a Cholesky solve of M
/// (a test against the largest entry of Iᴬ called the first slider singular).
#[test]
fn no_false_singularity_for_a_slider_far_out() {
    let urdf = r#"<robot name="prp"><link name="base"/>
      <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
      <link name="b"><inertial><mass value="0.5"/><origin xyz="0.1 0 0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
      <link name="c"><inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
      <joint name="j1" type="prismatic"><parent link="base"/><child link="a"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
      <joint name="j3" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/><limit lower="-1e8" upper="1e8" effort="1" velocity="1"/></joint>
    </robot>"#;
    let model = urdyn::model_from_str(urdf, &BuildOptions::default())
        .unwrap()
        .model;
    let mut data = Data::new(&model);
    for q3 in [1.0, 1e4, 1e7] {
        let q = [0.2, 0.7, q3];
        let (qd, tau) = ([0.1, -0.2, 0.3], [1.0, 2.0, -1.0]);
        let a = urdyn::forward_dynamics(&model, &mut data, &q, &qd, &tau)
            .unwrap_or_else(|e| panic!("q3 = {q3}: {e}"))
            .clone();
        let m = urdyn::mass_matrix(&model, &mut data, &q).unwrap().clone();
        let h = urdyn::nonlinear_effects(&model, &mut data, &q, &qd)
            .unwrap()
            .clone();
        let want = m
            .clone()
            .cholesky()
            .unwrap()
            .solve(&(nalgebra::DVector::from_column_slice(&tau) - &h));
        for i in 0..3 {
            assert!(
                (a[i] - want[i]).abs() <= 1e-6 * want[i].abs().max(1e-12),
                "q3 = {q3}: q̈ = {a:?}, Cholesky {want:?}"
            );
        }
    }
}

/// A fixed-base robot far from the world origin — welded there by an offset mount, or carried
/// there by a first slider — has the same M and C as at the origin: the world-frame
/// recursions are centred on the robot (with the world origin they lost 7e-4 relative at
/// 1000 km), and M q̈ + h = τ holds.
#[test]
fn fixed_base_far_from_the_origin_keeps_m_and_c_exact() {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/branched.urdf"),
    )
    .unwrap();
    let options = BuildOptions {
        mimic: urdyn::MimicMode::Independent,
        ..Default::default()
    };
    let near = urdyn::model_from_str(&text, &options).unwrap().model;
    let root = near.root_link().to_string();
    let wrap = |joint: &str| {
        text.replacen(
            "</robot>",
            &format!("<link name=\"far_world\"/>{joint}</robot>"),
            1,
        )
        .replace("{root}", &root)
    };
    let mounted = wrap(
        r#"<joint name="mount" type="fixed"><parent link="far_world"/><child link="{root}"/><origin xyz="1e6 -5e5 2.5e5" rpy="0.3 -0.2 0.1"/></joint>"#,
    );
    let slid = wrap(
        r#"<link name="carriage"><inertial><mass value="3"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
        <joint name="rail" type="prismatic"><parent link="far_world"/><child link="carriage"/><axis xyz="1 0 0"/><limit lower="-1e7" upper="1e7" effort="1" velocity="1"/></joint>
        <joint name="mount" type="fixed"><parent link="carriage"/><child link="{root}"/></joint>"#,
    );
    let mounted = urdyn::model_from_str(&mounted, &options).unwrap().model;
    let slid = urdyn::model_from_str(&slid, &options).unwrap().model;
    let mut rng = Rng(31);
    let q = near.random_configuration(|| rng.next_f64());
    let v = rng.vector(near.nv(), 1.0);
    let m_and_c = |model: &urdyn::Model, q: &[f64], v: &[f64]| {
        let mut data = Data::new(model);
        let m = urdyn::mass_matrix(model, &mut data, q).unwrap().clone();
        let c = urdyn::coriolis_matrix(model, &mut data, q, v)
            .unwrap()
            .clone();
        (m, c)
    };
    let close = |a: &DMatrix<f64>, b: &DMatrix<f64>, what: &str| {
        let rel = (a - b).abs().max() / b.abs().max();
        assert!(rel < 1e-13, "{what}: relative difference {rel:e}");
    };
    let (m0, c0) = m_and_c(&near, &q, &v);
    // The mount rotates the robot, but M and C are in joint space: unchanged.
    let (m1, c1) = m_and_c(&mounted, &q, &v);
    close(&m1, &m0, "M mounted 1000 km out");
    close(&c1, &c0, "C mounted 1000 km out");
    // On the slider: the same robot at 0 and at 1000 km along the rail.
    let at = |x: f64| {
        let mut qs = vec![x];
        qs.extend_from_slice(&q);
        qs
    };
    let mut vs = vec![0.4];
    vs.extend(v.iter());
    let (ma, ca) = m_and_c(&slid, &at(0.0), &vs);
    let (mb, cb) = m_and_c(&slid, &at(1e6), &vs);
    close(&mb, &ma, "M on a slider at 1000 km");
    close(&cb, &ca, "C on a slider at 1000 km");
}

/// Random robots carried by one to three sliders (random axes) at the root: wherever the
/// sliders put them, up to 1e7 m out, every joint-space quantity is what it is with the sliders
/// at 0 (the world-axis recursions work about each body's own origin; centring on the base
/// alone lost 4.5e-5 of M at 1e6 m and made M⁻¹ "singular" at 1e7 m).
#[test]
fn random_robots_on_far_sliders_have_the_dynamics_they_have_at_the_origin() {
    let mut rng = Rng(2024);
    for case in 0..24 {
        let links = 2 + rng.below(6);
        let mut b = common::random_tree(&mut rng, links, false, false);
        let sliders = 1 + rng.below(3);
        b.link("w", None);
        for s in 0..sliders {
            let (parent, child) = (
                if s == 0 {
                    "w".to_string()
                } else {
                    format!("s{s}")
                },
                if s + 1 == sliders {
                    "l0".to_string()
                } else {
                    format!("s{}", s + 1)
                },
            );
            if s + 1 < sliders {
                b.link(child.clone(), Some(random_inertia(&mut rng)));
            }
            b.joint(JointSpec {
                name: format!("slider{s}"),
                parent,
                child,
                origin: Transform::new(
                    rpy_to_matrix(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0.0),
                    rng.vec3(0.5),
                ),
                joint_type: JointType::Prismatic {
                    axis: rng.vec3(1.0) + Vector3::new(0.1, 0.0, 0.0),
                    limits: JointLimits::UNBOUNDED,
                },
                mimic: None,
            });
        }
        let model = b.build(&BuildOptions::default()).unwrap();
        let slider_cols: Vec<usize> = (0..sliders)
            .map(|s| {
                let name = format!("slider{s}");
                model
                    .joints()
                    .iter()
                    .find(|j| j.name() == name)
                    .unwrap()
                    .idx_q()
            })
            .collect();
        let mut q0 = model.random_configuration(|| rng.next_f64());
        for &c in &slider_cols {
            q0[c] = 0.0;
        }
        let mut far = q0.clone();
        for &c in &slider_cols {
            far[c] = rng.uniform(-1e7, 1e7);
        }
        let (qd, qdd, tau) = (
            rng.vector(model.nv(), 1.0),
            rng.vector(model.nv(), 1.0),
            rng.vector(model.nv(), 1.0),
        );
        let all = |q: &[f64]| -> Vec<(&'static str, DMatrix<f64>)> {
            let mut d = Data::new(&model);
            let m = urdyn::mass_matrix(&model, &mut d, q).unwrap().clone();
            let c = urdyn::coriolis_matrix(&model, &mut d, q, &qd)
                .unwrap()
                .clone();
            let h = urdyn::nonlinear_effects(&model, &mut d, q, &qd)
                .unwrap()
                .clone();
            let t = urdyn::rnea(&model, &mut d, q, &qd, &qdd).unwrap().clone();
            let a = urdyn::forward_dynamics(&model, &mut d, q, &qd, &tau)
                .unwrap()
                .clone();
            let (dq, dv) = urdyn::rnea_derivatives(&model, &mut d, q, &qd, &qdd).unwrap();
            let (dq, dv) = (dq.clone(), dv.clone());
            let minv = urdyn::mass_matrix_inverse(&model, &mut d, q)
                .unwrap()
                .clone();
            let (aq, av, _) = urdyn::aba_derivatives(&model, &mut d, q, &qd, &tau).unwrap();
            let (aq, av) = (aq.clone(), av.clone());
            let col =
                |v: nalgebra::DVector<f64>| DMatrix::from_column_slice(v.len(), 1, v.as_slice());
            vec![
                ("M", m),
                ("C", c),
                ("h", col(h)),
                ("tau", col(t)),
                ("qdd", col(a)),
                ("dtau_dq", dq),
                ("dtau_dqd", dv),
                ("Minv", minv),
                ("dqdd_dq", aq),
                ("dqdd_dqd", av),
            ]
        };
        for ((name, a), (_, b)) in all(&far).into_iter().zip(all(&q0)) {
            let rel = (&a - &b).abs().max() / b.abs().max().max(1e-300);
            assert!(
                rel <= 1e-12,
                "case {case}: {name} at sliders {:?} differs from the origin by {rel:e} relative",
                slider_cols.iter().map(|&c| far[c]).collect::<Vec<_>>()
            );
        }
    }
}

/// A link of length L upstream of joint k changes nothing of the dynamics of joint k and its
/// descendants among themselves (the lower-right blocks of M, and of C with the upstream
/// joints at rest): checked for L up to 1e10 on random chains, where expressing every inertia
/// about one point cancelled ε L² of them (M22 of a 2R arm read 1.5037 for 1.25 at L = 1e8 and
/// −31145 at 1e10).
#[test]
fn long_links_cost_no_digits_of_the_dynamics_beyond_them() {
    let build = |seed: u64, k: usize, scale: f64| {
        let mut rng = Rng(seed);
        let n = 6;
        let mut b = ModelBuilder::new("chain");
        b.link("l0", None);
        for i in 1..=n {
            b.link(format!("l{i}"), Some(random_inertia(&mut rng)));
            let mut p = rng.vec3(0.3);
            if i == k {
                p *= scale;
            }
            b.joint(JointSpec {
                name: format!("j{i}"),
                parent: format!("l{}", i - 1),
                child: format!("l{i}"),
                origin: Transform::new(
                    rpy_to_matrix(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0.0),
                    p,
                ),
                joint_type: JointType::Revolute {
                    axis: rng.vec3(1.0) + Vector3::new(0.0, 0.0, 0.3),
                    limits: JointLimits::UNBOUNDED,
                },
                mimic: None,
            });
        }
        b.build(&BuildOptions::default()).unwrap()
    };
    for seed in 0..12u64 {
        let k = 2 + (seed as usize % 5); // joints k..=6 (1-based) beyond the long link
        let base = build(seed, k, 1.0);
        let mut rng = Rng(seed + 100);
        let q = rng.vector(6, 3.0);
        let mut qd = rng.vector(6, 1.0);
        for v in qd.iter_mut().take(k - 1) {
            *v = 0.0;
        }
        let block = |model: &urdyn::Model| {
            let mut d = Data::new(model);
            let m = urdyn::mass_matrix(model, &mut d, &q).unwrap().clone();
            let c = urdyn::coriolis_matrix(model, &mut d, &q, &qd)
                .unwrap()
                .clone();
            let r = k - 1..6;
            (
                m.view((k - 1, k - 1), (r.len(), r.len())).into_owned(),
                c.view((k - 1, k - 1), (r.len(), r.len())).into_owned(),
            )
        };
        let (m0, c0) = block(&base);
        for scale in [1e3, 1e6, 1e10] {
            let (m1, c1) = block(&build(seed, k, scale));
            let rm = (&m1 - &m0).abs().max() / m0.abs().max();
            let rc = (&c1 - &c0).abs().max() / c0.abs().max().max(1e-300);
            assert!(
                rm <= 1e-12,
                "seed {seed}, L×{scale:e}: M block differs by {rm:e}"
            );
            assert!(
                rc <= 1e-12,
                "seed {seed}, L×{scale:e}: C block differs by {rc:e}"
            );
        }
    }
}
