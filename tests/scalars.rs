//! The core in other number types: dual numbers against the analytical derivatives, the
//! regressors against the algorithms they linearise, `f32` against `f64`, and the
//! value-dependent branches (series switches, pivots, quaternion normalisation, finiteness
//! checks) keeping the derivative parts right. Random trees with floating bases, planar,
//! helical and mimic joints, and the shipped robots.

mod common;

use common::{Rng, options, random_tree, shipped_models};
use nalgebra::DMatrix;
use urdyn::autodiff::{ForwardDiff, Wrt};
use urdyn::{Data, Dual, Model, Real};

fn close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>, rtol: f64) {
    assert_eq!(got.shape(), want.shape(), "{what}: shapes");
    let scale = 1.0 + want.abs().max();
    let err = (got - want).abs().max();
    assert!(
        err <= rtol * scale,
        "{what}: error {err:e} (scale {scale:e})\ngot {got}\nwant {want}"
    );
}

/// Random trees (every fourth with a floating base; mimic and planar joints allowed) and
/// the shipped robots (fixed and floating).
fn models() -> Vec<Model> {
    let mut rng = Rng(2024);
    let mut out = Vec::new();
    for k in 0..24 {
        let n = 2 + k % 7;
        let b = random_tree(&mut rng, n, k % 3 == 0, k % 5 == 0);
        out.push(b.build(&options(k % 4 == 0)).unwrap());
    }
    out.extend(shipped_models());
    out
}

fn state(model: &Model, rng: &mut Rng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let q = model.random_configuration(|| rng.next_f64());
    (q, rng.vector(model.nv(), 1.5), rng.vector(model.nv(), 1.5))
}

/// Forward-mode AD of RNEA (through `q ⊕ δ` for the configuration) equals the analytical
/// `rnea_derivatives` to 1e-12.
#[test]
fn dual_numbers_through_rnea_equal_the_analytical_derivatives() {
    let mut rng = Rng(7);
    for model in models() {
        let mut data = Data::new(&model);
        let mut ad = ForwardDiff::<4>::new(&model);
        for _ in 0..2 {
            let (q, v, a) = state(&model, &mut rng);
            let (dq, dv) = urdyn::rnea_derivatives(&model, &mut data, &q, &v, &a).unwrap();
            let (dq, dv) = (dq.clone(), dv.clone());
            let m = urdyn::mass_matrix(&model, &mut data, &q).unwrap().clone();
            let rnea =
                |m: &Model<Dual<f64, 4>>, d: &mut Data<Dual<f64, 4>>, q: &[_], v: &[_], a: &[_]| {
                    Ok(urdyn::rnea(m, d, q, v, a)?.as_slice().to_vec())
                };
            let name = model.name().to_string();
            close(
                &format!("{name} ∂τ/∂q"),
                &ad.jacobian(Wrt::Q, &q, &v, &a, rnea).unwrap(),
                &dq,
                1e-12,
            );
            close(
                &format!("{name} ∂τ/∂q̇"),
                &ad.jacobian(Wrt::V, &q, &v, &a, rnea).unwrap(),
                &dv,
                1e-12,
            );
            close(
                &format!("{name} ∂τ/∂q̈"),
                &ad.jacobian(Wrt::A, &q, &v, &a, rnea).unwrap(),
                &m,
                1e-12,
            );
        }
    }
}

/// Forward-mode AD of ABA (and of CRBA + Cholesky for mimic models) equals the analytical
/// `aba_derivatives` to 1e-12 (relative to the largest entry).
#[test]
fn dual_numbers_through_aba_equal_the_analytical_derivatives() {
    let mut rng = Rng(11);
    for model in models() {
        let mut data = Data::new(&model);
        let mut ad = ForwardDiff::<8>::new(&model);
        let (q, v, tau) = state(&model, &mut rng);
        let (dq, dv, minv) = match urdyn::aba_derivatives(&model, &mut data, &q, &v, &tau) {
            Ok((a, b, c)) => (a.clone(), b.clone(), c.clone()),
            Err(urdyn::DynamicsError::Singular { .. }) => continue, // a massless leaf
            Err(e) => panic!("{e}"),
        };
        let fd =
            |m: &Model<Dual<f64, 8>>, d: &mut Data<Dual<f64, 8>>, q: &[_], v: &[_], t: &[_]| {
                Ok(urdyn::forward_dynamics(m, d, q, v, t)?.as_slice().to_vec())
            };
        let name = model.name().to_string();
        close(
            &format!("{name} ∂q̈/∂q"),
            &ad.jacobian(Wrt::Q, &q, &v, &tau, fd).unwrap(),
            &dq,
            1e-12,
        );
        close(
            &format!("{name} ∂q̈/∂q̇"),
            &ad.jacobian(Wrt::V, &q, &v, &tau, fd).unwrap(),
            &dv,
            1e-12,
        );
        close(
            &format!("{name} ∂q̈/∂τ"),
            &ad.jacobian(Wrt::A, &q, &v, &tau, fd).unwrap(),
            &minv,
            1e-12,
        );
    }
}

