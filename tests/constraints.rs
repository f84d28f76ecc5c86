//! Constraints and constrained dynamics against independent computations (Pinocchio is in
//! tests/pinocchio/constraints.py): the Jacobian and drift against finite differences of the
//! constraint velocity along the motion, constrained forward dynamics against a dense KKT
//! solve by nalgebra's LU, its derivatives against central differences, impulses (energy
//! never increases, post-impact velocity), loops on mimic models, and the errors.

mod common;

use common::{Rng, options, random_tree};
use nalgebra::{DMatrix, DVector};
use urdyn::spatial::{Transform, rpy_to_matrix};
use urdyn::{
    ConstrainedDynamics, ConstrainedDynamicsDerivatives, ConstraintError, ConstraintKind,
    ConstraintSet, ConstraintSpec, Data, JacobianConvention, Model, ProximalSettings,
};

const REFS: [JacobianConvention; 3] = [
    JacobianConvention::Local,
    JacobianConvention::WorldAligned,
    JacobianConvention::World,
];

/// Two link frames on different moving bodies, deepest first.
fn two_frames(model: &Model) -> Option<(String, String)> {
    let mut frames: Vec<(usize, &str)> = model
        .link_frames()
        .filter(|(_, f)| f.body != 0)
        .map(|(_, f)| (f.body, f.name.as_str()))
        .collect();
    frames.sort_by_key(|f| std::cmp::Reverse(f.0));
    let (b1, f1) = *frames.first()?;
    let (_, f2) = *frames.iter().find(|(b, _)| *b != b1)?;
    Some((f1.to_string(), f2.to_string()))
}

fn random_placement(rng: &mut Rng) -> Transform {
    Transform::new(
        rpy_to_matrix(
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.5, 1.5),
            rng.uniform(-3.0, 3.0),
        ),
        rng.vec3(0.3),
    )
}

fn spec(
    rng: &mut Rng,
    kind: ConstraintKind,
    f1: &str,
    f2: Option<&str>,
    reference: JacobianConvention,
    gains: bool,
) -> ConstraintSpec {
    ConstraintSpec {
        name: None,
        kind,
        frame1: f1.into(),
        placement1: random_placement(rng),
        frame2: f2.map(String::from),
        placement2: Some(random_placement(rng)),
        reference,
        kp: if gains { 7.0 } else { 0.0 },
        kd: if gains { 3.0 } else { 0.0 },
    }
}

/// Random trees (free-flyer or fixed, mimic joints followed), each with one constraint.
fn cases(rng: &mut Rng, count: usize) -> Vec<(Model, ConstraintSet, String)> {
    let mut out = Vec::new();
    while out.len() < count {
        let floating = rng.next_f64() < 0.5;
        let n = 4 + rng.below(4);
        let model = random_tree(rng, n, true, true)
            .build(&options(floating))
            .unwrap();
        let Some((f1, f2)) = two_frames(&model) else {
            continue;
        };
        let kind = if rng.next_f64() < 0.5 {
            ConstraintKind::Point
        } else {
            ConstraintKind::Frame
        };
        let reference = REFS[rng.below(3)];
        let closure = rng.next_f64() < 0.5;
        let gains = rng.next_f64() < 0.5;
        let s = spec(
            rng,
            kind,
            &f1,
            closure.then_some(f2.as_str()),
            reference,
            gains,
        );
        let label = format!(
            "{kind:?} {reference:?} closure={closure} floating={floating} mimic={}",
            model.has_mimic()
        );
        let set = ConstraintSet::new(&model, &[s]).unwrap();
        out.push((model, set, label));
    }
    out
}

fn state(model: &Model, rng: &mut Rng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let q = model.random_configuration(|| rng.next_f64());
    (q, rng.vector(model.nv(), 1.0), rng.vector(model.nv(), 2.0))
}

/// `J q̇` at `q ⊕ ε q̇` minus at `q ⊖ ε q̇`, over 2ε: `d/dt (J q̇)` at fixed `q̇`.
fn velocity_rate(
    model: &Model,
    set: &ConstraintSet,
    q: &[f64],
    qd: &[f64],
    eps: f64,
) -> DVector<f64> {
    let mut data = Data::new(model);
    let mut kin = urdyn::ConstraintKinematics::new(model, set);
    let mut at = |s: f64| {
        let mut qs = vec![0.0; model.nq()];
        model.integrate(q, qd, s * eps, &mut qs).unwrap();
        kin.compute(model, &mut data, set, &qs, Some(qd)).unwrap();
        kin.jacobian() * DVector::from_column_slice(qd)
    };
    (at(1.0) - at(-1.0)) / (2.0 * eps)
}

