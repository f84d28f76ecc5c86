//! The joint step of the articulated-body algorithm, with the one singularity rule.
//!
//! For joint `i` with motion subspace `S` (child frame), articulated inertia `Iᴬ` and bias
//! force `pᴬ` of its body: `U = IᴬS`, `D = SᵀU`, `u = τ − Sᵀpᴬ`; passed to the parent
//! `Iᵃ = Iᴬ − UD⁻¹Uᵀ`, `pᵃ = pᴬ + Iᵃc + UD⁻¹u`; in the forward pass
//! `q̈ = D⁻¹(u − Uᵀa′)`, `a = a′ + Sq̈`. Each joint kind calls [`backward_one`] (1-DoF, with
//! `U` read off `Iᴬ` where it can) or [`backward_general`], and the matching forward step.

use super::JointModel;
use nalgebra::{Matrix6, Vector6};
use urdyn_spatial::{Force, Motion, Real};

/// Relative pivot below which a joint is considered to see no inertia.
///
/// One rule for every path (1-, 3- and 6-DoF ABA steps and the Cholesky factor of M for
/// mimic models): a Cholesky pivot `dₖ` of `D = SᵀIᴬS` (of `M`) is singular when
/// `dₖ ≤ PIVOT_TOLERANCE · σₖ`, where `σₖ = Σⱼ S_{jk}² Iᴬⱼⱼ` (`σₖ = M_kk`) is the pivot's own
/// scale: the diagonal of the inertia seen along that column, in that column's units (kg for
/// a slider, kg·m² for a hinge). Comparing with the largest entry of `Iᴬ` instead mixes units
/// and calls a slider far from the origin singular.
pub const PIVOT_TOLERANCE: f64 = 1e-12;

/// Whether a pivot passes the test of [`PIVOT_TOLERANCE`] against its scale (false for NaN),
/// tested on the real parts of every lane (a block of states passes when each state does).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn regular<S: Real>(pivot: S, scale: S) -> bool {
    pivot.exceeds(scale, PIVOT_TOLERANCE)
}

/// `σ = Σⱼ sⱼ² Iᴬⱼⱼ` for a motion-subspace column `s`.
#[inline]
pub fn pivot_scale<S: Real>(ia: &Matrix6<S>, s: &Vector6<S>) -> S {
    (0..6).map(|j| s[j] * s[j] * ia[(j, j)]).sum::<S>()
}

/// What the backward pass leaves for the forward pass of one joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArticulatedStep<S: Real = f64> {
    /// `U = Iᴬ S` (child frame; columns `0..nv`).
    pub u: Matrix6<S>,
    /// `D⁻¹ = (Sᵀ Iᴬ S)⁻¹` (top-left `nv × nv`).
    pub d_inv: Matrix6<S>,
    /// `u = τ − Sᵀ pᴬ` (first `nv` entries).
    pub u_vec: Vector6<S>,
    /// `D⁻¹u`, for the kinds whose forward step needs only that (the free joint: `S = 1`, so
    /// `U = D = Iᴬ` and `q̈ = D⁻¹u − a′`; it leaves `u` and `d_inv` unset).
    pub d_inv_u: Vector6<S>,
}

impl<S: Real> ArticulatedStep<S> {
    /// All zeros (the initial workspace).
    pub fn zero() -> ArticulatedStep<S> {
        ArticulatedStep {
            u: Matrix6::zeros(),
            d_inv: Matrix6::zeros(),
            u_vec: Vector6::zeros(),
            d_inv_u: Vector6::zeros(),
        }
    }
}

pub type ToParent<S = f64> = Option<(Matrix6<S>, Vector6<S>)>;

