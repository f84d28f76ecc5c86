//! The joint step of the articulated-body algorithm, with the one singularity rule.
//!
//! For joint `i` with motion subspace `S` (child frame), articulated inertia `Iᴬ` and bias
//! force `pᴬ` of its body: `U = IᴬS`, `D = SᵀU`, `u = τ − Sᵀpᴬ`; passed to the parent
//! `Iᵃ = Iᴬ − UD⁻¹Uᵀ`, `pᵃ = pᴬ + Iᵃc + UD⁻¹u`; in the forward pass
//! `q̈ = D⁻¹(u − Uᵀa′)`, `a = a′ + Sq̈`. Each joint kind calls [`backward_one`] (1-DoF, with
//! `U` read off `Iᴬ` where it can) or [`backward_general`], and the matching forward step.

use super::JointModel;
use nalgebra::{Matrix6, Vector6};
use urdyn_spatial::{Force, Motion};

/// Relative pivot below which a joint is considered to see no inertia.
///
/// One rule for every path (1-, 3- and 6-DoF ABA steps and the Cholesky factor of M for
/// mimic models): a Cholesky pivot `dₖ` of `D = SᵀIᴬS` (of `M`) is singular when
/// `dₖ ≤ PIVOT_TOLERANCE · σₖ`, where `σₖ = Σⱼ S_{jk}² Iᴬⱼⱼ` (`σₖ = M_kk`) is the pivot's own
/// scale: the diagonal of the inertia seen along that column, in that column's units (kg for
/// a slider, kg·m² for a hinge). Comparing with the largest entry of `Iᴬ` instead mixes units
/// and calls a slider far from the origin singular.
pub const PIVOT_TOLERANCE: f64 = 1e-12;

/// Whether a pivot passes the test of [`PIVOT_TOLERANCE`] against its scale (false for NaN).
#[inline]
pub fn regular(pivot: f64, scale: f64) -> bool {
    pivot > PIVOT_TOLERANCE * scale
}

/// `σ = Σⱼ sⱼ² Iᴬⱼⱼ` for a motion-subspace column `s`.
#[inline]
pub fn pivot_scale(ia: &Matrix6<f64>, s: &Vector6<f64>) -> f64 {
    (0..6).map(|j| s[j] * s[j] * ia[(j, j)]).sum()
}

/// What the backward pass leaves for the forward pass of one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArticulatedStep {
    /// `U = Iᴬ S` (child frame; columns `0..nv`).
    pub u: Matrix6<f64>,
    /// `D⁻¹ = (Sᵀ Iᴬ S)⁻¹` (top-left `nv × nv`).
    pub d_inv: Matrix6<f64>,
    /// `u = τ − Sᵀ pᴬ` (first `nv` entries).
    pub u_vec: Vector6<f64>,
    /// `D⁻¹u`, for the kinds whose forward step needs only that (the free joint: `S = 1`, so
    /// `U = D = Iᴬ` and `q̈ = D⁻¹u − a′`; it leaves `u` and `d_inv` unset).
    pub d_inv_u: Vector6<f64>,
}

impl ArticulatedStep {
    /// All zeros.
    pub const ZERO: ArticulatedStep = ArticulatedStep {
        u: Matrix6::new(
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0,
        ),
        d_inv: Matrix6::new(
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0,
        ),
        u_vec: Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        d_inv_u: Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };
}

/// The inertia and bias force a body passes to its parent: `(Iᵃ, pᵃ)` in its own frame.
pub type ToParent = Option<(Matrix6<f64>, Vector6<f64>)>;

/// Backward step of a 1-DoF joint: `s` its column of `S`, `u = Iᴬ s`, `scale` the pivot scale
/// `σ`, `s_pa = sᵀ pᴬ`. `Err(pivot)` when the joint sees no inertia.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn backward_one(
    s: &Vector6<f64>,
    u: Vector6<f64>,
    scale: f64,
    s_pa: f64,
    ia: &Matrix6<f64>,
    pa: &Force,
    c: &Motion,
    tau: f64,
    step: &mut ArticulatedStep,
    to_parent: bool,
) -> Result<ToParent, f64> {
    let d = s.dot(&u);
    if !regular(d, scale) {
        return Err(d);
    }
    let uu = tau - s_pa;
    let d_inv = 1.0 / d; // one division, then products
    step.u.set_column(0, &u);
    step.d_inv[(0, 0)] = d_inv;
    step.u_vec[0] = uu;
    if !to_parent {
        return Ok(None);
    }
    let u_d = u * d_inv;
    let iam = ia - u_d * u.transpose();
    let pam = pa.to_vector() + iam * c.to_vector() + u_d * uu;
    Ok(Some((iam, pam)))
}