/// The drift is the time derivative of the constraint velocity where the rows are the time
/// derivative of a quantity (3-D world-aligned and world, 6-D local and world); 3-D local
/// rows are world-aligned rows rotated into c₁ (Pinocchio's frozen rotation), and 6-D
/// world-aligned rows are world rows moved to c₁'s origin (frozen point).
#[test]
fn jacobian_and_drift_match_differences_of_the_constraint_velocity() {
    let mut rng = Rng(91);
    for (model, set, label) in cases(&mut rng, 40) {
        let c = &set.constraints()[0];
        let (q, qd, _) = state(&model, &mut rng);
        let mut data = Data::new(&model);
        let mut kin = urdyn::ConstraintKinematics::new(&model, &set);
        kin.compute(&model, &mut data, &set, &q, Some(&qd)).unwrap();
        // J q̇ is the velocity rows.
        let jv = kin.jacobian() * DVector::from_column_slice(&qd);
        assert!(
            (&jv - kin.velocity()).amax() < 1e-12 * (1.0 + jv.amax()),
            "{label}: J q̇"
        );
        let exact = matches!(
            (c.kind(), c.reference()),
            (
                ConstraintKind::Point,
                JacobianConvention::WorldAligned | JacobianConvention::World
            ) | (
                ConstraintKind::Frame,
                JacobianConvention::Local | JacobianConvention::World
            )
        );
        if exact {
            let fd = velocity_rate(&model, &set, &q, &qd, 1e-5);
            let err = (&fd - kin.drift()).amax();
            assert!(
                err < 1e-6 * (1.0 + fd.amax()),
                "{label}: drift off by {err:e} ({fd} vs {})",
                kin.drift()
            );
        }
        // Position error: its rate is the velocity rows (3-D, for anchored constraints).
        if c.kind() == ConstraintKind::Point {
            let eps = 1e-6;
            let mut e = |s: f64| {
                let mut qs = vec![0.0; model.nq()];
                model.integrate(&q, &qd, s * eps, &mut qs).unwrap();
                let mut k2 = urdyn::ConstraintKinematics::new(&model, &set);
                k2.compute(&model, &mut data, &set, &qs, Some(&qd)).unwrap();
                k2.position_error().clone()
            };
            let rate = (e(1.0) - e(-1.0)) / (2.0 * eps);
            if c.reference() != JacobianConvention::Local && rate.amax() > 0.0 {
                assert!(
                    (&rate - &jv).amax() < 1e-6 * (1.0 + jv.amax()),
                    "{label}: ė_p"
                );
            }
        }
    }
}

/// `(q̈, −λ)` against nalgebra's LU of the full KKT matrix `[[M, −Jᵀ], [J, 0]]`.
#[test]
fn constrained_dynamics_match_a_dense_kkt_solve() {
    let mut rng = Rng(7);
    for (model, set, label) in cases(&mut rng, 40) {
        let (q, qd, tau) = state(&model, &mut rng);
        let mut data = Data::new(&model);
        let mut cd = ConstrainedDynamics::new(&model, &set);
        let res = cd.forward(
            &model,
            &mut data,
            &set,
            &q,
            &qd,
            &tau,
            &ProximalSettings::default(),
        );
        if let Err(ConstraintError::Redundant { .. }) = res {
            continue; // a constraint that cannot move at this configuration (checked below)
        }
        res.unwrap_or_else(|e| panic!("{label}: {e}"));
        let (nv, m) = (model.nv(), set.rows());
        let mm = urdyn::mass_matrix(&model, &mut data, &q).unwrap().clone();
        let h = urdyn::nonlinear_effects(&model, &mut data, &q, &qd)
            .unwrap()
            .clone();
        let kin = cd.kinematics();
        let mut k = DMatrix::zeros(nv + m, nv + m);
        k.view_mut((0, 0), (nv, nv)).copy_from(&mm);
        k.view_mut((0, nv), (nv, m))
            .copy_from(&(-kin.jacobian().transpose()));
        k.view_mut((nv, 0), (m, nv)).copy_from(kin.jacobian());
        let mut rhs = DVector::zeros(nv + m);
        rhs.rows_mut(0, nv)
            .copy_from(&(DVector::from_column_slice(&tau) - h));
        rhs.rows_mut(nv, m).copy_from(&(kin.target() - kin.drift()));
        let x = k.lu().solve(&rhs).expect("regular KKT");
        let err_a = (x.rows(0, nv) - cd.qdd()).amax() / (1.0 + x.rows(0, nv).amax());
        let err_l = (x.rows(nv, m) - cd.lambda()).amax() / (1.0 + x.rows(nv, m).amax());
        assert!(
            err_a < 1e-8 && err_l < 1e-8,
            "{label}: q̈ off by {err_a:e}, λ by {err_l:e}"
        );
    }
}