/// Backward step of a 1-DoF joint: `s` its column of `S`, `u = Iᴬ s`, `scale` the pivot scale
/// `σ`, `s_pa = sᵀ pᴬ`. `Err(pivot)` when the joint sees no inertia.
#[allow(clippy::too_many_arguments)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn backward_one<S: Real>(
    s: &Vector6<S>,
    u: Vector6<S>,
    scale: S,
    s_pa: S,
    ia: &Matrix6<S>,
    pa: &Force<S>,
    c: &Motion<S>,
    tau: S,
    step: &mut ArticulatedStep<S>,
    to_parent: bool,
) -> Result<ToParent<S>, f64> {
    let d = s.dot(&u);
    if !regular(d, scale) {
        return Err(d.re());
    }
    let uu = tau - s_pa;
    let d_inv = S::one() / d; // one division, then products
    step.u.set_column(0, &u);
    step.d_inv[(0, 0)] = d_inv;
    step.u_vec[0] = uu;
    if !to_parent {
        return Ok(None);
    }
    // Entry by entry, in nalgebra's order of operations: these loops inline into the batch
    // kernels (nalgebra's generic outer product and matrix-vector product are not inlined
    // there, and run without the kernels' instruction set).
    // `Iᵃ` is symmetric: its upper triangle, mirrored (21 products, not 36; exactly
    // symmetric, so the parent's `Iᴬ` stays so, and a traced program shares each pair).
    let u_d = u * d_inv;
    let mut iam = *ia;
    for j in 0..6 {
        for i in 0..=j {
            let v = ia[(i, j)] - u_d[i] * u[j];
            iam[(i, j)] = v;
            iam[(j, i)] = v;
        }
    }
    let cv = c.to_vector();
    let iam_c = columns_times(&iam, 0, &[cv[0], cv[1], cv[2], cv[3], cv[4], cv[5]]);
    let pav = pa.to_vector();
    let mut pam = pav;
    for r in 0..6 {
        pam[r] = (pav[r] + iam_c[r]) + u_d[r] * uu;
    }
    Ok(Some((iam, pam)))
}

/// `Σₖ M[:, first + k] vₖ`, the columns `first..first + N` of a 6 × 6 matrix times `v`, summed
/// in nalgebra's order (column by column) — a loop that inlines into the batch kernels.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn columns_times<S: Real, const N: usize>(
    m: &Matrix6<S>,
    first: usize,
    v: &[S; N],
) -> Vector6<S> {
    let mut out = Vector6::zeros();
    for r in 0..6 {
        out[r] = m[(r, first)] * v[0];
    }
    for (k, &vk) in v.iter().enumerate().skip(1) {
        for r in 0..6 {
            out[r] += m[(r, first + k)] * vk;
        }
    }
    out
}

