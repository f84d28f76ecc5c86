//! Dense linear algebra on the nv × nv matrices of the algorithms, for any scalar: faer for
//! `f64` (the measured fast path), plain column-major loops for every other [`Real`] (faer's
//! kernels are written for its own float types, not for derivative types).

use faer::dyn_stack::{MemBuffer, MemStack};
use nalgebra::DMatrix;
use std::any::TypeId;
use urdyn_spatial::Real;

/// `x` as `f64` when `S` is `f64` (the dispatch to faer).
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn as_f64<S: Real>(x: &[S]) -> Option<&[f64]> {
    (TypeId::of::<S>() == TypeId::of::<f64>())
        // SAFETY: `S` is `f64` (same type id), so the slice's layout is that of `[f64]`.
        .then(|| unsafe { &*(x as *const [S] as *const [f64]) })
}

/// `x` as `f64` when `S` is `f64`, mutably.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn as_f64_mut<S: Real>(x: &mut [S]) -> Option<&mut [f64]> {
    (TypeId::of::<S>() == TypeId::of::<f64>())
        // SAFETY: as in `as_f64`.
        .then(|| unsafe { &mut *(x as *mut [S] as *mut [f64]) })
}

/// `out = α a b` for `n × n` matrices.
pub(crate) fn matmul_scaled<S: Real>(
    out: &mut DMatrix<S>,
    a: &DMatrix<S>,
    b: &DMatrix<S>,
    alpha: f64,
) {
    let n = a.nrows();
    if let (Some(o), Some(x), Some(y)) = (
        as_f64_mut(out.as_mut_slice()),
        as_f64(a.as_slice()),
        as_f64(b.as_slice()),
    ) {
        // In blocks of at most 16 × 16 × 16, which faer multiplies with its register kernels
        // (nano-gemm). A larger product goes to its packing GEMM, whose first call on a thread
        // reserves a buffer of twice the L3 cache's size (960 MB on a 480 MiB-L3 machine):
        // an out-of-memory abort under a memory limit, for products of 40 × 40 matrices.
        let (mut o, x, y) = (
            faer::MatMut::from_column_major_slice_mut(o, n, n),
            faer::MatRef::from_column_major_slice(x, n, n),
            faer::MatRef::from_column_major_slice(y, n, n),
        );
        const B: usize = 16;
        for c in (0..n).step_by(B) {
            let w = B.min(n - c);
            for r in (0..n).step_by(B) {
                let h = B.min(n - r);
                for k in (0..n).step_by(B) {
                    let d = B.min(n - k);
                    faer::linalg::matmul::matmul(
                        o.as_mut().submatrix_mut(r, c, h, w),
                        if k == 0 {
                            faer::Accum::Replace
                        } else {
                            faer::Accum::Add
                        },
                        x.submatrix(r, k, h, d),
                        y.submatrix(k, c, d, w),
                        alpha,
                        faer::Par::Seq,
                    );
                }
            }
        }
        return;
    }
    let alpha = S::from_f64(alpha);
    for c in 0..n {
        for r in 0..n {
            let s: S = (0..n).map(|k| a[(r, k)] * b[(k, c)]).sum();
            out[(r, c)] = alpha * s;
        }
    }
}

/// `A = L Lᵀ` in place for the symmetric `n × n` matrix in `factor` (the lower triangle is
/// read and overwritten by `L`); `Err(k)` at the first pivot that is not positive.
pub(crate) fn cholesky_in_place<S: Real>(
    factor: &mut DMatrix<S>,
    stack: &mut MemBuffer,
) -> Result<(), usize> {
    let n = factor.nrows();
    if let Some(f) = as_f64_mut(factor.as_mut_slice()) {
        return faer::linalg::cholesky::llt::factor::cholesky_in_place(
            faer::MatMut::from_column_major_slice_mut(f, n, n),
            Default::default(),
            faer::Par::Seq,
            MemStack::new(stack),
            Default::default(),
        )
        .map(|_| ())
        .map_err(
            |faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index }| index,
        );
    }
    for j in 0..n {
        let d = factor[(j, j)] - (0..j).map(|k| factor[(j, k)].squared()).sum::<S>();
        if !d.exceeds(S::zero(), 0.0) {
            return Err(j);
        }
        let l = d.sqrt();
        factor[(j, j)] = l;
        for i in j + 1..n {
            let s = factor[(i, j)] - (0..j).map(|k| factor[(i, k)] * factor[(j, k)]).sum::<S>();
            factor[(i, j)] = s / l;
        }
    }
    Ok(())
}

