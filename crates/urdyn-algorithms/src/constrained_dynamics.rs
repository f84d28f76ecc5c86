//! Constrained forward dynamics: `q̈` and the constraint forces `λ` of
//!
//! ```text
//! M q̈ + h = τ + J_cᵀ λ,      J_c q̈ + γ = a*
//! ```
//!
//! (constraints, drift `γ` and Baumgarte target `a*` of [`crate::constraint`]), solved through
//! the structure: the CRBA mass matrix factored along the tree, `M = Lᵀ L` with `L` as
//! sparse as `M` (Featherstone's LTL: `O(Σ depth²)` instead of `O(nv³)`, and every solve
//! `O(Σ depth)`; models with mimic joints, whose reduced `M` is not tree-sparse, use a dense
//! Cholesky factor, faer for `f64`), the free acceleration `q̈₀ = M⁻¹(τ − h)`, the half solve
//! `W = L⁻ᵀ J_cᵀ` (each column non-zero on its contact's support path only), the Delassus
//! matrix `D = Wᵀ W = J_c M⁻¹ J_cᵀ` (m × m) and
//!
//! ```text
//! (D + μ I) λₖ₊₁ = a* − γ − J_c q̈₀ + μ λₖ,      q̈ = q̈₀ + L⁻¹ (W λ)
//! ```
//!
//! With `μ = 0` (the default) one exact solve; a singular `D` (an over-constrained set:
//! a constraint whose rows repeat earlier ones, or one that cannot move) is then an error
//! naming the constraint ([`ConstraintError::Redundant`]), decided on the pivots of `D`'s
//! Cholesky factor relative to its diagonal ([`REDUNDANCY_TOLERANCE`]). With `μ > 0` the
//! proximal-point iterations above converge for every consistent set, redundant or not, to
//! the multipliers nearest zero; they stop when `‖J_c q̈ + γ − a*‖∞ ≤ tolerance · max(1,
//! ‖a* − γ − J_c q̈₀‖∞)` and fail with [`ConstraintError::NotConverged`] after `max_iter`
//! (constraints that contradict each other never converge): never a silent NaN.
//! Pinocchio's `constraintDynamics` solves the same system (its proximal iterations are the
//! same map).

use crate::Data;
use crate::constraint::{ConstraintError, ConstraintKinematics, ConstraintSet};
use crate::dense::cholesky_in_place;
use faer::dyn_stack::MemBuffer;
use nalgebra::{DMatrix, DVector};
use urdyn_model::{DynamicsError, Model, NO_COLUMN};
use urdyn_spatial::Real;

/// A pivot of the Delassus factor below this fraction of its diagonal entry marks its row as
/// redundant (without damping).
pub const REDUNDANCY_TOLERANCE: f64 = 1e-10;

/// Settings of the proximal iterations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProximalSettings {
    /// Damping `μ ≥ 0` (units of the Delassus matrix: 1/kg for point contacts); 0: one exact
    /// solve.
    pub mu: f64,
    /// Most iterations (1 to [`ProximalSettings::MAX_ITER`]).
    pub max_iter: usize,
    /// Relative tolerance on the constraint residual (> 0).
    pub tolerance: f64,
}

impl Default for ProximalSettings {
    /// `μ = 0`, 100 iterations, tolerance 1e-10.
    fn default() -> Self {
        Self {
            mu: 0.0,
            max_iter: 100,
            tolerance: 1e-10,
        }
    }
}

impl ProximalSettings {
    /// The largest `max_iter` accepted: each iteration is a solve with the Delassus matrix,
    /// so this bounds the work of one call.
    pub const MAX_ITER: usize = 10_000;

    /// Fails unless `μ` is finite and ≥ 0, `1 ≤ max_iter ≤ MAX_ITER` and the tolerance
    /// finite and > 0.
    pub fn check(&self) -> Result<(), ConstraintError> {
        let bad = |field, value, expected| {
            Err(ConstraintError::BadValue {
                constraint: "settings".into(),
                field,
                value,
                expected,
            })
        };
        if !(self.mu.is_finite() && self.mu >= 0.0) {
            return bad("mu", self.mu, "finite and >= 0");
        }
        if self.max_iter == 0 || self.max_iter > Self::MAX_ITER {
            return bad(
                "max_iter",
                self.max_iter as f64,
                "an integer from 1 to 10000",
            );
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return bad("tolerance", self.tolerance, "finite and > 0");
        }
        Ok(())
    }
}

