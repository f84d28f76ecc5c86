//! Impulse dynamics: the velocity after an impact on a set of constraints and the impulses,
//!
//! ```text
//! M (q̇⁺ − q̇⁻) = J_cᵀ Λ,      J_c q̇⁺ = −e J_c q̇⁻
//! ```
//!
//! with the restitution coefficient `e ∈ [0, 1]` (0: the constrained points stop, 1: their
//! velocity is reversed). With the Delassus matrix `D = J_c M⁻¹ J_cᵀ`: `D Λ = −(1 + e) J_c q̇⁻`,
//! `q̇⁺ = q̇⁻ + M⁻¹ J_cᵀ Λ` — solved, damped and checked exactly as constrained forward
//! dynamics ([`crate::constrained_dynamics`]). The kinetic energy never increases for
//! `e ≤ 1` (`T⁺ − T⁻ = −½ (1 − e²) ... ≤ 0`, `tests/constraints.rs`). Pinocchio's
//! `impulseDynamics`.

use crate::Data;
use crate::constrained_dynamics::{ConstrainedDynamics, ProximalSettings};
use crate::constraint::{ConstraintError, ConstraintSet};
use nalgebra::DVector;
use urdyn_model::Model;
use urdyn_spatial::Real;

impl<S: Real> ConstrainedDynamics<S> {
    /// The velocity after the impact (returned; also `v_after()`) and the impulses
    /// (`lambda()`, N·s and N·m·s in the constraints' references) at configuration `q` for the
    /// velocity before `qd_before`. Leaves `M` at `q` in `data`.
    #[allow(clippy::too_many_arguments)]
    pub fn impulse(
        &mut self,
        model: &Model<S>,
        data: &mut Data<S>,
        set: &ConstraintSet,
        q: &[S],
        qd_before: &[S],
        restitution: f64,
        settings: &ProximalSettings,
    ) -> Result<&DVector<S>, ConstraintError> {
        self.check_set(model, set)?;
        settings.check()?;
        if !(restitution.is_finite() && (0.0..=1.0).contains(&restitution)) {
            return Err(ConstraintError::BadValue {
                constraint: "impulse".into(),
                field: "restitution",
                value: restitution,
                expected: "in [0, 1]",
            });
        }
        self.kin.compute(model, data, set, q, Some(qd_before))?;
        crate::mass_matrix(model, data, q)?;
        self.factor_mass(model, data, None)?;
        let e = S::from_f64(1.0 + restitution);
        for r in 0..self.kin.velocity.len() {
            self.rhs[r] = -(e * self.kin.velocity[r]);
        }
        self.solve_multipliers(set, settings)?;
        let mut dv = std::mem::take(&mut self.qdd);
        self.minv_jt_times(&self.lambda, &mut dv);
        self.qdd = dv;
        for r in 0..self.qdd.len() {
            self.v_after[r] = qd_before[r] + self.qdd[r];
        }
        Ok(&self.v_after)
    }

    /// The velocity after the last [`ConstrainedDynamics::impulse`] (nv).
    pub fn v_after(&self) -> &DVector<S> {
        &self.v_after
    }
}
