//! Inverses of the small dense matrices the joint models need, for any [`Real`] (nalgebra's
//! `try_inverse` asks for its own `ComplexField`, which derivative types need not implement).

use crate::Real;
use nalgebra::{Matrix3, Matrix6};

/// `m⁻¹` by cofactors (`adj(m) / det m`); `None` when the determinant's real part is zero.
pub fn inverse3<S: Real>(m: &Matrix3<S>) -> Option<Matrix3<S>> {
    let c = |r0: usize, r1: usize, c0: usize, c1: usize| {
        m[(r0, c0)] * m[(r1, c1)] - m[(r0, c1)] * m[(r1, c0)]
    };
    // Cofactors of the first column, then the determinant along it.
    let (a00, a10, a20) = (c(1, 2, 1, 2), -c(0, 2, 1, 2), c(0, 1, 1, 2));
    let det = m[(0, 0)] * a00 + m[(1, 0)] * a10 + m[(2, 0)] * a20;
    if det.re() == 0.0 || !det.re().is_finite() {
        return None;
    }
    let inv = S::one() / det;
    #[rustfmt::skip]
    let adj = Matrix3::new(
        a00, a10, a20,
        -c(1, 2, 0, 2), c(0, 2, 0, 2), -c(0, 1, 0, 2),
        c(1, 2, 0, 1), -c(0, 2, 0, 1), c(0, 1, 0, 1),
    );
    Some(adj * inv)
}

/// `m⁻¹` by Gauss–Jordan elimination with partial pivoting (largest real part in the column);
/// `None` when a pivot's real part is zero.
pub fn inverse6<S: Real>(m: &Matrix6<S>) -> Option<Matrix6<S>> {
    let mut a = *m;
    let mut inv = Matrix6::<S>::identity();
    for k in 0..6 {
        let p = (k..6).max_by(|&i, &j| a[(i, k)].re().abs().total_cmp(&a[(j, k)].re().abs()))?;
        let pivot = a[(p, k)];
        if pivot.re() == 0.0 || !pivot.re().is_finite() {
            return None;
        }
        a.swap_rows(k, p);
        inv.swap_rows(k, p);
        let r = S::one() / pivot;
        for j in 0..6 {
            a[(k, j)] *= r;
            inv[(k, j)] *= r;
        }
        for i in 0..6 {
            if i != k {
                let f = a[(i, k)];
                for j in 0..6 {
                    let (akj, ikj) = (a[(k, j)], inv[(k, j)]);
                    a[(i, j)] -= f * akj;
                    inv[(i, j)] -= f * ikj;
                }
            }
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverses_match_nalgebra() {
        let m3 = Matrix3::new(2.0, 0.3, -1.0, 0.1, 1.5, 0.2, -0.4, 0.7, 3.0);
        let e3 = m3.try_inverse().unwrap();
        assert!((inverse3(&m3).unwrap() - e3).norm() < 1e-14);
        let m6 = Matrix6::from_fn(|i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + if i == j { 6.0 } else { 0.0 }
        });
        let e6 = m6.try_inverse().unwrap();
        assert!((inverse6(&m6).unwrap() - e6).norm() < 1e-13);
        assert!(inverse3(&Matrix3::<f64>::zeros()).is_none());
        assert!(inverse6(&Matrix6::<f64>::zeros()).is_none());
    }
}
