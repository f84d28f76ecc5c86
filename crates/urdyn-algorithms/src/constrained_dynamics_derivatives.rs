//! Derivatives of constrained forward dynamics: `∂q̈/∂q`, `∂q̈/∂q̇`, `∂q̈/∂τ` and
//! `∂λ/∂q`, `∂λ/∂q̇`, `∂λ/∂τ` (Pinocchio's `computeConstraintDynamicsDerivatives`).
//!
//! The solution `(q̈, λ)` of [`crate::constrained_dynamics`] makes the residual
//!
//! ```text
//! F(q, q̇, τ; q̈, λ) = [ RNEA(q, q̇, q̈) − J_c(q)ᵀ λ − τ ;  J_c(q) q̈ + γ(q, q̇) − a*(q, q̇) ] = 0,
//! ```
//!
//! so by the implicit function theorem `∂(q̈, λ)/∂x = −K⁻¹ ∂F/∂x` with the KKT matrix
//! `K = [[M, −J_cᵀ], [J_c, 0]]`, applied through the same factors as the forward solve (`M =
//! L Lᵀ`, `Y = M⁻¹J_cᵀ`, the Delassus matrix `D = J_c Y`): for a right-hand side `(r₁, r₂)`,
//! `y = D⁻¹(r₂ − Yᵀ r₁)`, `x = M⁻¹ r₁ + Y y`. The partial derivatives `∂F/∂q` (tangent space,
//! `q ⊕ δ`) and `∂F/∂q̇` at fixed `(q̈, λ)` are exact, by dual numbers through RNEA and the
//! constraint kinematics ([`crate::autodiff`]); `∂F/∂τ = [−I; 0]` gives
//! `∂q̈/∂τ = M⁻¹ − Y D⁻¹ Yᵀ`, `∂λ/∂τ = −D⁻¹ Yᵀ`. The constraints must be independent
//! (`D` regular): the derivatives of a redundant set are not defined.

use crate::Data;
use crate::autodiff::{ForwardDiff, Wrt};
use crate::constrained_dynamics::{ConstrainedDynamics, factor_checked, solve_factored};
use crate::constraint::{ConstraintError, ConstraintKinematics, ConstraintSet};
use nalgebra::DMatrix;
use urdyn_model::{DynamicsError, InputError, Model};
use urdyn_spatial::Dual;

/// Directions per dual-number pass.
const LANES: usize = 8;

/// The workspace and results of the constrained-dynamics derivatives of one model and set.
pub struct ConstrainedDynamicsDerivatives {
    ad: ForwardDiff<LANES>,
    kin: ConstraintKinematics<Dual<f64, LANES>>,
    dfactor: DMatrix<f64>,
    minv: DMatrix<f64>,
    dqdd_dq: DMatrix<f64>,
    dqdd_dqd: DMatrix<f64>,
    dqdd_dtau: DMatrix<f64>,
    dlambda_dq: DMatrix<f64>,
    dlambda_dqd: DMatrix<f64>,
    dlambda_dtau: DMatrix<f64>,
}

impl ConstrainedDynamicsDerivatives {
    /// Buffers for `set` on `model` (a dual-number copy of the model included).
    pub fn new(model: &Model, set: &ConstraintSet) -> Self {
        let (nv, m) = (model.nv(), set.rows());
        let ad = ForwardDiff::new(model);
        let kin = ConstraintKinematics::new(ad.model(), set);
        Self {
            ad,
            kin,
            dfactor: DMatrix::zeros(m, m),
            minv: DMatrix::zeros(nv, nv),
            dqdd_dq: DMatrix::zeros(nv, nv),
            dqdd_dqd: DMatrix::zeros(nv, nv),
            dqdd_dtau: DMatrix::zeros(nv, nv),
            dlambda_dq: DMatrix::zeros(m, nv),
            dlambda_dqd: DMatrix::zeros(m, nv),
            dlambda_dtau: DMatrix::zeros(m, nv),
        }
    }

    /// `∂q̈/∂q` (nv × nv, tangent space).
    pub fn dqdd_dq(&self) -> &DMatrix<f64> {
        &self.dqdd_dq
    }
    /// `∂q̈/∂q̇`.
    pub fn dqdd_dqd(&self) -> &DMatrix<f64> {
        &self.dqdd_dqd
    }
    /// `∂q̈/∂τ`.
    pub fn dqdd_dtau(&self) -> &DMatrix<f64> {
        &self.dqdd_dtau
    }
    /// `∂λ/∂q` (m × nv).
    pub fn dlambda_dq(&self) -> &DMatrix<f64> {
        &self.dlambda_dq
    }
    /// `∂λ/∂q̇`.
    pub fn dlambda_dqd(&self) -> &DMatrix<f64> {
        &self.dlambda_dqd
    }
    /// `∂λ/∂τ`.
    pub fn dlambda_dtau(&self) -> &DMatrix<f64> {
        &self.dlambda_dtau
    }