/// Solves `L Lᵀ X = B` in place for the `n × k` right-hand side `rhs` (column-major), `L`
/// the lower triangle of `factor` from [`cholesky_in_place`].
pub(crate) fn cholesky_solve_in_place<S: Real>(
    factor: &DMatrix<S>,
    rhs: &mut [S],
    k: usize,
    stack: &mut MemBuffer,
) {
    let n = factor.nrows();
    if let (Some(f), Some(b)) = (as_f64(factor.as_slice()), as_f64_mut(rhs)) {
        faer::linalg::cholesky::llt::solve::solve_in_place(
            faer::MatRef::from_column_major_slice(f, n, n),
            faer::MatMut::from_column_major_slice_mut(b, n, k),
            faer::Par::Seq,
            MemStack::new(stack),
        );
        return;
    }
    for c in 0..k {
        let b = &mut rhs[c * n..(c + 1) * n];
        for i in 0..n {
            let s = b[i] - (0..i).map(|j| factor[(i, j)] * b[j]).sum::<S>();
            b[i] = s / factor[(i, i)];
        }
        for i in (0..n).rev() {
            let s = b[i] - (i + 1..n).map(|j| factor[(j, i)] * b[j]).sum::<S>();
            b[i] = s / factor[(i, i)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use urdyn_spatial::Dual;

    /// The generic path (duals) and faer's (f64) give the same factor, solve and product.
    #[test]
    fn generic_path_matches_faer() {
        let n = 5;
        let b = DMatrix::<f64>::from_fn(n, n, |i, j| ((i * 3 + j * 5) % 7) as f64 - 3.0);
        let a = &b * b.transpose() + DMatrix::identity(n, n);
        let mut stack = MemBuffer::new(
            faer::linalg::cholesky::llt::factor::cholesky_in_place_scratch::<f64>(
                n,
                faer::Par::Seq,
                Default::default(),
            )
            .or(
                faer::linalg::cholesky::llt::solve::solve_in_place_scratch::<f64>(
                    n,
                    n,
                    faer::Par::Seq,
                ),
            ),
        );
        let mut f = a.clone();
        cholesky_in_place(&mut f, &mut stack).unwrap();
        let mut x = DMatrix::<f64>::identity(n, n);
        cholesky_solve_in_place(&f, x.as_mut_slice(), n, &mut stack);
        type D = Dual<f64, 1>;
        let mut fd = a.map(D::constant);
        cholesky_in_place(&mut fd, &mut stack).unwrap();
        let mut xd = DMatrix::<D>::identity(n, n);
        cholesky_solve_in_place(&fd, xd.as_mut_slice(), n, &mut stack);
        assert!((xd.map(|v| v.re) - &x).norm() < 1e-12);
        assert!((&a * &x - DMatrix::identity(n, n)).norm() < 1e-12);
        let mut p = DMatrix::zeros(n, n);
        matmul_scaled(&mut p, &a, &x, -1.0);
        let mut pd = DMatrix::<D>::zeros(n, n);
        matmul_scaled(&mut pd, &a.map(D::constant), &xd, -1.0);
        assert!((pd.map(|v| v.re) - &p).norm() < 1e-12);
        assert!(cholesky_in_place(&mut (-a).map(D::constant), &mut stack) == Err(0));
    }
}