/// Backward step of any joint from its columns `Sₖ` and projections `(Sᵀf)ₖ`.
#[inline]
pub fn backward_general<J: JointModel + ?Sized>(
    joint: &J,
    ia: &Matrix6<f64>,
    pa: &Force,
    c: &Motion,
    tau: &[f64],
    step: &mut ArticulatedStep,
    to_parent: bool,
) -> Result<ToParent, f64> {
    let nv = joint.nv();
    if nv == 1 {
        let s = joint.column(0).to_vector();
        let u = ia * s;
        let scale = pivot_scale(ia, &s);
        return backward_one(
            &s,
            u,
            scale,
            joint.project(pa, 0),
            ia,
            pa,
            c,
            tau[0],
            step,
            to_parent,
        );
    }
    let mut u = Matrix6::zeros();
    let mut d = Matrix6::zeros();
    let mut uvec = Vector6::zeros();
    let mut scale = [0.0; 6];
    for k in 0..nv {
        let s = joint.column(k).to_vector();
        let col = ia * s;
        u.set_column(k, &col);
        let fcol = Force::from_vector(&col);
        for kk in 0..nv {
            d[(kk, k)] = joint.project(&fcol, kk);
        }
        uvec[k] = tau[k] - joint.project(pa, k);
        scale[k] = pivot_scale(ia, &s);
    }
    backward_factor(u, &d, uvec, &scale, nv, ia, pa, c, step, to_parent)
}

/// The multi-DoF tail of the backward step once `U`, `D`, `u` and the pivot scales are known:
/// `D⁻¹` by a tested Cholesky factorization, then `(Iᵃ, pᵃ)`.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn backward_factor(
    u: Matrix6<f64>,
    d: &Matrix6<f64>,
    uvec: Vector6<f64>,
    scale: &[f64; 6],
    nv: usize,
    ia: &Matrix6<f64>,
    pa: &Force,
    c: &Motion,
    step: &mut ArticulatedStep,
    to_parent: bool,
) -> Result<ToParent, f64> {
    let l = cholesky_tested(d, nv, scale).map_err(|(_, pivot)| pivot)?;
    let dinv = spd_inverse_from_factor(&l, nv);
    step.u = u;
    step.d_inv = dinv;
    step.u_vec = uvec;
    if !to_parent {
        return Ok(None);
    }
    let udinv = u * dinv;
    let iam = ia - udinv * u.transpose();
    let pam = pa.to_vector() + iam * c.to_vector() + udinv * uvec;
    Ok(Some((iam, pam)))
}

/// Forward step of a 1-DoF joint with column `s`: writes `q̈` to `qdd[0]`, returns `a′ + s q̈`.
#[inline(always)]
pub fn forward_one(s: Motion, step: &ArticulatedStep, a: &Motion, qdd: &mut [f64]) -> Motion {
    let av = a.to_vector();
    let x = step.d_inv[(0, 0)] * (step.u_vec[0] - step.u.column(0).dot(&av));
    qdd[0] = x;
    *a + s * x
}

/// Forward step of any joint: `q̈ = D⁻¹(u − Uᵀa′)` into `qdd` (length nv), returns `a′ + Sq̈`.
#[inline]
pub fn forward_general<J: JointModel + ?Sized>(
    joint: &J,
    step: &ArticulatedStep,
    a: &Motion,
    qdd: &mut [f64],
) -> Motion {
    let nv = joint.nv();
    if nv == 1 {
        return forward_one(joint.column(0), step, a, qdd);
    }
    let rhs = step.u_vec - step.u.transpose() * a.to_vector();
    let x = step.d_inv * rhs;
    let mut acc = *a;
    for k in 0..nv {
        qdd[k] = x[k];
        acc += joint.column(k) * x[k];
    }
    acc
}