/// `Y π = RNEA`, `Y_T π = T`, `Y_V π = V`, and the AD Jacobian of RNEA with respect to the
/// parameters is `Y` (RNEA is linear in them).
#[test]
fn the_regressors_linearise_the_algorithms() {
    let mut rng = Rng(13);
    for model in models() {
        let mut data = Data::new(&model);
        let pi = nalgebra::DVector::from_vec(model.dynamic_parameters());
        let (q, v, a) = state(&model, &mut rng);
        let tau = urdyn::rnea(&model, &mut data, &q, &v, &a).unwrap().clone();
        let y = urdyn::joint_torque_regressor(&model, &mut data, &q, &v, &a)
            .unwrap()
            .clone();
        let name = model.name().to_string();
        let scale = 1.0 + tau.amax();
        assert!((&y * &pi - &tau).amax() < 1e-12 * scale, "{name}: Y π ≠ τ");
        let t = urdyn::kinetic_energy(&model, &mut data, &q, &v).unwrap();
        let yt = urdyn::kinetic_energy_regressor(&model, &mut data, &q, &v).unwrap();
        assert!(
            (yt.dot(&pi) - t).abs() < 1e-12 * (1.0 + t.abs()),
            "{name}: Y_T π ≠ T"
        );
        let pe = urdyn::potential_energy(&model, &mut data, &q).unwrap();
        let yv = urdyn::potential_energy_regressor(&model, &mut data, &q).unwrap();
        assert!(
            (yv.dot(&pi) - pe).abs() < 1e-12 * (1.0 + pe.abs()),
            "{name}: Y_V π ≠ V"
        );
        if model.nbodies() < 12 {
            let mut ad = ForwardDiff::<8>::new(&model);
            let dp = ad
                .jacobian(Wrt::Parameters, &q, &v, &a, |m, d, q, v, a| {
                    Ok(urdyn::rnea(m, d, q, v, a)?.as_slice().to_vec())
                })
                .unwrap();
            close(&format!("{name} ∂τ/∂π"), &dp, &y, 1e-12);
        }
    }
}

/// The dynamic parameters round-trip and are validated before anything changes.
#[test]
fn dynamic_parameters_round_trip_and_are_validated() {
    let mut model = urdyn::model_from_str(urdyn::robots::BRANCHED, &Default::default())
        .unwrap()
        .model;
    let pi = model.dynamic_parameters();
    assert_eq!(pi.len(), 10 * (model.nbodies() - 1));
    assert_eq!(pi[0], model.inertias()[1].mass);
    let mut changed = pi.clone();
    changed[0] *= 2.0;
    model.set_dynamic_parameters(&changed).unwrap();
    assert_eq!(model.inertias()[1].mass, 2.0 * pi[0]);
    let before = model.dynamic_parameters();
    let mut bad = before.clone();
    bad[10] = -1.0;
    assert!(
        model
            .set_dynamic_parameters(&bad)
            .unwrap_err()
            .to_string()
            .contains("negative mass")
    );
    assert!(model.set_dynamic_parameters(&before[1..]).is_err());
    assert_eq!(
        model.dynamic_parameters(),
        before,
        "a refused vector changed nothing"
    );
}

/// RNEA, CRBA and ABA in `f32` on the shipped robots: within 1e-3 relative of `f64` for M and
/// τ, 1e-2 for q̈ (docs/scalars.md's table of example robots comes from
/// `examples/f32_accuracy.rs`).
#[test]
fn f32_follows_f64() {
    let mut rng = Rng(17);
    for (name, text) in urdyn::robots::ALL {
        let model = urdyn::model_from_str(text, &Default::default())
            .unwrap()
            .model;
        let m32 = model.cast::<f32>();
        let (mut d64, mut d32) = (Data::new(&model), Data::new(&m32));
        let (q, v, a) = state(&model, &mut rng);
        let c = |x: &[f64]| x.iter().map(|&x| x as f32).collect::<Vec<f32>>();
        let (q32, v32, a32) = (c(&q), c(&v), c(&a));
        let rel = |x: &[f32], y: &[f64]| {
            let s = y.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-9);
            x.iter()
                .zip(y)
                .fold(0.0f64, |m, (a, b)| m.max((*a as f64 - b).abs()))
                / s
        };
        let t64 = urdyn::rnea(&model, &mut d64, &q, &v, &a).unwrap().clone();
        let t32 = urdyn::rnea(&m32, &mut d32, &q32, &v32, &a32)
            .unwrap()
            .clone();
        assert!(rel(t32.as_slice(), t64.as_slice()) < 1e-3, "{name}: τ");
        let m64 = urdyn::mass_matrix(&model, &mut d64, &q).unwrap().clone();
        let mm32 = urdyn::mass_matrix(&m32, &mut d32, &q32).unwrap().clone();
        assert!(rel(mm32.as_slice(), m64.as_slice()) < 1e-3, "{name}: M");
        if let (Ok(x64), Ok(x32)) = (
            urdyn::aba(&model, &mut d64, &q, &v, t64.as_slice()).cloned(),
            urdyn::aba(&m32, &mut d32, &q32, &v32, t32.as_slice()).cloned(),
        ) {
            assert!(rel(x32.as_slice(), x64.as_slice()) < 1e-2, "{name}: q̈");
        }
    }
}

