//! Contact inverse dynamics: the joint torques `τ` and the contact forces `λ` that produce a
//! given acceleration `q̈` under frictional point contacts with a **compliant** contact model
//! (the convex model of MuJoCo's inverse dynamics and Pinocchio's `contactInverseDynamics`),
//!
//! ```text
//! τ = RNEA(q, q̇, q̈) − J_cᵀ λ,
//! ```
//!
//! with, for every contact `i` independently (3-D point contacts in the local reference: rows
//! and `λᵢ` in the contact frame `c₁`, whose **z axis is the contact normal**, pointing out of
//! the ground into the robot), the contact velocity the motion would reach in one step
//! `cᵢ = (J_i (q̇ + Δt q̈) + correctionᵢ) / Δt` and `λᵢ` in the friction cone
//! `K = {‖λ_t‖ ≤ μᵢ λ_z}` such that `σᵢ = cᵢ + rᵢ λᵢ` (compliance `rᵢ > 0`) satisfies
//!
//! * `ncp = false`: `K ∋ λᵢ ⊥ σᵢ ∈ K*` — the convex (cone-complementarity) model, whose
//!   solution is the Euclidean projection `λᵢ = P_K(−cᵢ/rᵢ)`;
//! * `ncp = true`: `K ∋ λᵢ ⊥ σᵢ + μᵢ‖σ_t‖ e_z ∈ K*` — Coulomb's law (De Saxcé's correction
//!   makes sliding friction oppose the sliding velocity).
//!
//! Solved per contact by the proximal fixed-point iteration `λ ← P_K(−(c + δ(σ) − ρ λ)/(r +
//! ρ))` (`ρ` = `settings.mu`), stopped when no `λ` changes by more than `tolerance ·
//! max(‖λ‖∞, ‖λ_prev‖∞)`; [`ConstraintError::NotConverged`] after `max_iter`.

use crate::Data;
use crate::constrained_dynamics::ProximalSettings;
use crate::constraint::{ConstraintError, ConstraintKind, ConstraintKinematics, ConstraintSet};
use crate::jacobian::JacobianConvention;
use nalgebra::{DVector, Vector3};
use urdyn_model::Model;

/// One contact's compliant model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompliantContact {
    /// Coulomb friction coefficient `μ ≥ 0`.
    pub friction: f64,
    /// Compliance `r > 0` (m/s per N·s·... : the inverse of a contact stiffness-like impedance;
    /// the same in every direction).
    pub compliance: f64,
}

/// The workspace and results of contact inverse dynamics for one model and contact set.
pub struct ContactInverseDynamics {
    kin: ConstraintKinematics,
    c: DVector<f64>,
    lambda: DVector<f64>,
    tau: DVector<f64>,
    iterations: usize,
}

/// The Euclidean projection of `x` on the cone `‖x_t‖ ≤ μ x_z`.
pub fn project_on_cone(x: &Vector3<f64>, mu: f64) -> Vector3<f64> {
    let t = (x.x * x.x + x.y * x.y).sqrt();
    let n = x.z;
    if t <= mu * n {
        return *x;
    }
    if mu * t <= -n {
        return Vector3::zeros();
    }
    let np = (mu * t + n) / (mu * mu + 1.0);
    let s = if t > 0.0 { mu * np / t } else { 0.0 };
    Vector3::new(x.x * s, x.y * s, np)
}

impl ContactInverseDynamics {
    /// Buffers for `set` on `model`; every constraint must be a 3-D point contact with the
    /// world in the local reference.
    pub fn new(model: &Model, set: &ConstraintSet) -> Result<Self, ConstraintError> {
        set.check_model(model)?;
        if let Some(c) = set.constraints().iter().find(|c| {
            c.kind() != ConstraintKind::Point
                || c.reference() != JacobianConvention::Local
                || !c.is_contact()
        }) {
            return Err(ConstraintError::Vacuous {
                constraint: c.name().to_string(),
                reason: "contact inverse dynamics takes 3-D point contacts with the world in the local reference (the contact frame's z axis is the normal)".into(),
            });
        }
        Ok(Self {
            kin: ConstraintKinematics::new(model, set),
            c: DVector::zeros(set.rows()),
            lambda: DVector::zeros(set.rows()),
            tau: DVector::zeros(model.nv()),
            iterations: 0,
        })
    }

    /// `τ` of the last call (nv).
    pub fn tau(&self) -> &DVector<f64> {
        &self.tau
    }
    /// The contact forces `λ` of the last call (3 per contact, N, contact-frame axes).
    pub fn lambda(&self) -> &DVector<f64> {
        &self.lambda
    }
    /// Iterations of the last call.
    pub fn iterations(&self) -> usize {
        self.iterations
    }
    /// `J_c` of the last call.
    pub fn kinematics(&self) -> &ConstraintKinematics {
        &self.kin
    }

