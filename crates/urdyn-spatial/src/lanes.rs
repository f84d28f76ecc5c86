//! `Lanes<W>`: `W` independent `f64` numbers computed in lock step, the number type of the
//! batch algorithms (one state per lane).
//!
//! Every operation is lane-wise on a `[f64; W]` written as a plain loop, which LLVM turns
//! into vector instructions of whatever width the enclosing function is compiled for: SSE2
//! (two lanes per instruction) in a generic x86-64 build, AVX2 (four) or AVX-512 (eight)
//! inside a function compiled with those features (the batch driver in
//! `urdyn_algorithms::batch` selects one at run time). The results of each lane are those of
//! the `f64` code bit for bit: the same IEEE operations in the same order, no fused
//! multiply-add, no reassociation (`sin`/`cos` are the same `libm` kernel per lane).
//!
//! Value-dependent branches cannot be taken per lane, so [`Real`] has [`Real::LANES`],
//! [`Real::lane`] and [`Real::select`]: a pivot test asks that *every* lane passes (the
//! batch driver re-runs a block with a failing lane on the scalar path for the exact error),
//! and a series switch computes both sides and selects lane-wise when lanes disagree
//! ([`crate::lane_mask`]). [`Real::re`] is lane 0, for messages only.
//!
//! Equality (`==`) holds when every lane is equal, so a test that skips work on an exact zero
//! skips it only when it is zero on every lane.

use crate::Real;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// `W` `f64` lanes (see the module documentation). `W` is at most 64 (the width of a
/// [`Real::select`] mask).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<const W: usize>(pub [f64; W]);

impl<const W: usize> Lanes<W> {
    /// Every lane `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Lanes([x; W])
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let mut out = self.0;
        for o in out.iter_mut() {
            *o = f(*o);
        }
        Lanes(out)
    }

    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        let mut out = self.0;
        for (a, b) in out.iter_mut().zip(o.0) {
            *a = f(*a, b);
        }
        Lanes(out)
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $atr:ident, $af:ident, $op:tt) => {
        impl<const W: usize> $tr for Lanes<W> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                self.zip(o, |a, b| a $op b)
            }
        }
        impl<const W: usize> $atr for Lanes<W> {
            #[inline(always)]
            fn $af(&mut self, o: Self) {
                for (a, b) in self.0.iter_mut().zip(o.0) {
                    *a = *a $op b;
                }
            }
        }
    };
}
lane_op!(Add, add, AddAssign, add_assign, +);
lane_op!(Sub, sub, SubAssign, sub_assign, -);
lane_op!(Mul, mul, MulAssign, mul_assign, *);
lane_op!(Div, div, DivAssign, div_assign, /);

impl<const W: usize> Neg for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl<const W: usize> num_traits::Zero for Lanes<W> {
    #[inline(always)]
    fn zero() -> Self {
        Self::splat(0.0)
    }
    #[inline(always)]
    fn is_zero(&self) -> bool {
        self.0.iter().all(|&a| a == 0.0)
    }
}

impl<const W: usize> num_traits::One for Lanes<W> {
    #[inline(always)]
    fn one() -> Self {
        Self::splat(1.0)
    }
}

impl<const W: usize> Sum for Lanes<W> {
    #[inline]
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::splat(0.0), |a, b| a + b)
    }
}

impl<const W: usize> Real for Lanes<W> {
    const LANES: usize = W;

    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        Self::splat(x)
    }
    /// Lane 0 (messages only: branches use [`Real::lane`] on every lane).
    #[inline(always)]
    fn re(self) -> f64 {
        self.0[0]
    }
    #[inline(always)]
    fn lane(self, k: usize) -> f64 {
        self.0[k]
    }
    #[inline(always)]
    fn select(mask: u64, a: Self, b: Self) -> Self {
        let mut out = b.0;
        for (k, (o, x)) in out.iter_mut().zip(a.0).enumerate() {
            if mask >> k & 1 != 0 {
                *o = x;
            }
        }
        Lanes(out)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (mut s, mut c) = ([0.0; W], [0.0; W]);
        for k in 0..W {
            (s[k], c[k]) = libm::sincos(self.0[k]);
        }
        (Lanes(s), Lanes(c))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        self.zip(x, f64::atan2)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        self.0.iter().fold(true, |ok, v| ok & (v.abs() <= f64::MAX))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lane_mask;

    type L = Lanes<4>;

    /// Every operation equals the `f64` operation on each lane, bit for bit.
    #[test]
    fn lanes_compute_what_f64_computes() {
        let a = L::new_from(&[0.3, -1.7, 2.5e3, 1e-300]);
        let b = L::new_from(&[-0.9, 4.25, 1e-3, 7.0]);
        let checks: [(L, fn(f64, f64) -> f64); 8] = [
            (a + b, |x, y| x + y),
            (a - b, |x, y| x - y),
            (a * b, |x, y| x * y),
            (a / b, |x, y| x / y),
            (-a, |x, _| -x),
            (a.abs().sqrt(), |x, _| x.abs().sqrt()),
            (a.atan2(b), f64::atan2),
            (a.sin_cos().0 * b.sin_cos().1, |x, y| {
                libm::sincos(x).0 * libm::sincos(y).1
            }),
        ];
        for (n, (got, f)) in checks.iter().enumerate() {
            for k in 0..4 {
                assert_eq!(
                    got.0[k].to_bits(),
                    f(a.0[k], b.0[k]).to_bits(),
                    "op {n} lane {k}"
                );
            }
        }
        let mut c = a;
        c += b;
        c *= b;
        c -= a;
        c /= b;
        for k in 0..4 {
            let want = ((a.0[k] + b.0[k]) * b.0[k] - a.0[k]) / b.0[k];
            assert_eq!(c.0[k].to_bits(), want.to_bits());
        }
    }

    #[test]
    fn branches_see_every_lane() {
        let x = L::new_from(&[0.5, 2.0, 0.1, 3.0]);
        assert_eq!(lane_mask(x, |v| v < 1.0), 0b0101);
        let s = L::select(0b0101, L::splat(1.0), L::splat(2.0));
        assert_eq!(s.0, [1.0, 2.0, 1.0, 2.0]);
        assert!(!L::new_from(&[1.0, f64::NAN, 0.0, 0.0]).is_finite());
        assert!(!L::new_from(&[1.0, 0.0, f64::INFINITY, 0.0]).is_finite());
        assert!(L::splat(1.0).is_finite());
        use num_traits::Zero;
        assert!(!L::new_from(&[0.0, 0.0, 0.0, 1e-300]).is_zero());
        assert_ne!(L::new_from(&[0.0, 0.0, 0.0, 1e-300]), L::zero());
        // A scalar is one lane.
        assert_eq!(lane_mask(0.5f64, |v| v < 1.0), 1);
        assert_eq!(f64::select(1, 1.0, 2.0), 1.0);
        assert_eq!(f64::select(0, 1.0, 2.0), 2.0);
    }

    impl L {
        fn new_from(x: &[f64; 4]) -> L {
            Lanes(*x)
        }
    }
}