/// The workspace and results of constrained forward dynamics and impulse dynamics for one
/// model and constraint set (all buffers allocated here; the calls allocate nothing).
pub struct ConstrainedDynamics<S: Real = f64> {
    pub(crate) kin: ConstraintKinematics<S>,
    /// The factor of M: `L` of `M = Lᵀ L` (tree-sparse) or of `M = L Lᵀ` (dense), lower
    /// triangle.
    pub(crate) factor: DMatrix<S>,
    pub(crate) stack: MemBuffer,
    /// The support path column by column (`Model::parent_columns`) when `M` is tree-sparse;
    /// empty for the dense factor.
    parents: Vec<usize>,
    /// The half solve of `J_cᵀ` (nv × m): `L⁻ᵀ J_cᵀ` (tree-sparse) or `L⁻¹ J_cᵀ` (dense).
    pub(crate) w: DMatrix<S>,
    /// `M⁻¹ J_cᵀ` (nv × m), formed on demand ([`ConstrainedDynamics::minv_jt`]).
    pub(crate) y: DMatrix<S>,
    /// `D + μI` and its factor (m × m).
    pub(crate) delassus: DMatrix<S>,
    pub(crate) dfactor: DMatrix<S>,
    pub(crate) free: DVector<S>,
    pub(crate) rhs: DVector<S>,
    pub(crate) step: DVector<S>,
    pub(crate) qdd: DVector<S>,
    pub(crate) lambda: DVector<S>,
    pub(crate) v_after: DVector<S>,
    pub(crate) iterations: usize,
    pub(crate) residual: f64,
    rows: usize,
    nv: usize,
}

impl<S: Real> ConstrainedDynamics<S> {
    /// Buffers for `set` on `model`: `O(nv² + nv·m + m²)`.
    pub fn new(model: &Model<S>, set: &ConstraintSet) -> Self {
        let (nv, m) = (model.nv(), set.rows());
        let req = faer::linalg::cholesky::llt::factor::cholesky_in_place_scratch::<f64>(
            nv,
            faer::Par::Seq,
            Default::default(),
        )
        .or(
            faer::linalg::cholesky::llt::solve::solve_in_place_scratch::<f64>(
                nv,
                nv.max(m).max(1),
                faer::Par::Seq,
            ),
        );
        Self {
            kin: ConstraintKinematics::new(model, set),
            factor: DMatrix::zeros(nv, nv),
            stack: MemBuffer::new(req),
            parents: if model.mimic().is_identity() {
                model.parent_columns().to_vec()
            } else {
                Vec::new()
            },
            w: DMatrix::zeros(nv, m),
            y: DMatrix::zeros(nv, m),
            delassus: DMatrix::zeros(m, m),
            dfactor: DMatrix::zeros(m, m),
            free: DVector::zeros(nv),
            rhs: DVector::zeros(m),
            step: DVector::zeros(m),
            qdd: DVector::zeros(nv),
            lambda: DVector::zeros(m),
            v_after: DVector::zeros(nv),
            iterations: 0,
            residual: 0.0,
            rows: m,
            nv,
        }
    }

    /// `q̈` of the last [`ConstrainedDynamics::forward`] (nv); the velocity jump `v⁺ − v⁻`
    /// after [`ConstrainedDynamics::impulse`].
    pub fn qdd(&self) -> &DVector<S> {
        &self.qdd
    }
    /// The stacked constraint forces `λ` (N, N·m in the constraints' references) of the last
    /// call, or the impulses (N·s) after an impulse.
    pub fn lambda(&self) -> &DVector<S> {
        &self.lambda
    }
    /// `J_c`, `γ`, `a*` of the last call.
    pub fn kinematics(&self) -> &ConstraintKinematics<S> {
        &self.kin
    }
    /// `M⁻¹ J_cᵀ` at the state of the last call (nv × m), formed here from the factors.
    pub fn minv_jt(&mut self) -> &DMatrix<S> {
        for r in 0..self.rows {
            for k in 0..self.nv {
                self.y[(k, r)] = self.w[(k, r)];
            }
            let col = &mut self.y.as_mut_slice()[r * self.nv..(r + 1) * self.nv];
            other_half(&self.factor, &self.parents, col);
        }
        &self.y
    }