/// Central differences of `q̈` and `λ` (q ⊕ ε e_k, q̇ + ε e_k, τ + ε e_k).
#[test]
fn constrained_dynamics_derivatives_match_central_differences() {
    let mut rng = Rng(2026);
    let mut checked = 0;
    for (model, set, label) in cases(&mut rng, 50) {
        let (q, qd, tau) = state(&model, &mut rng);
        let mut data = Data::new(&model);
        let mut cd = ConstrainedDynamics::new(&model, &set);
        let settings = ProximalSettings::default();
        if cd
            .forward(&model, &mut data, &set, &q, &qd, &tau, &settings)
            .is_err()
        {
            continue;
        }
        // Central differences of an ill-conditioned solve are rounding noise (λ's noise grows
        // as cond(D) ε / step): such states are not a test of the derivatives.
        let sv = cd.delassus().clone().singular_values();
        let mm = urdyn::mass_matrix(&model, &mut data, &q)
            .unwrap()
            .clone()
            .singular_values();
        let cond = sv.max() / sv.min() * mm.max() / mm.min();
        if cond > 1e5 {
            continue;
        }
        let mut d = ConstrainedDynamicsDerivatives::new(&model, &set);
        d.compute(&model, &mut cd, &set, &q, &qd).unwrap();
        let (nv, eps) = (model.nv(), 1e-5);
        let solve = |q: &[f64], qd: &[f64], tau: &[f64]| {
            let mut c2 = ConstrainedDynamics::new(&model, &set);
            let mut d2 = Data::new(&model);
            c2.forward(&model, &mut d2, &set, q, qd, tau, &settings)
                .unwrap();
            (c2.qdd().clone(), c2.lambda().clone())
        };
        for k in 0..nv {
            let mut e = vec![0.0; nv];
            e[k] = eps;
            let (mut qp, mut qm) = (vec![0.0; model.nq()], vec![0.0; model.nq()]);
            model.integrate(&q, &e, 1.0, &mut qp).unwrap();
            model.integrate(&q, &e, -1.0, &mut qm).unwrap();
            let plus =
                |x: &[f64], s: f64| x.iter().zip(&e).map(|(a, b)| a + s * b).collect::<Vec<_>>();
            for (name, (ap, lp), (am, lm), da, dl) in [
                (
                    "q",
                    solve(&qp, &qd, &tau),
                    solve(&qm, &qd, &tau),
                    d.dqdd_dq(),
                    d.dlambda_dq(),
                ),
                (
                    "qd",
                    solve(&q, &plus(&qd, 1.0), &tau),
                    solve(&q, &plus(&qd, -1.0), &tau),
                    d.dqdd_dqd(),
                    d.dlambda_dqd(),
                ),
                (
                    "tau",
                    solve(&q, &qd, &plus(&tau, 1.0)),
                    solve(&q, &qd, &plus(&tau, -1.0)),
                    d.dqdd_dtau(),
                    d.dlambda_dtau(),
                ),
            ] {
                let fa = (ap - am) / (2.0 * eps);
                let fl = (lp - lm) / (2.0 * eps);
                let ea = (&fa - da.column(k)).amax() / (1.0 + fa.amax());
                let el = (&fl - dl.column(k)).amax() / (1.0 + fl.amax());
                assert!(
                    ea < 1e-5 && el < 1e-5,
                    "{label}: d/d{name}_{k}: q̈ {ea:e}, λ {el:e}"
                );
            }
        }
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} cases were regular");
}

