//! Products of 3-vectors and 3 × 3 matrices written out and always inlined, with nalgebra's
//! order of operations (so they give what nalgebra's operators give, bit for bit: checked
//! below).
//!
//! nalgebra's operators are generic functions marked `#[inline]`, a hint: in a long
//! recursion (the RNEA derivatives on four states in AVX2 lanes) the compiler keeps them as
//! calls, compiled for the baseline instruction set rather than the batch kernel's. The
//! spatial algebra (motions, forces, transforms, inertias) calls these instead.

use crate::Real;
use nalgebra::{Matrix3, Vector3};

/// `a × b`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn cross<S: Real>(a: &Vector3<S>, b: &Vector3<S>) -> Vector3<S> {
    Vector3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

/// `m v`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn mul3<S: Real>(m: &Matrix3<S>, v: &Vector3<S>) -> Vector3<S> {
    let c = m.as_slice(); // column-major: m[(i, j)] = c[i + 3 j]
    Vector3::new(
        c[0] * v.x + c[3] * v.y + c[6] * v.z,
        c[1] * v.x + c[4] * v.y + c[7] * v.z,
        c[2] * v.x + c[5] * v.y + c[8] * v.z,
    )
}

/// `a b` of 3 × 3 matrices (column by column, as nalgebra's small products).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn mul33<S: Real>(a: &Matrix3<S>, b: &Matrix3<S>) -> Matrix3<S> {
    let (x, y) = (a.as_slice(), b.as_slice());
    let mut c = [S::zero(); 9];
    for j in 0..3 {
        for i in 0..3 {
            c[i + 3 * j] = x[i] * y[3 * j] + x[i + 3] * y[3 * j + 1] + x[i + 6] * y[3 * j + 2];
        }
    }
    Matrix3::from_column_slice(&c)
}

/// `mᵀ v`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn tr_mul3<S: Real>(m: &Matrix3<S>, v: &Vector3<S>) -> Vector3<S> {
    let c = m.as_slice();
    Vector3::new(
        c[0] * v.x + c[1] * v.y + c[2] * v.z,
        c[3] * v.x + c[4] * v.y + c[5] * v.z,
        c[6] * v.x + c[7] * v.y + c[8] * v.z,
    )
}

/// `a · b`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn dot3<S: Real>(a: &Vector3<S>, b: &Vector3<S>) -> S {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// `a + b`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn add3<S: Real>(a: &Vector3<S>, b: &Vector3<S>) -> Vector3<S> {
    Vector3::new(a.x + b.x, a.y + b.y, a.z + b.z)
}

/// `a − b`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn sub3<S: Real>(a: &Vector3<S>, b: &Vector3<S>) -> Vector3<S> {
    Vector3::new(a.x - b.x, a.y - b.y, a.z - b.z)
}

/// `a k`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn scale3<S: Real>(a: &Vector3<S>, k: S) -> Vector3<S> {
    Vector3::new(a.x * k, a.y * k, a.z * k)
}

/// `a += b` on 3 × 3 matrices.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn add_assign33<S: Real>(a: &mut Matrix3<S>, b: &Matrix3<S>) {
    for (x, y) in a.as_mut_slice().iter_mut().zip(b.as_slice()) {
        *x += *y;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each product equals nalgebra's operator bit for bit on random inputs (so the scalar
    /// path computes what it computed with the operators).
    #[test]
    fn products_equal_nalgebras_operators_bit_for_bit() {
        let mut seed = 0x1234_5678_9abc_def0u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((seed % 7) as i32 - 3)
        };
        let bits = |v: &Vector3<f64>| v.map(f64::to_bits);
        for _ in 0..2000 {
            let m = Matrix3::from_fn(|_, _| next());
            let (a, b) = (
                Vector3::new(next(), next(), next()),
                Vector3::new(next(), next(), next()),
            );
            let k = next();
            assert_eq!(bits(&cross(&a, &b)), bits(&a.cross(&b)));
            assert_eq!(bits(&mul3(&m, &a)), bits(&(m * a)));
            let n = Matrix3::from_fn(|_, _| next());
            assert_eq!(mul33(&m, &n).map(f64::to_bits), (m * n).map(f64::to_bits));
            assert_eq!(bits(&tr_mul3(&m, &a)), bits(&(m.transpose() * a)));
            assert_eq!(bits(&tr_mul3(&m, &a)), bits(&m.tr_mul(&a)));
            assert_eq!(dot3(&a, &b).to_bits(), a.dot(&b).to_bits());
            assert_eq!(bits(&add3(&a, &b)), bits(&(a + b)));
            assert_eq!(bits(&sub3(&a, &b)), bits(&(a - b)));
            assert_eq!(bits(&scale3(&a, k)), bits(&(a * k)));
            let (mut x, y) = (m, Matrix3::from_fn(|_, _| next()));
            add_assign33(&mut x, &y);
            assert_eq!(x.map(f64::to_bits), (m + y).map(f64::to_bits));
        }
    }
}