    /// `τ` and `λ` at `(q, q̇, q̈)` for time step `dt` (module documentation); `correction`
    /// (3 per contact, m/s·s, e.g. a penetration depth) is added to `J (q̇ + Δt q̈)`.
    #[allow(clippy::too_many_arguments)]
    pub fn compute(
        &mut self,
        model: &Model,
        data: &mut Data,
        set: &ConstraintSet,
        contacts: &[CompliantContact],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        dt: f64,
        correction: Option<&[f64]>,
        settings: &ProximalSettings,
        ncp: bool,
    ) -> Result<(), ConstraintError> {
        settings.check()?;
        let m = set.rows();
        if contacts.len() != set.constraints().len() {
            return Err(urdyn_model::InputError::Length {
                name: "contacts",
                got: contacts.len(),
                expected: set.constraints().len(),
            }
            .into());
        }
        let bad = |field, value, expected| ConstraintError::BadValue {
            constraint: "contact inverse dynamics".into(),
            field,
            value,
            expected,
        };
        if !(dt.is_finite() && dt > 0.0) {
            return Err(bad("dt", dt, "finite and > 0"));
        }
        for (c, k) in contacts.iter().zip(set.constraints()) {
            if !(c.friction.is_finite() && c.friction >= 0.0) {
                return Err(ConstraintError::BadValue {
                    constraint: k.name().to_string(),
                    field: "friction",
                    value: c.friction,
                    expected: "finite and >= 0",
                });
            }
            if !(c.compliance.is_finite() && c.compliance > 0.0) {
                return Err(ConstraintError::BadValue {
                    constraint: k.name().to_string(),
                    field: "compliance",
                    value: c.compliance,
                    expected: "finite and > 0",
                });
            }
        }
        if let Some(corr) = correction {
            urdyn_model::internals::check_vector("correction", corr, m)?;
        }
        model.check_velocity("qdd", qdd)?;
        model.check_velocity("qd", qd)?;
        self.kin.compute(model, data, set, q, None)?;
        // c = (J (q̇ + Δt q̈) + correction) / Δt.
        for r in 0..m {
            let mut s = 0.0;
            for k in 0..model.nv() {
                s += self.kin.jacobian[(r, k)] * (qd[k] + dt * qdd[k]);
            }
            if let Some(corr) = correction {
                s += corr[r];
            }
            self.c[r] = s / dt;
        }
        let rho = settings.mu;
        self.lambda.fill(0.0);
        let mut converged = m == 0;
        self.iterations = 0;
        let mut prev_norm = 0.0f64;
        for it in 1..=settings.max_iter {
            let mut change = 0.0f64;
            let mut norm = 0.0f64;
            for (i, k) in contacts.iter().enumerate() {
                let r0 = 3 * i;
                let c = Vector3::new(self.c[r0], self.c[r0 + 1], self.c[r0 + 2]);
                let old = Vector3::new(self.lambda[r0], self.lambda[r0 + 1], self.lambda[r0 + 2]);
                let sigma = c + old * k.compliance;
                let corr = if ncp {
                    Vector3::new(
                        0.0,
                        0.0,
                        k.friction * (sigma.x * sigma.x + sigma.y * sigma.y).sqrt(),
                    )
                } else {
                    Vector3::zeros()
                };
                let reference = -(c + corr - old * rho) / (k.compliance + rho);
                let new = project_on_cone(&reference, k.friction);
                for d in 0..3 {
                    change = change.max((new[d] - old[d]).abs());
                    norm = norm.max(new[d].abs());
                    self.lambda[r0 + d] = new[d];
                }
            }
            self.iterations = it;
            if !change.is_finite() {
                break;
            }
            if change <= settings.tolerance * norm.max(prev_norm) || (norm == 0.0 && change == 0.0)
            {
                converged = true;
                break;
            }
            prev_norm = norm;
        }
        if !converged {
            return Err(ConstraintError::NotConverged {
                iterations: self.iterations,
                residual: f64::NAN,
                tolerance: settings.tolerance,
            });
        }
        let tau = crate::rnea(model, data, q, qd, qdd)?;
        self.tau.copy_from(tau);
        for k in 0..model.nv() {
            let mut s = 0.0;
            for r in 0..m {
                s += self.kin.jacobian[(r, k)] * self.lambda[r];
            }
            self.tau[k] -= s;
        }
        Ok(())
    }
}