/// Backward step of any joint from its columns `Sₖ` and projections `(Sᵀf)ₖ`.
#[inline]
pub fn backward_general<S: Real, J: JointModel + ?Sized>(
    joint: &J,
    ia: &Matrix6<S>,
    pa: &Force<S>,
    c: &Motion<S>,
    tau: &[S],
    step: &mut ArticulatedStep<S>,
    to_parent: bool,
) -> Result<ToParent<S>, f64> {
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
    let mut scale = [S::zero(); 6];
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
pub fn backward_factor<S: Real>(
    u: Matrix6<S>,
    d: &Matrix6<S>,
    uvec: Vector6<S>,
    scale: &[S; 6],
    nv: usize,
    ia: &Matrix6<S>,
    pa: &Force<S>,
    c: &Motion<S>,
    step: &mut ArticulatedStep<S>,
    to_parent: bool,
) -> Result<ToParent<S>, f64> {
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
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn forward_one<S: Real>(
    s: Motion<S>,
    step: &ArticulatedStep<S>,
    a: &Motion<S>,
    qdd: &mut [S],
) -> Motion<S> {
    let av = a.to_vector();
    let x = step.d_inv[(0, 0)] * (step.u_vec[0] - step.u.column(0).dot(&av));
    qdd[0] = x;
    *a + s * x
}

/// Forward step of any joint: `q̈ = D⁻¹(u − Uᵀa′)` into `qdd` (length nv), returns `a′ + Sq̈`.
#[inline]
pub fn forward_general<S: Real, J: JointModel + ?Sized>(
    joint: &J,
    step: &ArticulatedStep<S>,
    a: &Motion<S>,
    qdd: &mut [S],
) -> Motion<S> {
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
pub fn cholesky_tested<S: Real>(
    d: &Matrix6<S>,
    n: usize,
    scale: &[S; 6],
) -> Result<Matrix6<S>, (usize, f64)> {
    let mut l = Matrix6::zeros();
    for k in 0..n {
        let pivot = d[(k, k)] - (0..k).map(|j| l[(k, j)] * l[(k, j)]).sum::<S>();
        if !regular(pivot, scale[k]) {
            return Err((k, pivot.re()));
        }
        let lkk = pivot.sqrt();
        l[(k, k)] = lkk;
        for i in k + 1..n {
            let v = d[(i, k)] - (0..k).map(|j| l[(i, j)] * l[(k, j)]).sum::<S>();
            l[(i, k)] = v / lkk;
        }
    }
    Ok(l)
}

/// `x = A⁻¹ b` for a symmetric 6×6 `A` by an `L D Lᵀ` factorization (no square roots, no
/// inverse), testing each pivot `dₖ` against `scale[k]` with the rule of [`PIVOT_TOLERANCE`]
/// (the pivots are those of the Cholesky factorization, `dₖ = lₖₖ²`). `Err((k, dₖ))` at the
/// first singular pivot.
pub fn ldlt_solve_tested<S: Real>(
    a: &Matrix6<S>,
    b: &Vector6<S>,
    scale: &[S; 6],
) -> Result<Vector6<S>, (usize, f64)> {
    let mut l = Matrix6::<S>::zeros(); // unit lower triangle (strictly lower part stored)
    let mut d = [S::zero(); 6];
    let mut d_inv = [S::zero(); 6];
    for k in 0..6 {
        let mut pivot = a[(k, k)];
        for j in 0..k {
            pivot -= l[(k, j)] * l[(k, j)] * d[j];
        }
        if !regular(pivot, scale[k]) {
            return Err((k, pivot.re()));
        }
        d[k] = pivot;
        d_inv[k] = S::one() / pivot;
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
            let t = l[(i, j)] * x[j];
            x[i] -= t;
        }
    }
    for i in 0..6 {
        x[i] *= d_inv[i];
    }
    for i in (0..6).rev() {
        for j in i + 1..6 {
            let t = l[(j, i)] * x[j];
            x[i] -= t;
        }
    }
    Ok(x)
}

/// `(L Lᵀ)⁻¹ = L⁻ᵀ L⁻¹` from the Cholesky factor `L` (lower triangle of the leading `n × n`
/// block of `l`) of an SPD matrix: `L⁻¹` by substitution with one division per row, then the
/// symmetric product. nalgebra's `Cholesky::inverse` solves against the identity with a
/// division per entry, which perf showed dominating a free-flyer's ABA step.
pub fn spd_inverse_from_factor<S: Real>(l: &Matrix6<S>, n: usize) -> Matrix6<S> {
    let mut inv_diag = [S::zero(); 6];
    for i in 0..n {
        inv_diag[i] = S::one() / l[(i, i)];
    }
    let mut m = Matrix6::zeros(); // L⁻¹, lower triangular
    for j in 0..n {
        m[(j, j)] = inv_diag[j];
        for i in j + 1..n {
            let s: S = (j..i).map(|k| l[(i, k)] * m[(k, j)]).sum();
            m[(i, j)] = -s * inv_diag[i];
        }
    }
    let mut out = Matrix6::zeros();
    for i in 0..n {
        for j in 0..=i {
            let s: S = (i..n).map(|k| m[(k, i)] * m[(k, j)]).sum();
            out[(i, j)] = s;
            out[(j, i)] = s;
        }
    }
    out
}