    /// The derivatives at `(q, q̇)` of the solution `dynamics` holds: call
    /// [`ConstrainedDynamics::forward`] at `(q, q̇, τ)` first, with the same `set`.
    pub fn compute(
        &mut self,
        model: &Model,
        dynamics: &mut ConstrainedDynamics,
        set: &ConstraintSet,
        q: &[f64],
        qd: &[f64],
    ) -> Result<(), ConstraintError> {
        dynamics.check_set(model, set)?;
        let (nv, m) = (model.nv(), set.rows());
        if self.dfactor.nrows() != m || self.minv.nrows() != nv {
            return Err(ConstraintError::Mismatch(
                "these derivative buffers were made for another constraint set or model".into(),
            ));
        }
        model.check_configuration(q)?;
        model.check_velocity("qd", qd)?;
        // D = J Y without the damping of the forward solve.
        dynamics.minv_jt();
        dynamics.kin.jacobian.mul_to(&dynamics.y, &mut self.dfactor);
        if let Err((row, pivot)) = factor_checked(&mut self.dfactor) {
            return Err(ConstraintError::Redundant {
                constraint: set.constraint_of_row(row).name().to_string(),
                row,
                pivot,
            });
        }
        let qdd: Vec<f64> = dynamics.qdd.iter().copied().collect();
        let lambda: Vec<Dual<f64, LANES>> =
            dynamics.lambda.iter().map(|&l| Dual::constant(l)).collect();
        let kin = &mut self.kin;
        let mut residual = |md: &Model<Dual<f64, LANES>>,
                            dd: &mut Data<Dual<f64, LANES>>,
                            q: &[Dual<f64, LANES>],
                            v: &[Dual<f64, LANES>],
                            a: &[Dual<f64, LANES>]|
         -> Result<Vec<Dual<f64, LANES>>, DynamicsError> {
            let tau = crate::rnea(md, dd, q, v, a)?.clone();
            kin.compute(md, dd, set, q, Some(v))
                .map_err(|e| DynamicsError::from(InputError::Data(e.to_string())))?;
            let mut out = Vec::with_capacity(nv + m);
            for c in 0..nv {
                let mut s = tau[c];
                for r in 0..m {
                    s -= kin.jacobian[(r, c)] * lambda[r];
                }
                out.push(s);
            }
            for r in 0..m {
                let mut s = kin.drift[r] - kin.target[r];
                for c in 0..nv {
                    s += kin.jacobian[(r, c)] * a[c];
                }
                out.push(s);
            }
            Ok(out)
        };
        let df_dq = self.ad.jacobian(Wrt::Q, q, qd, &qdd, &mut residual)?;
        let df_dv = self.ad.jacobian(Wrt::V, q, qd, &qdd, &mut residual)?;
        // M⁻¹.
        self.minv.fill_with_identity();
        for c in 0..nv {
            let col = &mut self.minv.as_mut_slice()[c * nv..(c + 1) * nv];
            dynamics.solve_mass(col);
        }
        let y = &dynamics.y;
        for (df, dqdd, dlambda) in [
            (&df_dq, &mut self.dqdd_dq, &mut self.dlambda_dq),
            (&df_dv, &mut self.dqdd_dqd, &mut self.dlambda_dqd),
        ] {
            for col in 0..nv {
                // r₁ = −∂F₁, r₂ = −∂F₂.
                let r1: Vec<f64> = (0..nv).map(|i| -df[(i, col)]).collect();
                let mut yv: Vec<f64> = (0..m)
                    .map(|r| -df[(nv + r, col)] - (0..nv).map(|i| y[(i, r)] * r1[i]).sum::<f64>())
                    .collect();
                solve_factored(&self.dfactor, &mut yv);
                for i in 0..nv {
                    let mut x = (0..nv).map(|k| self.minv[(i, k)] * r1[k]).sum::<f64>();
                    for r in 0..m {
                        x += y[(i, r)] * yv[r];
                    }
                    dqdd[(i, col)] = x;
                }
                for r in 0..m {
                    dlambda[(r, col)] = yv[r];
                }
            }
        }
        // ∂/∂τ: r₁ = I, r₂ = 0.
        for col in 0..nv {
            let mut yv: Vec<f64> = (0..m).map(|r| -y[(col, r)]).collect();
            solve_factored(&self.dfactor, &mut yv);
            for i in 0..nv {
                let mut x = self.minv[(i, col)];
                for r in 0..m {
                    x += y[(i, r)] * yv[r];
                }
                self.dqdd_dtau[(i, col)] = x;
            }
            for r in 0..m {
                self.dlambda_dtau[(r, col)] = yv[r];
            }
        }
        Ok(())
    }
}