/// `M (q̇⁺ − q̇⁻) = Jᵀ Λ`, `J q̇⁺ = −e J q̇⁻`, and the kinetic energy never increases.
#[test]
fn impulses_stop_the_constrained_motion_and_never_add_energy() {
    let mut rng = Rng(5);
    for (model, set, label) in cases(&mut rng, 40) {
        let (q, qd, _) = state(&model, &mut rng);
        let mut data = Data::new(&model);
        let mut cd = ConstrainedDynamics::new(&model, &set);
        for e in [0.0, 0.5, 1.0] {
            let v = match cd.impulse(
                &model,
                &mut data,
                &set,
                &q,
                &qd,
                e,
                &ProximalSettings::default(),
            ) {
                Ok(v) => v.clone(),
                Err(ConstraintError::Redundant { .. }) => continue,
                Err(err) => panic!("{label}: {err}"),
            };
            let t0 = urdyn::kinetic_energy(&model, &mut data, &q, &qd).unwrap();
            let t1 = urdyn::kinetic_energy(&model, &mut data, &q, v.as_slice()).unwrap();
            assert!(
                t1 <= t0 * (1.0 + 1e-12) + 1e-12,
                "{label}, e = {e}: T {t0} -> {t1}"
            );
            if e == 1.0 {
                assert!(
                    (t1 - t0).abs() <= 1e-9 * (1.0 + t0),
                    "{label}: an elastic impact keeps T"
                );
            }
            let j = cd.kinematics().jacobian().clone();
            let before = &j * DVector::from_column_slice(&qd);
            let after = &j * &v;
            assert!(
                (&after + &before * e).amax() < 1e-9 * (1.0 + before.amax()),
                "{label}: J q̇⁺"
            );
            let mm = urdyn::mass_matrix(&model, &mut data, &q).unwrap().clone();
            let lhs = mm * (&v - DVector::from_column_slice(&qd));
            let rhs = j.transpose() * cd.lambda();
            assert!(
                (&lhs - &rhs).amax() < 1e-9 * (1.0 + rhs.amax()),
                "{label}: M Δq̇ = JᵀΛ"
            );
        }
    }
}

fn four_bar() -> (Model, ConstraintSpec) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let model = urdyn::model_from_file(dir.join("four_bar.urdf"), &Default::default())
        .unwrap()
        .model;
    (
        model,
        ConstraintSpec::closure("coupler_tip", "rocker_tip", ConstraintKind::Point),
    )
}

/// A planar four-bar closed by a 3-D point constraint has one redundant row: without damping
/// that is an error naming the constraint, with damping the proximal iterations converge to
/// the same q̈ whatever the damping, and the loop's residual is at the tolerance.
#[test]
fn a_planar_loop_is_redundant_without_damping_and_solved_with_it() {
    let (model, s) = four_bar();
    let set = ConstraintSet::new(&model, &[s]).unwrap();
    let mut data = Data::new(&model);
    let mut cd = ConstrainedDynamics::new(&model, &set);
    let (q, qd, tau) = ([0.0; 3], [0.5, -0.2, 0.3], [0.1, 0.0, 0.0]);
    match cd.forward(
        &model,
        &mut data,
        &set,
        &q,
        &qd,
        &tau,
        &ProximalSettings::default(),
    ) {
        Err(ConstraintError::Redundant { constraint, .. }) => {
            assert_eq!(constraint, "coupler_tip-rocker_tip")
        }
        other => panic!("expected a redundancy error, got {other:?}"),
    }
    let mut last: Option<DVector<f64>> = None;
    for mu in [1e-6, 1e-3] {
        let settings = ProximalSettings {
            mu,
            max_iter: 200,
            tolerance: 1e-12,
        };
        cd.forward(&model, &mut data, &set, &q, &qd, &tau, &settings)
            .unwrap();
        let r = cd.kinematics().jacobian() * cd.qdd() + cd.kinematics().drift();
        assert!(r.amax() < 1e-9, "mu {mu}: loop residual {}", r.amax());
        if let Some(prev) = &last {
            assert!((prev - cd.qdd()).amax() < 1e-8, "q̈ depends on the damping");
        }
        last = Some(cd.qdd().clone());
    }
    // Too few iterations for a large damping: an error, not a silent answer.
    let settings = ProximalSettings {
        mu: 10.0,
        max_iter: 3,
        tolerance: 1e-14,
    };
    assert!(matches!(
        cd.forward(&model, &mut data, &set, &q, &qd, &tau, &settings),
        Err(ConstraintError::NotConverged { .. })
    ));
}

