//! The number type every quantity of urdyn is computed in.
//!
//! [`Real`] is the one trait the spatial types, the joints, `Model`, `Data` and every
//! algorithm are generic over. It asks for what rigid-body algorithms use and nothing more:
//! field arithmetic (`+ − × ÷`, negation, the assigning forms, `Σ`), conversion from `f64`
//! (model constants, literals), `sin`/`cos`, `sqrt`, `atan2`, `abs`, and the **real part**
//! ([`Real::re`]) that value-dependent branches test (a pivot against its tolerance, a
//! series switch near zero, a finiteness check). Branching on the real part keeps every
//! derivative part exact: on each side of a branch the algorithm computes one analytic
//! expression, and a derivative type differentiates that expression.
//!
//! Implemented for `f64` (the default everywhere), `f32`, and [`Dual`](crate::Dual) (forward-mode
//! derivatives, nestable). A new number type (an interval, a SIMD lane, a tracing type for
//! code generation) implements the std operator traits, `num_traits::{Zero, One}` and this trait.

use std::fmt::Debug;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real number type the algorithms compute in (see the module documentation).
///
/// The supertraits are what `nalgebra` needs for `Vector3<S>`/`Matrix3<S>` arithmetic
/// (`Scalar = Clone + PartialEq + Debug + 'static`, `Zero`, `One`, the closed operators).
pub trait Real:
    nalgebra::Scalar
    + Copy
    + Debug
    + Send
    + Sync
    + num_traits::Zero
    + num_traits::One
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Sum
{
    /// How many independent numbers one value holds: 1 for every scalar, `W` for
    /// [`Lanes<W>`](crate::Lanes) (one state per lane).
    const LANES: usize = 1;
    /// The nearest value to `x` (model constants, literals).
    fn from_f64(x: f64) -> Self;
    /// The real part of lane `k < LANES` (`re()` for a scalar). A value-dependent branch
    /// tests every lane ([`lane_mask`], [`all_lanes`]).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn lane(self, k: usize) -> f64 {
        debug_assert!(k < Self::LANES);
        self.re()
    }
    /// Lane-wise choice: lane `k` of `a` where bit `k` of `mask` is set, of `b` elsewhere
    /// (for a scalar: `a` when bit 0 is set). How a series switch merges its two sides when
    /// lanes disagree.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn select(mask: u64, a: Self, b: Self) -> Self {
        if mask & 1 != 0 { a } else { b }
    }
    /// The real part as `f64` (the value itself for `f64` and `f32`): what value-dependent
    /// branches test. Never use it to compute a result.
    fn re(self) -> f64;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
    /// `√x` (`x ≥ 0`).
    fn sqrt(self) -> Self;
    /// The angle of `(x, self)`, `atan2(self, x)` ∈ (−π, π].
    fn atan2(self, x: Self) -> Self;
    /// `|x|`, with the derivative of `sign(re)·x`.
    fn abs(self) -> Self {
        if self.re() < 0.0 { -self } else { self }
    }
    /// Whether every part of the number is finite (real and derivative parts).
    fn is_finite(self) -> bool;
    /// Whether every entry of `x` [`is_finite`](Real::is_finite) (the input checks).
    #[inline]
    fn all_finite(x: &[Self]) -> bool {
        x.iter().fold(true, |ok, v| ok & v.is_finite())
    }
    /// Whether `self > factor · bound` on every lane (false for NaN): the pivot tests of the
    /// factorisations. A tracing type (code generation) records the test, so that the
    /// generated code checks it at run time.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn exceeds(self, bound: Self, factor: f64) -> bool {
        all_lanes(self, bound, |a, b| a > factor * b)
    }
    /// `sin x`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sin(self) -> Self {
        self.sin_cos().0
    }
    /// `cos x`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn cos(self) -> Self {
        self.sin_cos().1
    }
    /// `x²`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn squared(self) -> Self {
        self * self
    }
}

impl Real for f64 {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn from_f64(x: f64) -> Self {
        x
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn re(self) -> f64 {
        self
    }
    /// For `|x| ≤` [`VECTOR_TRIG_BOUND`](crate::VECTOR_TRIG_BOUND) the branch-free
    /// kernel the SIMD lanes use (so a batch computes what the scalar path computes, bit for
    /// bit; within half an ulp of 1 of `libm`'s result), beyond it (and for ±∞, NaN) the
    /// FreeBSD/musl kernel (`libm`), within 1 ulp.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sin_cos(self) -> (Self, Self) {
        if self.abs() <= crate::lanes::VECTOR_TRIG_BOUND {
            let (s, c) = crate::lanes::sin_cos_in_range([self]);
            (s[0], c[0])
        } else {
            libm::sincos(self)
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    /// Branch-free (`|x| ≤ MAX` is false exactly for ±∞ and NaN; LLVM vectorizes the fold).
    #[inline]
    fn all_finite(x: &[Self]) -> bool {
        x.iter().fold(true, |ok, v| ok & (v.abs() <= f64::MAX))
    }
}

impl Real for f32 {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn re(self) -> f64 {
        self as f64
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sin_cos(self) -> (Self, Self) {
        libm::sincosf(self)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn atan2(self, x: Self) -> Self {
        f32::atan2(self, x)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn abs(self) -> Self {
        f32::abs(self)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
}

/// The lanes of `x` whose real part satisfies `pred`, as a bit mask (bit `k` for lane `k`;
/// `1` or `0` for a scalar).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn lane_mask<S: Real>(x: S, pred: impl Fn(f64) -> bool) -> u64 {
    crate::lanes::fold_lanes(S::LANES, 0, |m, k| m | (u64::from(pred(x.lane(k))) << k))
}

/// Whether `pred(a, b)` holds on the real parts of every lane of `a` and `b` (a pivot test:
/// a block passes only when every state in it does).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn all_lanes<S: Real>(a: S, b: S, pred: impl Fn(f64, f64) -> bool) -> bool {
    crate::lanes::fold_lanes(S::LANES, true, |ok, k| ok & pred(a.lane(k), b.lane(k)))
}

/// `if pred(x) { a() } else { b() }` lane by lane: one side computed when every lane agrees
/// (always, for a scalar), both and [`Real::select`]ed when they do not.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn lane_switch<S: Real, T>(
    x: S,
    pred: impl Fn(f64) -> bool,
    a: impl FnOnce() -> T,
    b: impl FnOnce() -> T,
    select: impl FnOnce(u64, T, T) -> T,
) -> T {
    let mask = lane_mask(x, pred);
    let all = if S::LANES >= 64 {
        u64::MAX
    } else {
        (1u64 << S::LANES) - 1
    };
    if mask == all {
        select(mask, a(), b())
    } else if mask == 0 {
        b()
    } else {
        select(mask, a(), b())
    }
}

/// `v` with every entry converted by [`Real::from_f64`] (a model constant into the scalar).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn cast_vector3<S: Real>(v: &nalgebra::Vector3<f64>) -> nalgebra::Vector3<S> {
    nalgebra::Vector3::new(S::from_f64(v.x), S::from_f64(v.y), S::from_f64(v.z))
}

/// The real parts of a slice, as `f64` (for checks and error messages).
pub fn real_parts<S: Real>(x: &[S]) -> Vec<f64> {
    x.iter().map(|v| v.re()).collect()
}