    /// `b ← M⁻¹ b` with the factor of the last call.
    pub fn solve_mass(&mut self, b: &mut [S]) {
        if self.parents.is_empty() && self.nv > 0 {
            crate::dense::cholesky_solve_in_place(&self.factor, b, 1, &mut self.stack);
        } else {
            half(&self.factor, &self.parents, b);
            other_half(&self.factor, &self.parents, b);
        }
    }

    /// `out = M⁻¹ J_cᵀ λ` for a multiplier vector `lambda` (m), with the factor of the last
    /// call.
    pub fn minv_jt_times(&self, lambda: &DVector<S>, out: &mut DVector<S>) {
        self.w.mul_to(lambda, out);
        other_half(&self.factor, &self.parents, out.as_mut_slice());
    }
    /// The Delassus matrix `J_c M⁻¹ J_cᵀ + μ I` of the last call (m × m).
    pub fn delassus(&self) -> &DMatrix<S> {
        &self.delassus
    }
    /// Proximal iterations of the last call and its final constraint residual (∞-norm).
    pub fn convergence(&self) -> (usize, f64) {
        (self.iterations, self.residual)
    }

    pub(crate) fn check_set(
        &self,
        model: &Model<S>,
        set: &ConstraintSet,
    ) -> Result<(), ConstraintError> {
        set.check_model(model)?;
        if set.rows() != self.rows || model.nv() != self.nv {
            return Err(ConstraintError::Mismatch(
                "this ConstrainedDynamics was made for another constraint set or model".into(),
            ));
        }
        Ok(())
    }

    /// `q̈` and `λ` at `(q, q̇, τ)` (see the module documentation). Also leaves `M` and `h`
    /// at this state in `data` (which must be a dense `Data`, e.g. `Data::new`).
    #[allow(clippy::too_many_arguments)]
    pub fn forward(
        &mut self,
        model: &Model<S>,
        data: &mut Data<S>,
        set: &ConstraintSet,
        q: &[S],
        qd: &[S],
        tau: &[S],
        settings: &ProximalSettings,
    ) -> Result<(), ConstraintError> {
        self.check_set(model, set)?;
        settings.check()?;
        model.check_velocity("tau", tau)?;
        self.kin.compute(model, data, set, q, Some(qd))?;
        crate::mass_matrix(model, data, q)?;
        crate::nonlinear_effects(model, data, q, qd)?;
        self.factor_mass(model, data, None)?;
        let nv = self.nv;
        for r in 0..nv {
            self.free[r] = tau[r] - data.nle[r];
        }
        let mut free = std::mem::take(&mut self.free);
        self.solve_mass(free.as_mut_slice());
        self.free = free;
        // b = a* − γ − J q̈₀
        self.kin.jacobian.mul_to(&self.free, &mut self.rhs);
        for r in 0..self.rows {
            self.rhs[r] = self.kin.target[r] - self.kin.drift[r] - self.rhs[r];
        }
        self.solve_multipliers(set, settings)?;
        let mut qdd = std::mem::take(&mut self.qdd);
        self.minv_jt_times(&self.lambda, &mut qdd);
        self.qdd = qdd;
        for r in 0..nv {
            self.qdd[r] += self.free[r];
        }
        Ok(())
    }