/// Two anchored contacts of one frame at different anchors ask for two accelerations at
/// once: the proximal iterations never converge and say so.
#[test]
fn contradictory_constraints_do_not_converge() {
    let (model, _) = four_bar();
    let anchored = |name: &str, x: f64| ConstraintSpec {
        name: Some(name.into()),
        placement2: Some(Transform::new(
            nalgebra::Matrix3::identity(),
            nalgebra::Vector3::new(x, 0.0, 0.0),
        )),
        kp: 100.0,
        ..ConstraintSpec::contact("coupler_tip", ConstraintKind::Point)
    };
    let set = ConstraintSet::new(&model, &[anchored("a", 0.0), anchored("b", 1.0)]).unwrap();
    let mut data = Data::new(&model);
    let mut cd = ConstrainedDynamics::new(&model, &set);
    let settings = ProximalSettings {
        mu: 1e-4,
        max_iter: 100,
        tolerance: 1e-10,
    };
    let r = cd.forward(
        &model, &mut data, &set, &[0.0; 3], &[0.0; 3], &[0.0; 3], &settings,
    );
    assert!(
        matches!(r, Err(ConstraintError::NotConverged { .. })),
        "{r:?}"
    );
    let r = cd.forward(
        &model,
        &mut data,
        &set,
        &[0.0; 3],
        &[0.0; 3],
        &[0.0; 3],
        &ProximalSettings::default(),
    );
    match r {
        // The first degenerate row is a's own out-of-plane row: the planar linkage cannot
        // move its tip along y.
        Err(ConstraintError::Redundant { constraint, .. }) => assert_eq!(constraint, "a"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_constraints_are_refused_with_the_constraint_named() {
    let (model, _) = four_bar();
    let err = ConstraintSet::new(
        &model,
        &[ConstraintSpec::contact("coupler_tp", ConstraintKind::Point)],
    )
    .unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("coupler_tp") && msg.contains("closest: coupler_tip"),
        "{msg}"
    );
    let err = ConstraintSet::new(
        &model,
        &[ConstraintSpec::closure(
            "coupler",
            "coupler_tip",
            ConstraintKind::Frame,
        )],
    )
    .unwrap_err();
    assert!(matches!(err, ConstraintError::Vacuous { .. }), "{err}");
    let err = ConstraintSet::new(
        &model,
        &[ConstraintSpec::contact("ground", ConstraintKind::Point)],
    )
    .unwrap_err();
    assert!(matches!(err, ConstraintError::Vacuous { .. }), "{err}");
    for (kp, kd) in [(f64::NAN, 0.0), (0.0, f64::INFINITY), (-1.0, 0.0)] {
        let s = ConstraintSpec {
            kp,
            kd,
            ..ConstraintSpec::contact("crank", ConstraintKind::Point)
        };
        let err = ConstraintSet::new(&model, &[s]).unwrap_err();
        assert!(
            matches!(err, ConstraintError::BadValue { .. }) && err.to_string().contains("'crank'"),
            "{err}"
        );
    }
    let twice = [
        ConstraintSpec::contact("crank", ConstraintKind::Point),
        ConstraintSpec::contact("crank", ConstraintKind::Point),
    ];
    assert!(matches!(
        ConstraintSet::new(&model, &twice),
        Err(ConstraintError::DuplicateName(_))
    ));
    let mut bad = ConstraintSpec::contact("crank", ConstraintKind::Point);
    bad.placement1.rotation[(0, 0)] = 2.0;
    assert!(matches!(
        ConstraintSet::new(&model, &[bad]),
        Err(ConstraintError::BadValue { .. })
    ));
    // Too many rows for the m × m Delassus matrix: refused before anything is allocated.
    let many: Vec<ConstraintSpec> = (0..urdyn::constraint::MAX_CONSTRAINT_ROWS / 6 + 1)
        .map(|k| ConstraintSpec {
            name: Some(format!("c{k}")),
            ..ConstraintSpec::contact("crank", ConstraintKind::Frame)
        })
        .collect();
    assert!(matches!(
        ConstraintSet::new(&model, &many),
        Err(ConstraintError::TooManyRows { .. })
    ));
    // Settings.
    let set = ConstraintSet::new(
        &model,
        &[ConstraintSpec::contact("crank", ConstraintKind::Point)],
    )
    .unwrap();
    let mut cd = ConstrainedDynamics::new(&model, &set);
    let mut data = Data::new(&model);
    for s in [
        ProximalSettings {
            mu: -1.0,
            ..Default::default()
        },
        ProximalSettings {
            max_iter: 0,
            ..Default::default()
        },
        ProximalSettings {
            tolerance: f64::NAN,
            ..Default::default()
        },
    ] {
        assert!(
            cd.forward(&model, &mut data, &set, &[0.0; 3], &[0.0; 3], &[0.0; 3], &s)
                .is_err()
        );
    }
    // A set of another model.
    let other = urdyn::model_from_str(urdyn::robots::PLANAR_3R, &Default::default())
        .unwrap()
        .model;
    let mut d2 = Data::new(&other);
    assert!(matches!(
        cd.forward(
            &other,
            &mut d2,
            &set,
            &[0.0; 3],
            &[0.0; 3],
            &[0.0; 3],
            &Default::default()
        ),
        Err(ConstraintError::Mismatch(_))
    ));
}

/// The time stepper with a bilateral loop and no ground: the four-bar released from its
/// closed configuration keeps the loop closed (velocity-level stabilisation) and loses no more
/// energy than the step's dissipation; with a ground point under the crank as well (loops
/// and contacts mixed), the point never sinks and the loop still holds.
#[test]
fn the_stepper_keeps_a_loop_closed_alone_and_with_a_contact() {
    let (model, _) = four_bar();
    let closure = ConstraintSpec::closure("coupler_tip", "rocker_tip", ConstraintKind::Point);
    for with_ground in [false, true] {
        let points = if with_ground {
            vec![urdyn::ContactPoint {
                frame: "crank".into(),
                offset: nalgebra::Vector3::new(0.2, 0.0, 0.0),
            }]
        } else {
            vec![]
        };
        // The crank's tip starts at z = 0.2: a floor at 0.15 stops it on its way down.
        let ground = urdyn::Ground::horizontal(0.15);
        let mut stepper = urdyn::ContactStepper::new(
            &model,
            &points,
            ground,
            std::slice::from_ref(&closure),
            urdyn::SteppingSettings::default(),
        )
        .unwrap();
        let mut data = Data::new(&model);
        let (mut q, mut v) = (vec![0.0; 3], vec![0.0; 3]);
        let (mut qn, mut vn) = (vec![0.0; 3], vec![0.0; 3]);
        let e0 = urdyn::kinetic_energy(&model, &mut data, &q, &v).unwrap()
            + urdyn::potential_energy(&model, &mut data, &q).unwrap();
        let (mut worst_gap, mut lowest) = (0.0f64, f64::INFINITY);
        for _ in 0..2000 {
            stepper
                .step(&model, &mut data, &q, &v, &[0.0; 3], &mut qn, &mut vn)
                .unwrap();
            q.copy_from_slice(&qn);
            v.copy_from_slice(&vn);
            urdyn::body_placements(&model, &mut data, &q).unwrap();
            urdyn::update_frame_placements(&model, &mut data).unwrap();
            let p = |n: &str| data.world_x_frame()[model.frame_id(n).unwrap()].translation;
            worst_gap = worst_gap.max((p("coupler_tip") - p("rocker_tip")).norm());
            if let Some(s) = stepper.points().first() {
                lowest = lowest.min(s.distance);
            }
        }
        let e1 = urdyn::kinetic_energy(&model, &mut data, &q, &v).unwrap()
            + urdyn::potential_energy(&model, &mut data, &q).unwrap();
        // Velocity-level stabilisation at Δt = 1 ms: the position drift of one step is O(Δt² a),
        // removed at β = 0.2 a step; measured 0.12 mm over 2 s.
        assert!(
            worst_gap < 1e-3,
            "ground {with_ground}: the loop opened by {worst_gap} m"
        );
        assert!(e1 <= e0 + 1e-9, "ground {with_ground}: energy {e0} -> {e1}");
        if with_ground {
            assert!(
                lowest > -1e-3,
                "the crank tip sank {lowest} m into the floor"
            );
            assert!(
                lowest < 1e-3,
                "the crank never reached the floor ({lowest} m)"
            );
        } else {
            assert!(q[0].abs() > 0.1, "the linkage did not move");
        }
    }
}
