//! Shared helpers for the integration tests: random trees and the identity checks.
#![allow(dead_code)]

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use urdyn::spatial::{SpatialInertia, Transform, rpy_to_matrix};
use urdyn::{
    BuildOptions, Coupling, Data, JacobianConvention, JointLimits, JointSpec, JointType, MimicSpec,
    Model, ModelBuilder, SplitMix64,
};

/// Test randomness: the library's seeded SplitMix64 with a few helpers.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_f64(&mut self) -> f64 {
        let mut g = SplitMix64(self.0);
        let x = g.next_f64();
        self.0 = g.0;
        x
    }
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
    pub fn below(&mut self, n: usize) -> usize {
        ((self.next_f64() * n as f64) as usize).min(n - 1)
    }
    pub fn vec3(&mut self, s: f64) -> Vector3<f64> {
        Vector3::new(
            self.uniform(-s, s),
            self.uniform(-s, s),
            self.uniform(-s, s),
        )
    }
    pub fn vector(&mut self, n: usize, s: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(-s, s)).collect()
    }
}

/// A physically valid random inertia: `I = tr(Σ) 1 − Σ` for a random second moment `Σ ⪰ 0`.
pub fn random_inertia(rng: &mut Rng) -> SpatialInertia {
    let b = Matrix3::from_fn(|_, _| rng.uniform(-0.3, 0.3));
    let sigma = b * b.transpose() + Matrix3::identity() * 1e-3;
    let ic = Matrix3::identity() * sigma.trace() - sigma;
    let mass = rng.uniform(0.2, 3.0);
    SpatialInertia::from_mass_com_inertia(mass, rng.vec3(0.3), ic * mass)
}

/// A random tree of `n` links (random topology, joint types, axes, origins, inertias), with
/// optionally a mimic joint and a planar joint. Returns the builder (build it as needed).
pub fn random_tree(rng: &mut Rng, n: usize, allow_mimic: bool, allow_planar: bool) -> ModelBuilder {
    let mut b = ModelBuilder::new("random");
    b.link("l0", Some(random_inertia(rng)));
    let mut one_dof: Vec<String> = Vec::new();
    for i in 1..=n {
        let parent = format!("l{}", rng.below(i));
        let name = format!("l{i}");
        let inertia = if rng.next_f64() < 0.1 {
            None
        } else {
            Some(random_inertia(rng))
        };
        b.link(name.clone(), inertia);
        let axis = match rng.below(3) {
            0 => {
                let mut a = Vector3::zeros();
                a[rng.below(3)] = if rng.next_f64() < 0.5 { 1.0 } else { -1.0 };
                a
            }
            _ => rng.vec3(1.0) + Vector3::new(0.0, 0.0, 0.1),
        };
        let limits = JointLimits {
            lower: -2.0,
            upper: 2.0,
            effort: 10.0,
            velocity: 5.0,
        };
        let kind = rng.below(11);
        let joint_type = match kind {
            0..=3 => JointType::Revolute { axis, limits },
            4 => JointType::Continuous { axis },
            5 | 6 => JointType::Prismatic { axis, limits },
            7 => JointType::Fixed,
            8 if allow_planar => JointType::Planar { axis: Vector3::z() },
            // A screw joint (ModelBuilder only: URDF has none), pitch of either sign.
            9 => JointType::Helical {
                axis,
                pitch: rng.uniform(-0.3, 0.3),
                limits,
            },
            _ => JointType::Revolute { axis, limits },
        };
        let jname = format!("j{i}");
        let mut mimic = None;
        if matches!(
            joint_type,
            JointType::Revolute { .. }
                | JointType::Continuous { .. }
                | JointType::Prismatic { .. }
                | JointType::Helical { .. }
        ) {
            if allow_mimic && !one_dof.is_empty() && rng.next_f64() < 0.25 {
                let master = one_dof[rng.below(one_dof.len())].clone();
                mimic = Some(MimicSpec {
                    joint: master,
                    coupling: Coupling {
                        multiplier: rng.uniform(-2.0, 2.0),
                        offset: rng.uniform(-0.5, 0.5),
                    },
                });
            }
            one_dof.push(jname.clone());
        }
        // Placements that hit each fast path: identity rotation, a rotation about one
        // principal axis (a single-angle rpy), and general ones; sometimes no translation.
        let rotation = match rng.below(3) {
            0 => Matrix3::identity(),
            1 => {
                let mut rpy = [0.0; 3];
                rpy[rng.below(3)] = rng.uniform(-3.0, 3.0);
                rpy_to_matrix(rpy[0], rpy[1], rpy[2])
            }
            _ => rpy_to_matrix(
                rng.uniform(-3.0, 3.0),
                rng.uniform(-1.5, 1.5),
                rng.uniform(-3.0, 3.0),
            ),
        };
        let translation = if rng.next_f64() < 0.2 {
            Vector3::zeros()
        } else {
            rng.vec3(0.5)
        };
        let origin = Transform::new(rotation, translation);
        b.joint(JointSpec {
            name: jname,
            parent,
            child: name,
            origin,
            joint_type,
            mimic,
        });
    }
    // Massless links are kept only where they carry children, or M would be singular.
    for l in 0..b.links.len() {
        let name = b.links[l].name.clone();
        if !b.joints.iter().any(|j| j.parent == name) && b.links[l].inertia.is_none() {
            b.links[l].inertia = Some(random_inertia(rng));
        }
    }
    b
}