    /// Factors `M` (+ `extra_diagonal`) into `factor`, the half solve `W` of `J_cᵀ` and
    /// `D = Wᵀ W`; `data.mass_matrix` and `self.kin.jacobian` must be current.
    pub(crate) fn factor_mass(
        &mut self,
        model: &Model<S>,
        data: &Data<S>,
        extra_diagonal: Option<&DVector<S>>,
    ) -> Result<(), ConstraintError> {
        self.factor.copy_from(&data.mass_matrix);
        if let Some(d) = extra_diagonal {
            for k in 0..self.nv {
                self.factor[(k, k)] += d[k];
            }
        }
        let res = if self.parents.is_empty() {
            cholesky_in_place(&mut self.factor, &mut self.stack)
        } else {
            ltl_in_place(&mut self.factor, &self.parents)
        };
        if let Err(k) = res {
            let joint = model
                .coordinate_bodies()
                .iter()
                .map(|&b| &model.joints()[b])
                .find(|j| k >= j.idx_v() && k < j.idx_v() + j.nv())
                .map_or_else(|| format!("#{k}"), |j| j.name().to_string());
            return Err(DynamicsError::Singular {
                joint,
                pivot: data.mass_matrix[(k, k)].re(),
            }
            .into());
        }
        let (nv, m) = (self.nv, self.rows);
        for r in 0..m {
            for k in 0..nv {
                self.w[(k, r)] = self.kin.jacobian[(r, k)];
            }
            let col = &mut self.w.as_mut_slice()[r * nv..(r + 1) * nv];
            half(&self.factor, &self.parents, col);
        }
        // D = Wᵀ W (symmetric).
        for c in 0..m {
            let wc = &self.w.as_slice()[c * nv..(c + 1) * nv];
            for r in c..m {
                let wr = &self.w.as_slice()[r * nv..(r + 1) * nv];
                let d: S = wr.iter().zip(wc).map(|(&a, &b)| a * b).sum();
                self.delassus[(r, c)] = d;
                self.delassus[(c, r)] = d;
            }
        }
        Ok(())
    }

    /// Factors `D + μI` (refusing a redundant row when `μ = 0`) and runs the proximal
    /// iterations on `self.rhs` into `self.lambda`.
    pub(crate) fn solve_multipliers(
        &mut self,
        set: &ConstraintSet,
        settings: &ProximalSettings,
    ) -> Result<(), ConstraintError> {
        let m = self.rows;
        self.lambda.fill(S::zero());
        self.iterations = 0;
        self.residual = 0.0;
        if m == 0 {
            return Ok(());
        }
        let mu = S::from_f64(settings.mu);
        for k in 0..m {
            self.delassus[(k, k)] += mu;
        }
        self.dfactor.copy_from(&self.delassus);
        if let Err((row, pivot)) = factor_checked(&mut self.dfactor) {
            return Err(ConstraintError::Redundant {
                constraint: set.constraint_of_row(row).name().to_string(),
                row,
                pivot,
            });
        }
        let scale = self.rhs.iter().fold(1.0f64, |a, v| a.max(v.re().abs()));
        let tolerance = settings.tolerance * scale;
        let iterations = if settings.mu == 0.0 {
            1
        } else {
            settings.max_iter
        };
        for it in 1..=iterations {
            for r in 0..m {
                self.step[r] = self.rhs[r] + mu * self.lambda[r];
            }
            solve_factored(&self.dfactor, self.step.as_mut_slice());
            std::mem::swap(&mut self.lambda, &mut self.step);
            // Residual ‖D λ − b‖∞ with D = (D + μI) − μI.
            let mut res = 0.0f64;
            for r in 0..m {
                let mut s = -(mu * self.lambda[r]) - self.rhs[r];
                for c in 0..m {
                    s += self.delassus[(r, c)] * self.lambda[c];
                }
                if !s.re().is_finite() {
                    res = f64::INFINITY;
                    break;
                }
                res = res.max(s.re().abs());
            }
            self.iterations = it;
            self.residual = res;
            if res <= tolerance {
                return Ok(());
            }
        }
        if settings.mu == 0.0 && self.residual.is_finite() && self.residual <= 1e3 * tolerance {
            // One exact solve of an ill-conditioned but regular system: as good as it gets.
            return Ok(());
        }
        Err(ConstraintError::NotConverged {
            iterations: self.iterations,
            residual: self.residual,
            tolerance,
        })
    }
}