/// The series of the SE(3) exponential at δ = 0: the derivative of `q ⊕ δ` by dual numbers
/// equals `∂(q ⊕ δ)/∂δ = R(q)·J` — finite where a closed form in `θ = √(δ·δ)` would give
/// NaN (0·∞), and correct where a dropped derivative part would give 0.
#[test]
fn the_lie_series_switch_keeps_the_derivative_at_zero() {
    let model = urdyn::model_from_str(
        urdyn::robots::BRANCHED,
        &urdyn::BuildOptions {
            floating_base: true,
            ..Default::default()
        },
    )
    .unwrap()
    .model;
    type D = Dual<f64, 6>;
    let md = model.cast::<D>();
    let mut rng = Rng(3);
    let q = model.random_configuration(|| rng.next_f64());
    let delta: Vec<D> = (0..model.nv())
        .map(|k| {
            if k < 6 {
                D::variable(0.0, k)
            } else {
                D::constant(0.0)
            }
        })
        .collect();
    let qd: Vec<D> = q.iter().map(|&x| D::constant(x)).collect();
    let mut out = vec![D::constant(0.0); model.nq()];
    md.integrate(&qd, &delta, 1.0, &mut out).unwrap();
    assert!(out.iter().all(|x| x.is_finite()));
    // The position moves along the body axes: ∂p/∂δ_lin = R, ∂p/∂δ_ang = 0 at δ = 0.
    let rot = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        q[6], q[3], q[4], q[5],
    ))
    .to_rotation_matrix()
    .into_inner();
    for i in 0..3 {
        for k in 0..3 {
            assert!((out[i].eps[k] - rot[(i, k)]).abs() < 1e-15, "∂p{i}/∂v{k}");
            assert!(out[i].eps[3 + k].abs() < 1e-15);
        }
    }
    // The quaternion: ∂q/∂ω = ½ q ⊗ (e_k, 0), not zero.
    assert!((0..3).all(|k| (3..7).any(|i| out[i].eps[3 + k].abs() > 0.1)));
}

/// Quaternion normalisation: scaling the quaternion does not move the robot, so the
/// derivative of FK along `q_quat` itself (a radial direction) is zero — it would not be if
/// the normalisation saw only the real part.
#[test]
fn quaternion_normalisation_differentiates_exactly() {
    let model = urdyn::model_from_str(
        urdyn::robots::BRANCHED,
        &urdyn::BuildOptions {
            floating_base: true,
            ..Default::default()
        },
    )
    .unwrap()
    .model;
    type D = Dual<f64, 1>;
    let md = model.cast::<D>();
    let mut data = Data::new(&md);
    let mut rng = Rng(5);
    let q = model.random_configuration(|| rng.next_f64());
    let qd: Vec<D> = q
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            if (3..7).contains(&i) {
                D::new(x, [x])
            } else {
                D::constant(x)
            }
        })
        .collect();
    let frame = md.frames().len() - 1;
    urdyn::forward_kinematics(&md, &mut data, &qd).unwrap();
    let x = urdyn::frame_placement(&md, &data, frame).unwrap();
    for v in x.rotation.iter().chain(x.translation.iter()) {
        assert!(v.eps[0].abs() < 1e-14, "radial derivative {}", v.eps[0]);
    }
}

/// The input checks look at every part: a NaN derivative is refused like a NaN value.
#[test]
fn finiteness_checks_see_the_derivative_parts() {
    let model = urdyn::model_from_str(urdyn::robots::BRANCHED, &Default::default())
        .unwrap()
        .model;
    type D = Dual<f64, 1>;
    let md = model.cast::<D>();
    let mut data = Data::new(&md);
    let zero = vec![D::constant(0.0); model.nv()];
    let mut q = zero.clone();
    q[0] = D::new(0.1, [f64::NAN]);
    let err = urdyn::rnea(&md, &mut data, &q, &zero, &zero).unwrap_err();
    assert!(err.to_string().contains("q"), "{err}");
    assert!(urdyn::rnea(&md, &mut data, &zero, &zero, &zero).is_ok());
}