pub fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

fn assert_close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>, rtol: f64, atol: f64) {
    let scale = atol + rtol * max_abs(want).max(max_abs(got)).max(1.0);
    let err = max_abs(&(got - want));
    assert!(
        err <= scale,
        "{what}: error {err:e} > {scale:e}\n got {got}\nwant {want}"
    );
}

fn col(v: &DVector<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(v.len(), 1, v.as_slice())
}

/// Total energy T + V.
fn energy(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> f64 {
    urdyn::kinetic_energy(model, data, q, v).unwrap()
        + urdyn::potential_energy(model, data, q).unwrap()
}

/// Checks every identity of the recursive algorithms at one state.
pub fn check_identities(model: &Model, q: &[f64], qd: &[f64], qdd: &[f64]) {
    let nv = model.nv();
    let mut data = Data::new(model);
    let exact = 1e-10;
    let m = urdyn::mass_matrix(model, &mut data, q).unwrap().clone();
    // M against RNEA, column by column (τ is affine in q̈: M e_k = RNEA(q, q̇, e_k) − h),
    // which checks both triangles independently of CRBA.
    let h_rnea = col(urdyn::rnea(model, &mut data, q, qd, &vec![0.0; nv]).unwrap());
    for k in 0..nv {
        let mut e = vec![0.0; nv];
        e[k] = 1.0;
        let column = col(urdyn::rnea(model, &mut data, q, qd, &e).unwrap()) - &h_rnea;
        let mk = DMatrix::from_column_slice(nv, 1, m.column(k).as_slice());
        assert_close(
            &format!("M column {k} = RNEA(e_k) - h"),
            &mk,
            &column,
            exact,
            1e-11,
        );
    }
    // T = ½ q̇ᵀ M q̇ (the energy algorithm sums body energies, not M).
    if nv > 0 {
        let qdv = DMatrix::from_column_slice(nv, 1, qd);
        let t = 0.5 * (qdv.transpose() * &m * &qdv)[(0, 0)];
        let t_alg = urdyn::kinetic_energy(model, &mut data, q, qd).unwrap();
        assert!(
            (t - t_alg).abs() <= 1e-10 * (1.0 + t.abs()),
            "T = {t_alg}, ½q̇ᵀMq̇ = {t}"
        );
    }
    if nv > 0 {
        assert!(
            m.clone().cholesky().is_some(),
            "M of '{}' not positive definite at q = {q:?}:\n{m}",
            model.name()
        );
    }
    let g = col(urdyn::gravity_torques(model, &mut data, q).unwrap());
    let h = col(urdyn::nonlinear_effects(model, &mut data, q, qd).unwrap());
    let c = urdyn::coriolis_matrix(model, &mut data, q, qd)
        .unwrap()
        .clone();
    let zero = vec![0.0; nv];
    let tau = col(urdyn::rnea(model, &mut data, q, qd, qdd).unwrap());
    let rnea_h = col(urdyn::rnea(model, &mut data, q, qd, &zero).unwrap());
    let rnea_g = col(urdyn::rnea(model, &mut data, q, &zero, &zero).unwrap());
    let qdd_m = DMatrix::from_column_slice(nv, 1, qdd);
    let qd_m = DMatrix::from_column_slice(nv, 1, qd);
    // RNEA against the Coriolis matrix and the gravity pass (separate algorithms; `h` itself
    // is RNEA's own code path, so it is checked against C q̇ + g below, not against RNEA).
    assert_close(
        "RNEA(q, qd, 0) = C qd + g",
        &rnea_h,
        &(&c * &qd_m + &g),
        exact,
        1e-11,
    );
    assert_close("RNEA(q, 0, 0) = g", &rnea_g, &g, exact, 1e-11);
    assert_close("M qdd + h = RNEA", &(&m * &qdd_m + &h), &tau, exact, 1e-11);
    assert_close("C qd + g = h", &(&c * &qd_m + &g), &h, exact, 1e-11);
    let fd = col(urdyn::forward_dynamics(model, &mut data, q, qd, tau.as_slice()).unwrap());
    let cond = if nv == 0 {
        1.0
    } else {
        let e = m.clone().symmetric_eigen().eigenvalues;
        let (lo, hi) = e.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
            (lo.min(*x), hi.max(*x))
        });
        hi / lo
    };
    assert_close(
        "ABA(q, qd, RNEA(q, qd, qdd)) = qdd",
        &fd,
        &qdd_m,
        1e-12 * cond.max(1.0),
        1e-9,
    );

    // Ṁ by central differences along q ⊕ ε qd.
    let eps = 1e-6;
    let (mut qp, mut qm) = (vec![0.0; model.nq()], vec![0.0; model.nq()]);
    model.integrate(q, qd, eps, &mut qp).unwrap();
    model.integrate(q, qd, -eps, &mut qm).unwrap();
    let mp = urdyn::mass_matrix(model, &mut data, &qp).unwrap().clone();
    let mm = urdyn::mass_matrix(model, &mut data, &qm).unwrap().clone();
    let mdot = (mp - mm) / (2.0 * eps);
    let s = &mdot - &c * 2.0;
    assert_close("Mdot - 2C skew", &s, &(-s.transpose()), 1e-6, 1e-7);
    assert_close("Mdot = C + Ct", &mdot, &(&c + c.transpose()), 1e-6, 1e-7);

    // C = ½ ∂h/∂q̇ where q̇ = v (h is quadratic in q̇, so central differences are exact).
    let all_vdot = model.joints()[1..].iter().all(|j| j.nv() == 1);
    if all_vdot {
        let mut dh = DMatrix::zeros(nv, nv);
        for k in 0..nv {
            let (mut vp, mut vm) = (qd.to_vec(), qd.to_vec());
            vp[k] += 1e-3;
            vm[k] -= 1e-3;
            let hp = col(urdyn::nonlinear_effects(model, &mut data, q, &vp).unwrap());
            let hm = col(urdyn::nonlinear_effects(model, &mut data, q, &vm).unwrap());
            dh.set_column(k, &((hp - hm) / 2e-3).column(0));
        }
        assert_close("C = ½ ∂h/∂qd (Christoffel)", &c, &(dh * 0.5), 1e-8, 1e-9);
    }

    // Jacobians against finite differences of FK, for every link frame, every convention and
    // both public paths (frame_jacobian, and compute_joint_jacobians +
    // frame_jacobian_from_joint_jacobians): with ṗ, ω from FK differences (world axes),
    // WorldAligned = [ṗ; ω], World = [ṗ − ω × p; ω] (the body point at the world origin),
    // Local = [Rᵀṗ; Rᵀω].
    urdyn::forward_kinematics(model, &mut data, &qp).unwrap();
    let xp: Vec<Transform> = data.world_x_frame().to_vec();
    urdyn::forward_kinematics(model, &mut data, &qm).unwrap();
    let xm: Vec<Transform> = data.world_x_frame().to_vec();
    urdyn::forward_kinematics(model, &mut data, q).unwrap();
    let x0: Vec<Transform> = data.world_x_frame().to_vec();
    for (f, _) in model.link_frames() {
        let dp = (xp[f].translation - xm[f].translation) / (2.0 * eps);
        let dr = (xp[f].rotation - xm[f].rotation) / (2.0 * eps);
        let (p, r) = (x0[f].translation, x0[f].rotation);
        let w = dr * r.transpose();
        let omega = Vector3::new(
            w[(2, 1)] - w[(1, 2)],
            w[(0, 2)] - w[(2, 0)],
            w[(1, 0)] - w[(0, 1)],
        ) * 0.5;
        let expected = |conv: JacobianConvention| -> [f64; 6] {
            let (lin, ang) = match conv {
                JacobianConvention::WorldAligned => (dp, omega),
                JacobianConvention::World => (dp - omega.cross(&p), omega),
                JacobianConvention::Local => (r.transpose() * dp, r.transpose() * omega),
            };
            [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]
        };
        for conv in [
            JacobianConvention::WorldAligned,
            JacobianConvention::World,
            JacobianConvention::Local,
        ] {
            let want = DMatrix::from_column_slice(6, 1, &expected(conv));
            let direct = urdyn::frame_jacobian(model, &mut data, q, f, conv)
                .unwrap()
                .clone();
            urdyn::compute_joint_jacobians(model, &mut data, q).unwrap();
            let via_joints = urdyn::frame_jacobian_from_joint_jacobians(model, &mut data, f, conv)
                .unwrap()
                .clone();
            for (path, j) in [
                ("frame_jacobian", &direct),
                ("from_joint_jacobians", &via_joints),
            ] {
                let got = DMatrix::from_column_slice(6, 1, (j * &qd_m).as_slice());
                assert_close(
                    &format!(
                        "{path} {conv:?} (frame {}) qd = d/dt FK",
                        model.frames()[f].name
                    ),
                    &got,
                    &want,
                    1e-6,
                    1e-7,
                );
            }
        }
    }

    // Energy balance: d/dt (T + V) = q̇ᵀ τ along q̈ = FD(q, q̇, τ), for an arbitrary τ.
    let tau_any: Vec<f64> = (0..nv).map(|k| (k as f64 * 0.7).sin()).collect();
    let a = urdyn::forward_dynamics(model, &mut data, q, qd, &tau_any)
        .unwrap()
        .clone();
    let e_eps = 1e-5;
    let vp: Vec<f64> = qd
        .iter()
        .zip(a.iter())
        .map(|(v, a)| v + e_eps * a)
        .collect();
    let vm: Vec<f64> = qd
        .iter()
        .zip(a.iter())
        .map(|(v, a)| v - e_eps * a)
        .collect();
    model.integrate(q, qd, e_eps, &mut qp).unwrap();
    model.integrate(q, qd, -e_eps, &mut qm).unwrap();
    let de =
        (energy(model, &mut data, &qp, &vp) - energy(model, &mut data, &qm, &vm)) / (2.0 * e_eps);
    let power: f64 = qd.iter().zip(&tau_any).map(|(v, t)| v * t).sum();
    let scale = 1.0
        + power.abs()
        + urdyn::kinetic_energy(model, &mut data, q, qd)
            .unwrap()
            .abs()
            * a.norm().max(1.0);
    assert!(
        (de - power).abs() < 1e-5 * scale,
        "energy balance: dE/dt = {de}, q̇ᵀτ = {power}"
    );
}

/// Checks identities at `states` random states of `model`.
pub fn check_model(model: &Model, rng: &mut Rng, states: usize) {
    for _ in 0..states {
        let q = model.random_configuration(|| rng.next_f64());
        let qd = rng.vector(model.nv(), 1.5);
        let qdd = rng.vector(model.nv(), 1.5);
        check_identities(model, &q, &qd, &qdd);
    }
}

/// Every shipped robot, with a fixed base and with a floating one (mimic joints followed).
pub fn shipped_models() -> Vec<Model> {
    let mut out = Vec::new();
    for (name, text) in urdyn::robots::ALL {
        for floating in [false, true] {
            let o = BuildOptions {
                floating_base: floating,
                mimic: urdyn::MimicMode::Follow,
                ..Default::default()
            };
            let import = urdyn::model_from_str(text, &o).unwrap_or_else(|e| panic!("{name}: {e}"));
            out.push(import.model);
        }
    }
    out
}

pub fn options(floating: bool) -> BuildOptions {
    BuildOptions {
        floating_base: floating,
        ..BuildOptions::default()
    }
}
