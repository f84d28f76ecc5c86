//! Checks of every joint kind against independent computations: the specialised placements
//! against plain products, the configuration operations against each other and their
//! Jacobians against central finite differences in the tangent space.

use super::*;
use nalgebra::DMatrix;

fn kinds() -> Vec<JointKind> {
    let general = Axis::General(Vector3::new(0.6, 0.0, 0.8));
    let mut out = vec![JointKind::PLANAR, JointKind::FLOATING];
    for index in 0..3 {
        for sign in [1.0, -1.0] {
            let a = Axis::Principal { index, sign };
            out.extend([
                JointKind::revolute(a),
                JointKind::prismatic(a),
                JointKind::helical(a, 0.05),
            ]);
        }
    }
    out.extend([
        JointKind::revolute(general),
        JointKind::prismatic(general),
        JointKind::helical(general, -0.2),
    ]);
    out
}

fn sample_q(kind: &JointKind, seed: u64) -> Vec<f64> {
    let mut rng = crate::SplitMix64(seed);
    let mut q = vec![0.0; kind.nq()];
    kind.random(&JointLimits::UNBOUNDED, &mut || rng.next_f64(), &mut q);
    q
}

fn close(a: &Transform, b: &Transform, tol: f64) -> bool {
    (a.rotation - b.rotation).norm() < tol && (a.translation - b.translation).norm() < tol
}

#[test]
fn specialised_placements_match_the_products() {
    let parent = Transform::new(
        urdyn_spatial::rpy_to_matrix(-0.4, 0.9, 2.1),
        Vector3::new(-0.3, 0.5, 0.2),
    );
    let rotations = [
        (nalgebra::Matrix3::identity(), PlacementRotation::Identity),
        (
            urdyn_spatial::rpy_to_matrix(std::f64::consts::FRAC_PI_2, 0.0, 0.0),
            PlacementRotation::AboutAxis(0),
        ),
        (
            urdyn_spatial::rpy_to_matrix(0.0, -0.7, 0.0),
            PlacementRotation::AboutAxis(1),
        ),
        (
            urdyn_spatial::rpy_to_matrix(0.0, 0.0, 2.5),
            PlacementRotation::AboutAxis(2),
        ),
        (
            urdyn_spatial::rpy_to_matrix(0.3, -0.2, 1.1),
            PlacementRotation::General,
        ),
    ];
    for (rotation, class) in rotations {
        let placement = Placement::new(Transform::new(rotation, Vector3::new(0.1, 0.2, -0.3)));
        assert_eq!(placement.rotation_class(), class);
        for kind in kinds() {
            let q = sample_q(&kind, 7);
            let local = *placement.transform() * kind.transform(&q);
            let world = parent * local;
            let (l, w) = kind.place(&placement, &q, &parent);
            assert!(
                close(&l, &local, 1e-15) && close(&w, &world, 1e-15),
                "{kind:?} {class:?}"
            );
            assert!(close(&kind.place_in_parent(&placement, &q), &local, 1e-15));
            assert!(close(
                &kind.place_in_world(&placement, &q, &parent),
                &world,
                1e-15
            ));
            let mut all = vec![f64::NAN; 6 * kind.nv()];
            kind.columns_in(&world, &mut all);
            for k in 0..kind.nv() {
                let a = kind.column_in(k, &world);
                let b = world.act_motion(&kind.column(k));
                assert!((a.to_vector() - b.to_vector()).norm() < 1e-15, "{kind:?}");
                let c = nalgebra::Vector6::from_column_slice(&all[6 * k..6 * k + 6]);
                assert!((c - b.to_vector()).norm() < 1e-15, "{kind:?} columns_in");
            }
            // A pure change of axes: the same as the placement with its translation zeroed.
            let axes = Transform::new(world.rotation, nalgebra::Vector3::zeros());
            let mut rotated = vec![f64::NAN; 6 * kind.nv()];
            kind.columns_rotated(&world.rotation, &mut rotated);
            for k in 0..kind.nv() {
                let b = axes.act_motion(&kind.column(k)).to_vector();
                let a = kind.column_rotated(k, &world.rotation).to_vector();
                let c = nalgebra::Vector6::from_column_slice(&rotated[6 * k..6 * k + 6]);
                assert!((a - b).norm() < 1e-15, "{kind:?} column_rotated");
                assert!((c - b).norm() < 1e-15, "{kind:?} columns_rotated");
            }
        }
    }
}