/// Cholesky factor of the leading `n × n` block of `d` with the pivot test of
/// [`PIVOT_TOLERANCE`] against `scale`; `Err((k, pivot))` at the first singular pivot.
pub fn cholesky_tested(
    d: &Matrix6<f64>,
    n: usize,
    scale: &[f64; 6],
) -> Result<Matrix6<f64>, (usize, f64)> {
    let mut l = Matrix6::zeros();
    for k in 0..n {
        let pivot = d[(k, k)] - (0..k).map(|j| l[(k, j)] * l[(k, j)]).sum::<f64>();
        if !regular(pivot, scale[k]) {
            return Err((k, pivot));
        }
        let lkk = pivot.sqrt();
        l[(k, k)] = lkk;
        for i in k + 1..n {
            let v = d[(i, k)] - (0..k).map(|j| l[(i, j)] * l[(k, j)]).sum::<f64>();
            l[(i, k)] = v / lkk;
        }
    }
    Ok(l)
}

/// `x = A⁻¹ b` for a symmetric 6×6 `A` by an `L D Lᵀ` factorization (no square roots, no
/// inverse), testing each pivot `dₖ` against `scale[k]` with the rule of [`PIVOT_TOLERANCE`]
/// (the pivots are those of the Cholesky factorization, `dₖ = lₖₖ²`). `Err((k, dₖ))` at the
/// first singular pivot.
pub fn ldlt_solve_tested(
    a: &Matrix6<f64>,
    b: &Vector6<f64>,
    scale: &[f64; 6],
) -> Result<Vector6<f64>, (usize, f64)> {
    let mut l = Matrix6::<f64>::zeros(); // unit lower triangle (strictly lower part stored)
    let mut d = [0.0; 6];
    let mut d_inv = [0.0; 6];
    for k in 0..6 {
        let mut pivot = a[(k, k)];
        for j in 0..k {
            pivot -= l[(k, j)] * l[(k, j)] * d[j];
        }
        if !regular(pivot, scale[k]) {
            return Err((k, pivot));
        }
        d[k] = pivot;
        d_inv[k] = 1.0 / pivot;
        for i in k + 1..6 {
            let mut v = a[(i, k)];
            for j in 0..k {
                v -= l[(i, j)] * l[(k, j)] * d[j];
            }
            l[(i, k)] = v * d_inv[k];
        }
    }
    let mut x = *b;
    for i in 0..6 {
        for j in 0..i {
            x[i] -= l[(i, j)] * x[j];
        }
    }
    for i in 0..6 {
        x[i] *= d_inv[i];
    }
    for i in (0..6).rev() {
        for j in i + 1..6 {
            x[i] -= l[(j, i)] * x[j];
        }
    }
    Ok(x)
}

/// `(L Lᵀ)⁻¹ = L⁻ᵀ L⁻¹` from the Cholesky factor `L` (lower triangle of the leading `n × n`
/// block of `l`) of an SPD matrix: `L⁻¹` by substitution with one division per row, then the
/// symmetric product. nalgebra's `Cholesky::inverse` solves against the identity with a
/// division per entry, which perf showed dominating a free-flyer's ABA step.
pub fn spd_inverse_from_factor(l: &Matrix6<f64>, n: usize) -> Matrix6<f64> {
    let mut inv_diag = [0.0; 6];
    for i in 0..n {
        inv_diag[i] = 1.0 / l[(i, i)];
    }
    let mut m = Matrix6::zeros(); // L⁻¹, lower triangular
    for j in 0..n {
        m[(j, j)] = inv_diag[j];
        for i in j + 1..n {
            let s: f64 = (j..i).map(|k| l[(i, k)] * m[(k, j)]).sum();
            m[(i, j)] = -s * inv_diag[i];
        }
    }
    let mut out = Matrix6::zeros();
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (i..n).map(|k| m[(k, i)] * m[(k, j)]).sum();
            out[(i, j)] = s;
            out[(j, i)] = s;
        }
    }
    out
}
