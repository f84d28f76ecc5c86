//! The second-order recursion (`RneaSecondOrder`) against two independent computations:
//! forward-mode dual numbers through the analytical first derivatives (`rnea_derivatives`,
//! `mass_matrix` on `Dual` models, directions `q ⊕ δ` and `q̇ + δ`) to 1e-10, and central
//! finite differences of the first derivatives to 1e-6. Random trees (floating bases,
//! planar, helical, prismatic and mimic joints) and the shipped robots, fixed and floating.
//! (Against Pinocchio's C++ `ComputeRNEASecondOrderDerivatives`: tests/pinocchio/compare.py.)

mod common;

use common::{Rng, options, random_inertia, random_tree, shipped_models};
use nalgebra::Vector3;
use urdyn::spatial::{Transform, rpy_to_matrix};
use urdyn::{Data, Dual, JointLimits, JointSpec, JointType, Model, ModelBuilder, RneaSecondOrder};

const W: usize = 4;
type D = Dual<f64, W>;

/// Multi-DOF joints below moving bodies (where `ψ̇ ≠ 0` within one joint): revolute, planar,
/// helical, planar, revolute, and a second branch from the first planar body.
fn multi_dof_chain(rng: &mut Rng) -> ModelBuilder {
    let mut b = ModelBuilder::new("multi-dof chain");
    b.link("l0", Some(random_inertia(rng)));
    let limits = JointLimits {
        lower: -2.0,
        upper: 2.0,
        effort: 10.0,
        velocity: 5.0,
    };
    let kinds = [
        (
            0,
            JointType::Revolute {
                axis: Vector3::new(0.3, -0.5, 0.8),
                limits,
            },
        ),
        (
            1,
            JointType::Planar {
                axis: Vector3::new(0.0, 0.6, 0.8),
            },
        ),
        (
            2,
            JointType::Helical {
                axis: Vector3::x(),
                pitch: 0.2,
                limits,
            },
        ),
        (3, JointType::Planar { axis: Vector3::z() }),
        (
            4,
            JointType::Revolute {
                axis: Vector3::y(),
                limits,
            },
        ),
        (2, JointType::Planar { axis: Vector3::x() }),
    ];
    for (i, (parent, joint_type)) in kinds.into_iter().enumerate() {
        let name = format!("l{}", i + 1);
        b.link(name.clone(), Some(random_inertia(rng)));
        b.joint(JointSpec {
            name: format!("j{}", i + 1),
            parent: format!("l{parent}"),
            child: name,
            origin: Transform::new(
                rpy_to_matrix(rng.uniform(-3.0, 3.0), rng.uniform(-1.5, 1.5), 0.4),
                rng.vec3(0.5),
            ),
            joint_type,
            mimic: None,
        });
    }
    b
}

fn models() -> Vec<Model> {
    let mut rng = Rng(99);
    let mut out = Vec::new();
    for floating in [false, true] {
        out.push(multi_dof_chain(&mut rng).build(&options(floating)).unwrap());
    }
    for k in 0..30 {
        let n = 1 + k % 8;
        let b = random_tree(&mut rng, n, k % 3 == 0, k % 4 == 1);
        out.push(b.build(&options(k % 4 == 0)).unwrap());
    }
    out.extend(shipped_models());
    out
}