/// `S` is the derivative of `X_J(q ⊕ t eₖ)` at t = 0 (child-frame twist), `Sᵀ` its dual, and
/// `S v` the combination: checked by central differences of the placement.
#[test]
fn motion_subspace_is_the_derivative_of_the_placement() {
    for kind in kinds() {
        let q = sample_q(&kind, 11);
        let x = kind.transform(&q);
        let h = 1e-6;
        for k in 0..kind.nv() {
            let mut e = vec![0.0; kind.nv()];
            let (mut qp, mut qm) = (vec![0.0; kind.nq()], vec![0.0; kind.nq()]);
            e[k] = h;
            kind.integrate(&q, &e, &mut qp);
            e[k] = -h;
            kind.integrate(&q, &e, &mut qm);
            let (xp, xm) = (kind.transform(&qp), kind.transform(&qm));
            // Child-frame twist: ẋ = R ω×,  v = Rᵀ ṗ.
            let rdot = (xp.rotation - xm.rotation) / (2.0 * h);
            let w = x.rotation.transpose() * rdot;
            let omega = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            let lin = x.rotation.transpose() * (xp.translation - xm.translation) / (2.0 * h);
            let s = kind.column(k);
            assert!(
                (s.angular - omega).norm() < 1e-8 && (s.linear - lin).norm() < 1e-8,
                "{kind:?} column {k}"
            );
            let f = Force::new(Vector3::new(0.3, -1.1, 0.7), Vector3::new(-0.2, 0.4, 1.3));
            assert!((kind.project(&f, k) - s.dot(&f)).abs() < 1e-15);
        }
        let v: Vec<f64> = (0..kind.nv()).map(|k| 0.3 - 0.2 * k as f64).collect();
        let sv = (0..kind.nv()).fold(Motion::zero(), |acc, k| acc + kind.column(k) * v[k]);
        assert!((kind.motion(&v).to_vector() - sv.to_vector()).norm() < 1e-15);
    }
}

#[test]
fn difference_inverts_integrate_and_rates_match() {
    for kind in kinds() {
        for seed in 0..8 {
            let q = sample_q(&kind, seed);
            let v: Vec<f64> = (0..kind.nv())
                .map(|k| 0.7 * ((seed + k as u64) as f64).sin())
                .collect();
            let mut q1 = vec![0.0; kind.nq()];
            kind.integrate(&q, &v, &mut q1);
            let mut d = vec![0.0; kind.nv()];
            kind.difference(&q, &q1, &mut d);
            for k in 0..kind.nv() {
                assert!((d[k] - v[k]).abs() < 1e-12, "{kind:?}: {d:?} vs {v:?}");
            }
            // q̇ = R(q) v: the rate of q ⊕ t v at t = 0.
            let h = 1e-6;
            let step = |t: f64| {
                let mut out = vec![0.0; kind.nq()];
                let vt: Vec<f64> = v.iter().map(|x| x * t).collect();
                kind.integrate(&q, &vt, &mut out);
                out
            };
            let (qp, qm) = (step(h), step(-h));
            let r = kind.rate_matrix(&q);
            for i in 0..kind.nq() {
                let fd = (qp[i] - qm[i]) / (2.0 * h);
                let an: f64 = (0..kind.nv()).map(|k| r[(i, k)] * v[k]).sum();
                assert!((fd - an).abs() < 1e-8, "{kind:?} rate {i}");
            }
            // Ṙ along the same motion.
            let rd = kind.rate_matrix_dot(&q, &v);
            let (rp, rm) = (kind.rate_matrix(&qp), kind.rate_matrix(&qm));
            assert!(
                ((rp - rm) / (2.0 * h) - rd).norm() < 1e-7,
                "{kind:?} rate dot"
            );
        }
    }
}

#[test]
fn configuration_jacobians_match_finite_differences() {
    for kind in kinds() {
        let nv = kind.nv();
        for seed in 0..4 {
            let q = sample_q(&kind, 100 + seed);
            let v: Vec<f64> = (0..nv)
                .map(|k| 0.9 * ((3 * seed + k as u64) as f64).cos())
                .collect();
            let q1 = sample_q(&kind, 200 + seed);
            let (dq, dv) = kind.integrate_jacobians(&q, &v);
            let (d0, d1) = kind.difference_jacobians(&q, &q1);
            let h = 1e-6;
            let plus = |q: &[f64], e: &[f64]| {
                let mut out = vec![0.0; kind.nq()];
                kind.integrate(q, e, &mut out);
                out
            };
            let minus = |a: &[f64], b: &[f64]| {
                let mut out = vec![0.0; nv];
                kind.difference(b, a, &mut out); // a ⊖ b
                out
            };
            let base = plus(&q, &v);
            let mut num = [
                DMatrix::zeros(nv, nv),
                DMatrix::zeros(nv, nv),
                DMatrix::zeros(nv, nv),
                DMatrix::zeros(nv, nv),
            ];
            for k in 0..nv {
                let mut e = vec![0.0; nv];
                for (sgn, w) in [(1.0, 0.5 / h), (-1.0, -0.5 / h)] {
                    e[k] = sgn * h;
                    // ∂(q ⊕ v)/∂q: (q ⊕ δ) ⊕ v ⊖ (q ⊕ v).
                    let a = minus(&plus(&plus(&q, &e), &v), &base);
                    let vv: Vec<f64> = v.iter().zip(&e).map(|(x, y)| x + y).collect();
                    let b = minus(&plus(&q, &vv), &base);
                    let c = minus(&q1, &plus(&q, &e)); // ∂(q₁ ⊖ q₀)/∂q₀
                    let d = minus(&plus(&q1, &e), &q); // ∂(q₁ ⊖ q₀)/∂q₁
                    for i in 0..nv {
                        num[0][(i, k)] += w * a[i];
                        num[1][(i, k)] += w * b[i];
                        num[2][(i, k)] += w * c[i];
                        num[3][(i, k)] += w * d[i];
                    }
                }
            }
            for (m, an) in num.iter().zip([dq, dv, d0, d1]) {
                let an = an.view((0, 0), (nv, nv)).clone_owned();
                let err = (m - DMatrix::from_iterator(nv, nv, an.iter().copied()))
                    .abs()
                    .max();
                assert!(err < 1e-6, "{kind:?}: FD\n{m}\nanalytic\n{an}");
            }
        }
    }
}

