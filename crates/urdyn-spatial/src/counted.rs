//! `Counted`: an `f64` that counts the floating-point operations done on it, for the
//! physical view of the benchmarks (flops per call, the fraction of a machine's peak).
//!
//! Every `+ − × ÷` (and their assigning forms, and each addition of a `Σ`) counts one flop
//! of its kind, `√` one square root, `sin_cos` one sine–cosine pair, `atan2` one arctangent;
//! negation and `abs` (sign flips) and comparisons count nothing. The counters are per
//! thread: [`Counted::reset`], run an algorithm on a `Model<Counted>`, read
//! [`Counted::counts`]. The values are those of the `f64` code, bit for bit, and so are the
//! branches, so the count is that of the `f64` path on the same state (exact-zero skips
//! included: count at a generic state).

use crate::Real;
use std::cell::Cell;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// An `f64` whose operations are counted (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Counted(pub f64);

/// Operations counted since the last [`Counted::reset`] on this thread.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// Additions and subtractions.
    pub add: u64,
    /// Multiplications.
    pub mul: u64,
    /// Divisions.
    pub div: u64,
    /// Square roots.
    pub sqrt: u64,
    /// Sine–cosine pairs (`sin` or `cos` alone counts one pair).
    pub sin_cos: u64,
    /// Arctangents (`atan2`).
    pub atan2: u64,
}

impl OpCounts {
    /// Additions, multiplications, divisions and square roots: the flops of the arithmetic
    /// (the transcendental calls are counted apart).
    pub fn flops(&self) -> u64 {
        self.add + self.mul + self.div + self.sqrt
    }
}

thread_local! {
    static COUNTS: Cell<OpCounts> = const { Cell::new(OpCounts {
        add: 0, mul: 0, div: 0, sqrt: 0, sin_cos: 0, atan2: 0,
    }) };
}

#[inline]
fn count(f: impl FnOnce(&mut OpCounts)) {
    COUNTS.with(|c| {
        let mut v = c.get();
        f(&mut v);
        c.set(v);
    });
}

impl Counted {
    /// Sets this thread's counters to zero.
    pub fn reset() {
        COUNTS.with(|c| c.set(OpCounts::default()));
    }
    /// This thread's counters.
    pub fn counts() -> OpCounts {
        COUNTS.with(|c| c.get())
    }
}

macro_rules! counted_op {
    ($tr:ident, $f:ident, $atr:ident, $af:ident, $op:tt, $field:ident) => {
        impl $tr for Counted {
            type Output = Self;
            #[inline]
            fn $f(self, o: Self) -> Self {
                count(|c| c.$field = c.$field.wrapping_add(1));
                Counted(self.0 $op o.0)
            }
        }
        impl $atr for Counted {
            #[inline]
            fn $af(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}
counted_op!(Add, add, AddAssign, add_assign, +, add);
counted_op!(Sub, sub, SubAssign, sub_assign, -, add);
counted_op!(Mul, mul, MulAssign, mul_assign, *, mul);
counted_op!(Div, div, DivAssign, div_assign, /, div);

impl Neg for Counted {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Counted(-self.0)
    }
}

impl num_traits::Zero for Counted {
    fn zero() -> Self {
        Counted(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}

impl num_traits::One for Counted {
    fn one() -> Self {
        Counted(1.0)
    }
}

impl Sum for Counted {
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Counted(0.0), |a, b| a + b)
    }
}

impl Real for Counted {
    fn from_f64(x: f64) -> Self {
        Counted(x)
    }
    fn re(self) -> f64 {
        self.0
    }
    fn sin_cos(self) -> (Self, Self) {
        count(|c| c.sin_cos += 1);
        let (s, c) = <f64 as Real>::sin_cos(self.0);
        (Counted(s), Counted(c))
    }
    fn sqrt(self) -> Self {
        count(|c| c.sqrt += 1);
        Counted(self.0.sqrt())
    }
    fn atan2(self, x: Self) -> Self {
        count(|c| c.atan2 += 1);
        Counted(Real::atan2(self.0, x.0))
    }
    fn abs(self) -> Self {
        Counted(self.0.abs())
    }
    fn is_finite(self) -> bool {
        self.0.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Counts of a hand-counted expression; values as `f64`.
    #[test]
    fn counts_what_it_computes() {
        Counted::reset();
        let (a, b) = (Counted(1.5), Counted(-0.25));
        let mut x = a * b + a / b - (-a);
        x += [a, b, a].into_iter().sum::<Counted>();
        let (s, _) = x.sin_cos();
        let r = s.abs().sqrt();
        assert_eq!(
            x.0,
            1.5 * -0.25 + 1.5 / -0.25 + 1.5 + (0.0 + 1.5 - 0.25 + 1.5)
        );
        assert_eq!(r.0, Real::sin_cos(x.0).0.abs().sqrt());
        let c = Counted::counts();
        // 2 (+, −) + 1 (+=) + 3 (Σ from 0) adds, 1 mul, 1 div, 1 sqrt.
        assert_eq!(
            c,
            OpCounts {
                add: 6,
                mul: 1,
                div: 1,
                sqrt: 1,
                sin_cos: 1,
                atan2: 0
            }
        );
        assert_eq!(c.flops(), 9);
        Counted::reset();
        assert_eq!(Counted::counts(), OpCounts::default());
    }
}