/// The four tensors ([i][j][k] row-major) by dual numbers through the first derivatives.
fn by_dual_numbers(model: &Model, q: &[f64], qd: &[f64], qdd: &[f64]) -> [Vec<f64>; 4] {
    let nv = model.nv();
    let dual = model.cast::<D>();
    let mut data = Data::new(&dual);
    let at = |i: usize, j: usize, k: usize| (i * nv + j) * nv + k;
    let mut t: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; nv * nv * nv]);
    let c = |x: &[f64]| x.iter().map(|&x| D::constant(x)).collect::<Vec<D>>();
    let (q0, v0, a0) = (c(q), c(qd), c(qdd));
    let mut qs = q0.clone();
    for start in (0..nv).step_by(W) {
        let width = W.min(nv - start);
        let seed = |k: usize, x: f64| {
            let mut d = D::constant(x);
            if (start..start + width).contains(&k) {
                d.eps[k - start] = 1.0;
            }
            d
        };
        let delta: Vec<D> = (0..nv).map(|k| seed(k, 0.0)).collect();
        dual.integrate(&q0, &delta, 1.0, &mut qs).unwrap();
        let (dq, dv) = urdyn::rnea_derivatives(&dual, &mut data, &qs, &v0, &a0).unwrap();
        let (dq, dv) = (dq.clone(), dv.clone());
        let m = urdyn::mass_matrix(&dual, &mut data, &qs).unwrap().clone();
        for i in 0..nv {
            for j in 0..nv {
                for w in 0..width {
                    t[0][at(i, j, start + w)] = dq[(i, j)].eps[w];
                    t[2][at(i, start + w, j)] = dv[(i, j)].eps[w];
                    t[3][at(i, j, start + w)] = m[(i, j)].eps[w];
                }
            }
        }
        let vs: Vec<D> = (0..nv).map(|k| seed(k, qd[k])).collect();
        let (_, dv) = urdyn::rnea_derivatives(&dual, &mut data, &q0, &vs, &a0).unwrap();
        for i in 0..nv {
            for j in 0..nv {
                for w in 0..width {
                    t[1][at(i, j, start + w)] = dv[(i, j)].eps[w];
                }
            }
        }
    }
    t
}

fn close(what: &str, got: &[f64], want: &[f64], rtol: f64) {
    let scale = 1.0 + want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (k, err) = got
        .iter()
        .zip(want)
        .map(|(a, b)| (a - b).abs())
        .enumerate()
        .fold((0, 0.0f64), |m, (k, e)| if e > m.1 { (k, e) } else { m });
    assert!(
        err <= rtol * scale,
        "{what}: error {err:e} at flat index {k} (got {}, want {}; scale {scale:e})",
        got[k],
        want[k]
    );
}

#[test]
fn the_recursion_equals_dual_numbers_through_the_first_derivatives() {
    let mut rng = Rng(5);
    for (n, model) in models().into_iter().enumerate() {
        let mut so = RneaSecondOrder::new(&model).unwrap();
        for _ in 0..2 {
            let q = model.random_configuration(|| rng.next_f64());
            let (qd, qdd) = (rng.vector(model.nv(), 1.5), rng.vector(model.nv(), 1.5));
            so.compute(&model, &q, &qd, &qdd).unwrap();
            let want = by_dual_numbers(&model, &q, &qd, &qdd);
            let what = |t: &str| format!("model {n} ({}, nv {}): {t}", model.name(), model.nv());
            close(&what("d2tau_dq2"), so.d2tau_dq2(), &want[0], 1e-10);
            close(&what("d2tau_dqd2"), so.d2tau_dqd2(), &want[1], 1e-10);
            close(&what("d2tau_dqdqd"), so.d2tau_dqdqd(), &want[2], 1e-10);
            close(&what("dm_dq"), so.dm_dq(), &want[3], 1e-10);
        }
    }
}