/// `A = L Lᵀ` in place (lower triangle), for small m × m matrices and any scalar; `Err((k,
/// pivot / A_kk))` at the first pivot below [`REDUNDANCY_TOLERANCE`] of its diagonal entry.
pub(crate) fn factor_checked<S: Real>(a: &mut DMatrix<S>) -> Result<(), (usize, f64)> {
    let n = a.nrows();
    for j in 0..n {
        let diag = a[(j, j)].re();
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        let rel = if diag > 0.0 { d.re() / diag } else { d.re() };
        if rel.partial_cmp(&REDUNDANCY_TOLERANCE) != Some(std::cmp::Ordering::Greater)
            || !d.re().is_finite()
        {
            return Err((j, rel));
        }
        let l = d.sqrt();
        a[(j, j)] = l;
        for i in j + 1..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s / l;
        }
    }
    Ok(())
}

/// Solves `L Lᵀ x = b` in place, `L` from [`factor_checked`].
pub(crate) fn solve_factored<S: Real>(l: &DMatrix<S>, b: &mut [S]) {
    let n = l.nrows();
    for i in 0..n {
        let mut s = b[i];
        for j in 0..i {
            s -= l[(i, j)] * b[j];
        }
        b[i] = s / l[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for j in i + 1..n {
            s -= l[(j, i)] * b[j];
        }
        b[i] = s / l[(i, i)];
    }
}

/// `M = Lᵀ L` in place along the tree (Featherstone's LTL): `L` lower triangular with the
/// sparsity of `M` (entry `(k, i)` for `i` on `k`'s support path); `parents` =
/// `Model::parent_columns`. `Err(k)` at the first pivot that is not positive.
pub(crate) fn ltl_in_place<S: Real>(h: &mut DMatrix<S>, parents: &[usize]) -> Result<(), usize> {
    let n = h.nrows();
    for k in (0..n).rev() {
        let d = h[(k, k)];
        if d.re().partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) || !d.re().is_finite() {
            return Err(k);
        }
        let l = d.sqrt();
        h[(k, k)] = l;
        let mut i = parents[k];
        while i != NO_COLUMN {
            h[(k, i)] /= l;
            i = parents[i];
        }
        let mut i = parents[k];
        while i != NO_COLUMN {
            let lki = h[(k, i)];
            let mut j = i;
            while j != NO_COLUMN {
                let v = h[(i, j)] - lki * h[(k, j)];
                h[(i, j)] = v;
                j = parents[j];
            }
            i = parents[i];
        }
    }
    Ok(())
}

/// The first half of `M⁻¹`: `b ← L⁻ᵀ b` (tree-sparse, `M = Lᵀ L`) or `b ← L⁻¹ b` (dense,
/// `M = L Lᵀ`, `parents` empty).
#[inline]
pub(crate) fn half<S: Real>(l: &DMatrix<S>, parents: &[usize], b: &mut [S]) {
    let n = l.nrows();
    if parents.is_empty() {
        for i in 0..n {
            let mut s = b[i];
            for j in 0..i {
                s -= l[(i, j)] * b[j];
            }
            b[i] = s / l[(i, i)];
        }
        return;
    }
    for k in (0..n).rev() {
        if b[k] == S::zero() {
            continue;
        }
        let y = b[k] / l[(k, k)];
        b[k] = y;
        let mut i = parents[k];
        while i != NO_COLUMN {
            b[i] -= l[(k, i)] * y;
            i = parents[i];
        }
    }
}

/// The second half of `M⁻¹`: `b ← L⁻¹ b` (tree-sparse) or `b ← L⁻ᵀ b` (dense).
#[inline]
pub(crate) fn other_half<S: Real>(l: &DMatrix<S>, parents: &[usize], b: &mut [S]) {
    let n = l.nrows();
    if parents.is_empty() {
        for i in (0..n).rev() {
            let mut s = b[i];
            for j in i + 1..n {
                s -= l[(j, i)] * b[j];
            }
            b[i] = s / l[(i, i)];
        }
        return;
    }
    for k in 0..n {
        let mut s = b[k];
        let mut i = parents[k];
        while i != NO_COLUMN {
            s -= l[(k, i)] * b[i];
            i = parents[i];
        }
        b[k] = s / l[(k, k)];
    }
}