#[test]
fn aba_steps_match_the_dense_formulas() {
    // Against D = SᵀIᴬS, U = IᴬS, Iᵃ = Iᴬ − U D⁻¹ Uᵀ formed densely.
    let a = nalgebra::Matrix6::<f64>::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4);
    let ia = a * a.transpose() + nalgebra::Matrix6::identity();
    let pa = Force::new(Vector3::new(0.3, -0.2, 0.5), Vector3::new(0.1, 0.7, -0.4));
    let c = Motion::new(Vector3::new(-0.1, 0.2, 0.05), Vector3::new(0.3, -0.6, 0.2));
    for kind in kinds() {
        let nv = kind.nv();
        let s = DMatrix::from_fn(6, nv, |r, k| kind.column(k).to_vector()[r]);
        let iad = DMatrix::from_iterator(6, 6, ia.iter().copied());
        let u = &iad * &s;
        let d = s.transpose() * &u;
        let dinv = d.clone().try_inverse().unwrap();
        let tau: Vec<f64> = (0..nv).map(|k| 0.2 * k as f64 - 0.3).collect();
        let uvec = DMatrix::from_column_slice(nv, 1, &tau)
            - s.transpose() * DMatrix::from_column_slice(6, 1, pa.to_vector().as_slice());
        let iam = &iad - &u * &dinv * u.transpose();
        let pam = DMatrix::from_column_slice(6, 1, pa.to_vector().as_slice())
            + &iam * DMatrix::from_column_slice(6, 1, c.to_vector().as_slice())
            + &u * &dinv * &uvec;
        let mut step = ArticulatedStep::<f64>::zero();
        let (gi, gp) = kind
            .aba_backward(&ia, &pa, &c, &tau, &mut step, true)
            .unwrap()
            .unwrap();
        assert!(
            (DMatrix::from_iterator(6, 6, gi.iter().copied()) - iam)
                .abs()
                .max()
                < 1e-12,
            "{kind:?}"
        );
        assert!(
            (DMatrix::from_column_slice(6, 1, gp.as_slice()) - pam)
                .abs()
                .max()
                < 1e-12,
            "{kind:?}"
        );
        let acc = Motion::new(Vector3::new(0.4, 0.1, -0.3), Vector3::new(0.2, 0.0, 0.5));
        let mut qdd = vec![0.0; nv];
        let out = kind.aba_forward(&step, &acc, &mut qdd);
        let want = &dinv
            * (&uvec
                - u.transpose() * DMatrix::from_column_slice(6, 1, acc.to_vector().as_slice()));
        for k in 0..nv {
            assert!((qdd[k] - want[k]).abs() < 1e-12, "{kind:?}");
        }
        let sq = (0..nv).fold(acc, |m, k| m + kind.column(k) * qdd[k]);
        assert!((out.to_vector() - sq.to_vector()).norm() < 1e-12);
        // A joint that sees no inertia is refused.
        let zero = nalgebra::Matrix6::zeros();
        assert!(
            kind.aba_backward(&zero, &pa, &c, &tau, &mut step, true)
                .is_err()
        );
    }
}

/// Units agree with the motion each coordinate makes: one per coordinate, `m` for a
/// translation, `rad` for a rotation (a screw's coordinate is its angle), and the velocity unit
/// is the coordinate's per second (quaternion components, unitless, have angular rates).
#[test]
fn units_follow_the_geometry() {
    for kind in kinds() {
        let (cu, vu) = (kind.coordinate_units(), kind.velocity_units());
        assert_eq!((cu.len(), vu.len()), (kind.nq(), kind.nv()), "{kind:?}");
        let expected: &[&str] = match kind.geometry() {
            MotionGeometry::Rotation(_) | MotionGeometry::Screw { .. } => &["rad"],
            MotionGeometry::Translation(_) => &["m"],
            MotionGeometry::Plane { .. } => &["m", "m", "rad"],
            MotionGeometry::Free => &["m", "m", "m", "1", "1", "1", "1"],
        };
        assert_eq!(cu, expected, "{kind:?}");
        let rates: Vec<String> = match kind.geometry() {
            MotionGeometry::Free => ["m", "m", "m", "rad", "rad", "rad"]
                .map(|u| format!("{u}/s"))
                .to_vec(),
            _ => cu.iter().map(|u| format!("{u}/s")).collect(),
        };
        assert_eq!(vu, rates, "{kind:?}");
    }
}