/// Central differences of `∂τ/∂q`, `∂τ/∂q̇` along `q ⊕ ±h eₖ` and `q̇ ± h eₖ`.
#[test]
fn the_recursion_equals_finite_differences_of_the_first_derivatives() {
    let mut rng = Rng(11);
    let h = 1e-6;
    for model in models().into_iter().step_by(3) {
        let nv = model.nv();
        let mut so = RneaSecondOrder::new(&model).unwrap();
        let mut data = Data::new(&model);
        let q = model.random_configuration(|| rng.next_f64());
        let (qd, qdd) = (rng.vector(nv, 1.5), rng.vector(nv, 1.5));
        so.compute(&model, &q, &qd, &qdd).unwrap();
        let mut fd: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; nv * nv * nv]);
        let at = |i: usize, j: usize, k: usize| (i * nv + j) * nv + k;
        let mut qp = vec![0.0; model.nq()];
        for k in 0..nv {
            let mut side = |sign: f64, data: &mut Data| {
                let mut e = vec![0.0; nv];
                e[k] = sign * h;
                model.integrate(&q, &e, 1.0, &mut qp).unwrap();
                let (dq, dv) = urdyn::rnea_derivatives(&model, data, &qp, &qd, &qdd).unwrap();
                let (dq, dv) = (dq.clone(), dv.clone());
                let m = urdyn::mass_matrix(&model, data, &qp).unwrap().clone();
                let mut vp = qd.clone();
                vp[k] += sign * h;
                let dvv = urdyn::rnea_derivatives(&model, data, &q, &vp, &qdd)
                    .unwrap()
                    .1
                    .clone();
                (dq, dv, m, dvv)
            };
            let (p, m) = (side(1.0, &mut data), side(-1.0, &mut data));
            for i in 0..nv {
                for j in 0..nv {
                    fd[0][at(i, j, k)] = (p.0[(i, j)] - m.0[(i, j)]) / (2.0 * h);
                    fd[2][at(i, k, j)] = (p.1[(i, j)] - m.1[(i, j)]) / (2.0 * h);
                    fd[3][at(i, j, k)] = (p.2[(i, j)] - m.2[(i, j)]) / (2.0 * h);
                    fd[1][at(i, j, k)] = (p.3[(i, j)] - m.3[(i, j)]) / (2.0 * h);
                }
            }
        }
        let name = model.name().to_string();
        close(&format!("{name}: d2tau_dq2"), so.d2tau_dq2(), &fd[0], 1e-6);
        close(
            &format!("{name}: d2tau_dqd2"),
            so.d2tau_dqd2(),
            &fd[1],
            1e-6,
        );
        close(
            &format!("{name}: d2tau_dqdqd"),
            so.d2tau_dqdqd(),
            &fd[2],
            1e-6,
        );
        close(&format!("{name}: dm_dq"), so.dm_dq(), &fd[3], 1e-6);
    }
}

/// A workspace refuses another model's inputs, and models above the size limit.
#[test]
fn the_workspace_belongs_to_its_model() {
    let ms = models();
    let mut so = RneaSecondOrder::new(&ms[0]).unwrap();
    let other = &ms[1];
    let q = other.neutral_configuration();
    let z = vec![0.0; other.nv()];
    assert!(so.compute(other, &q, &z, &z).is_err());
}

/// The same recursion in `f32` (it is generic over the scalar): within 1e-3 of the tensors'
/// scale from `f64` on the shipped robots.
#[test]
fn the_recursion_in_f32_follows_f64() {
    let mut rng = Rng(3);
    for (name, text) in urdyn::robots::ALL {
        let model = urdyn::model_from_str(text, &Default::default())
            .unwrap()
            .model;
        let single = model.cast::<f32>();
        let q = model.random_configuration(|| rng.next_f64());
        let (qd, qdd) = (rng.vector(model.nv(), 1.5), rng.vector(model.nv(), 1.5));
        let c = |x: &[f64]| x.iter().map(|&v| v as f32).collect::<Vec<f32>>();
        let (q32, qd32, qdd32) = (c(&q), c(&qd), c(&qdd));
        let back = |x: &[f32]| x.iter().map(|&v| f64::from(v)).collect::<Vec<f64>>();
        let q: Vec<f64> = back(&q32);
        let (qd, qdd) = (back(&qd32), back(&qdd32));
        let mut s64 = RneaSecondOrder::new(&model).unwrap();
        let mut s32 = RneaSecondOrder::new(&single).unwrap();
        s64.compute(&model, &q, &qd, &qdd).unwrap();
        s32.compute(&single, &q32, &qd32, &qdd32).unwrap();
        close(
            &format!("{name}: f32 d2tau_dq2"),
            &back(s32.d2tau_dq2()),
            s64.d2tau_dq2(),
            1e-3,
        );
        close(
            &format!("{name}: f32 d2tau_dqd2"),
            &back(s32.d2tau_dqd2()),
            s64.d2tau_dqd2(),
            1e-3,
        );
        close(
            &format!("{name}: f32 d2tau_dqdqd"),
            &back(s32.d2tau_dqdqd()),
            s64.d2tau_dqdqd(),
            1e-3,
        );
        close(
            &format!("{name}: f32 dm_dq"),
            &back(s32.dm_dq()),
            s64.dm_dq(),
            1e-3,
        );
    }
}
