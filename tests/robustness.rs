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
    let qd = rng.vector(model.nv, 1.0);
    let qdd = rng.vector(model.nv, 1.0);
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
    assert_eq!(model.nv, 200);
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
    let v = rng.vector(model.nv, 1.0);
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
    let v = rng.vector(model.nv, 1.0);
    let tau = rng.vector(model.nv, 1.0);
    let eval = |data: &mut Data, q: &[f64]| {
        let m = urdyn::mass_matrix(&model, data, q).unwrap().clone();
        let c = urdyn::coriolis_matrix(&model, data, q, &v).unwrap().clone();
        let h = DMatrix::from_column_slice(model.nv, 1, {
            urdyn::nonlinear_effects(&model, data, q, &v)
                .unwrap()
                .as_slice()
        });
        let a = DMatrix::from_column_slice(model.nv, 1, {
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
        assert!((data.world_x_body[1].translation.x - (q[0] + offset)).abs() < 1e-9);
    }
}
