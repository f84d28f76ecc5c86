//! `Lanes<W>`: `W` independent `f64` numbers computed in lock step, the number type of the
//! batch algorithms (one state per lane).
//!
//! Every operation is lane-wise on a `[f64; W]`, written out lane by lane (`each_lane`), which
//! LLVM turns into vector instructions of whatever width the enclosing function is compiled for: SSE2
//! (two lanes per instruction) in a generic x86-64 build, AVX2 (four) or AVX-512 (eight)
//! inside a function compiled with those features (the batch driver in
//! `urdyn_algorithms::batch` selects one at run time). The results of each lane are those of
//! the `f64` code bit for bit: the same IEEE operations in the same order, no fused
//! multiply-add, no reassociation. `sin`/`cos` take a branch-free kernel written as lane
//! operations (all lanes in one go) when every lane is at most [`VECTOR_TRIG_BOUND`] in magnitude,
//! the kernel `f64` itself uses there, and `libm` lane by lane otherwise, as `f64` does.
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

/// Largest `|x|` for which `Lanes`' [`Real::sin_cos`] takes the vector kernel
/// (`sin_cos_in_range`): its three-part reduction by π/2 keeps the error within half an ulp
/// of 1 up to here (tested against `libm`), and loses it past about 10⁷.
pub const VECTOR_TRIG_BOUND: f64 = 1e5;

/// The constants of the sine/cosine kernel (`Real::sin_cos` of `f64` for `|x| ≤`
/// [`VECTOR_TRIG_BOUND`], and of the lanes): for code generators that write the kernel out, so
/// that generated code computes what the `f64` path computes, bit for bit.
#[derive(Clone, Copy, Debug)]
pub struct SinCosKernel {
    /// Cephes' sine polynomial in `r²`, highest degree first.
    pub sin: [f64; 6],
    /// Cephes' cosine polynomial in `r²`, highest degree first.
    pub cos: [f64; 6],
    /// π/2 in three parts (the first two with short mantissas: Cody–Waite).
    pub pio2: [f64; 3],
    /// 1.5 · 2⁵²: adding and subtracting it rounds to an integer.
    pub round: f64,
}

/// The kernel's constants (see [`SinCosKernel`]).
pub const SIN_COS_KERNEL: SinCosKernel = SinCosKernel {
    sin: [
        1.5896230157654656e-10,
        -2.5050747762857807e-08,
        2.7557313621385722e-06,
        -0.0001984126982958954,
        0.008333333333322118,
        -0.1666666666666663,
    ],
    cos: [
        -1.1358536521387682e-11,
        2.087570084197473e-09,
        -2.755731417929674e-07,
        2.4801587288851704e-05,
        -0.0013888888888873056,
        0.041666666666666595,
    ],
    pio2: [
        0.7853981554508209 * 2.0,
        7.946627356147928e-09 * 2.0,
        3.061616997868383e-17 * 2.0,
    ],
    round: 6_755_399_441_055_744.0,
};

/// `body` for `k = 0, 1, …, n − 1`, written out (each `k` a constant) for `n ≤ 8`, a loop past
/// that (`n` a lane count, a constant once inlined): the one place [`each_lane`] and
/// [`fold_lanes`] spell the lanes out.
macro_rules! for_each_lane {
    ($n:expr, |$k:ident| $body:expr) => {
        if $n <= 8 {
            for_each_lane!(@written $n, $k, $body, 0 1 2 3 4 5 6 7);
        } else {
            for $k in 0..$n {
                $body;
            }
        }
    };
    (@written $n:expr, $k:ident, $body:expr, $($lane:literal)*) => {$(
        if $lane < $n {
            let $k: usize = $lane;
            $body;
        }
    )*};
}

/// `[f(0), f(1), …, f(W − 1)]`, written out lane by lane for `W ≤ 8` (every width the batch
/// engine uses) rather than as a loop. A batch kernel inlines thousands of lane operations; as
/// loops, each was one more loop for LLVM's loop passes to rotate and fully unroll, and those
/// passes, run per loop over functions of that size, took 430 of the 750 s the release build
/// of urdyn-algorithms spent in LLVM (benches/build_timings.md). The straight-line form is what
/// full unrolling made of the loop, so the machine code is the same. Wider lanes loop.
#[cfg_attr(not(debug_assertions), inline(always))]
fn each_lane<const W: usize>(f: impl Fn(usize) -> f64) -> [f64; W] {
    // Zero bits: a memset, where `[x; W]` of another `x` is a loop.
    let mut out = [0.0; W];
    for_each_lane!(W, |k| out[k] = f(k));
    out
}

/// `f(0) & f(1) & … & f(W − 1)` (every lane evaluated, no early exit), written out like
/// [`each_lane`].
#[cfg_attr(not(debug_assertions), inline(always))]
fn every_lane<const W: usize>(f: impl Fn(usize) -> bool) -> bool {
    fold_lanes(W, true, |all, k| all & f(k))
}

/// `f(… f(f(init, 0), 1) …, n − 1)`, written out like [`each_lane`] for `n ≤ 8` (`n` is a
/// lane count, a constant once inlined).
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn fold_lanes<T>(n: usize, init: T, f: impl Fn(T, usize) -> T) -> T {
    let mut acc = init;
    for_each_lane!(n, |k| acc = f(acc, k));
    acc
}

/// `c₀ x⁵ + c₁ x⁴ + … + c₅` of every lane by Horner's rule, written out (with a closure per
/// step, one was left outlined in the `f64` path: 3 % more instructions in `jacobian`).
#[cfg_attr(not(debug_assertions), inline(always))]
fn horner<const W: usize>(c: &[f64; 6], x: &[f64; W]) -> [f64; W] {
    let p: [f64; W] = each_lane(|k| c[0] * x[k] + c[1]);
    let p: [f64; W] = each_lane(|k| p[k] * x[k] + c[2]);
    let p: [f64; W] = each_lane(|k| p[k] * x[k] + c[3]);
    let p: [f64; W] = each_lane(|k| p[k] * x[k] + c[4]);
    each_lane(|k| p[k] * x[k] + c[5])
}

/// Sine and cosine of every lane, `|x| ≤` [`VECTOR_TRIG_BOUND`]: the textbook vector kernel
/// (the one of Cephes, SLEEF, Agner Fog's VCL and `wide`), written here lane-wise so it
/// compiles to the instruction set of the batch kernel that inlines it — `wide` picks its
/// instruction set when it is compiled, which in a generic x86-64 build is SSE2. `q` =
/// nearest integer to `|x|·2/π` (rounded by adding and subtracting 1.5·2⁵²), `r = |x| − q·π/2`
/// in three parts (Cody–Waite: each product `q·Pₖ` exact for `q < 2²⁶`), then Cephes'
/// degree-13 sine and degree-14 cosine polynomials on `|r| ≤ π/4`, swapped and signed by the
/// quadrant `q mod 4` and the sign of `x`. No branches, no fused multiply-adds. Each step is
/// one lane-wise operation ([`each_lane`]), the way the vector instructions compute it.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn sin_cos_in_range<const W: usize>(x: [f64; W]) -> ([f64; W], [f64; W]) {
    const SIN: [f64; 6] = SIN_COS_KERNEL.sin;
    const COS: [f64; 6] = SIN_COS_KERNEL.cos;
    const P1: f64 = SIN_COS_KERNEL.pio2[0];
    const P2: f64 = SIN_COS_KERNEL.pio2[1];
    const P3: f64 = SIN_COS_KERNEL.pio2[2];
    const ROUND: f64 = SIN_COS_KERNEL.round;
    let a: [f64; W] = each_lane(|k| x[k].abs());
    let shifted: [f64; W] = each_lane(|k| a[k] * std::f64::consts::FRAC_2_PI + ROUND);
    let q: [f64; W] = each_lane(|k| shifted[k] - ROUND);
    let r: [f64; W] = each_lane(|k| ((a[k] - q[k] * P1) - q[k] * P2) - q[k] * P3);
    let r2: [f64; W] = each_lane(|k| r[k] * r[k]);
    let (ps, pc) = (horner(&SIN, &r2), horner(&COS, &r2));
    let s: [f64; W] = each_lane(|k| r[k] + r[k] * r2[k] * ps[k]);
    let c: [f64; W] = each_lane(|k| (1.0 - 0.5 * r2[k]) + r2[k] * r2[k] * pc[k]);
    // The integer q is in the low mantissa bits of `shifted`.
    let sin = each_lane(|k| {
        let quadrant = shifted[k].to_bits();
        let v = if quadrant & 1 != 0 { c[k] } else { s[k] };
        let sign = ((quadrant & 2) << 62) ^ (x[k].to_bits() & (1 << 63));
        f64::from_bits(v.to_bits() ^ sign)
    });
    let cos = each_lane(|k| {
        let quadrant = shifted[k].to_bits();
        let v = if quadrant & 1 != 0 { s[k] } else { c[k] };
        let sign = ((quadrant + 1) & 2) << 62;
        f64::from_bits(v.to_bits() ^ sign)
    });
    (sin, cos)
}

/// `W` `f64` lanes (see the module documentation). `W` is at most 64 (the width of a
/// [`Real::select`] mask).
#[derive(Clone, Copy, Debug)]
#[repr(transparent)]
pub struct Lanes<const W: usize>(pub [f64; W]);

/// Every lane equal (see the module documentation).
impl<const W: usize> PartialEq for Lanes<W> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn eq(&self, o: &Self) -> bool {
        every_lane::<W>(|k| self.0[k] == o.0[k])
    }
}

impl<const W: usize> Lanes<W> {
    /// Every lane `x`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn splat(x: f64) -> Self {
        Lanes(each_lane(|_| x))
    }

    /// `libm::sincos` of each lane: what `f64` computes, bit for bit.
    #[inline(never)]
    pub fn sin_cos_lane_by_lane(self) -> (Self, Self) {
        let (mut s, mut c) = ([0.0; W], [0.0; W]);
        for k in 0..W {
            (s[k], c[k]) = libm::sincos(self.0[k]);
        }
        (Lanes(s), Lanes(c))
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Lanes(each_lane(|k| f(self.0[k])))
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Lanes(each_lane(|k| f(self.0[k], o.0[k])))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $atr:ident, $af:ident, $op:tt) => {
        impl<const W: usize> $tr for Lanes<W> {
            type Output = Self;
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn $f(self, o: Self) -> Self {
                self.zip(o, |a, b| a $op b)
            }
        }
        impl<const W: usize> $atr for Lanes<W> {
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn $af(&mut self, o: Self) {
                *self = self.zip(o, |a, b| a $op b);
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
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl<const W: usize> num_traits::Zero for Lanes<W> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn zero() -> Self {
        Self::splat(0.0)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn is_zero(&self) -> bool {
        every_lane::<W>(|k| self.0[k] == 0.0)
    }
}

impl<const W: usize> num_traits::One for Lanes<W> {
    #[cfg_attr(not(debug_assertions), inline(always))]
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

    #[cfg_attr(not(debug_assertions), inline(always))]
    fn from_f64(x: f64) -> Self {
        Self::splat(x)
    }
    /// Lane 0 (messages only: branches use [`Real::lane`] on every lane).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn re(self) -> f64 {
        self.0[0]
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn lane(self, k: usize) -> f64 {
        self.0[k]
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn select(mask: u64, a: Self, b: Self) -> Self {
        Lanes(each_lane(
            |k| if mask >> k & 1 != 0 { a.0[k] } else { b.0[k] },
        ))
    }
    /// Every lane at once (see [`VECTOR_TRIG_BOUND`]) when every lane is at most the bound in
    /// magnitude, else `libm` lane by lane (large, infinite and NaN arguments get `libm`'s
    /// result exactly).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sin_cos(self) -> (Self, Self) {
        let in_range = every_lane::<W>(|k| self.0[k].abs() <= VECTOR_TRIG_BOUND);
        if in_range {
            let (s, c) = sin_cos_in_range(self.0);
            (Lanes(s), Lanes(c))
        } else {
            self.sin_cos_lane_by_lane()
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        self.zip(x, f64::atan2)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn is_finite(self) -> bool {
        every_lane::<W>(|k| self.0[k].abs() <= f64::MAX)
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
        let checks: [(L, fn(f64, f64) -> f64); 7] = [
            (a + b, |x, y| x + y),
            (a - b, |x, y| x - y),
            (a * b, |x, y| x * y),
            (a / b, |x, y| x / y),
            (-a, |x, _| -x),
            (a.abs().sqrt(), |x, _| x.abs().sqrt()),
            (a.atan2(b), f64::atan2),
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

    /// The written-out lanes (`each_lane`, `fold_lanes`: widths up to 8) and the loop past 8
    /// give every lane the `f64` result, on every width from 1 to 17: no lane skipped or
    /// computed twice (a lane left at its initial zero, or one lane's result in another, fails).
    #[test]
    fn every_width_computes_every_lane() {
        fn check<const W: usize>() {
            let a: [f64; W] = std::array::from_fn(|k| 1.5 + k as f64 * 0.25);
            let b: [f64; W] = std::array::from_fn(|k| -0.75 - k as f64 * 0.5);
            let (la, lb) = (Lanes(a), Lanes(b));
            let want =
                |f: fn(f64, f64) -> f64| -> [f64; W] { std::array::from_fn(|k| f(a[k], b[k])) };
            assert_eq!((la + lb).0, want(|x, y| x + y), "W = {W}");
            assert_eq!((la * lb).0, want(|x, y| x * y), "W = {W}");
            assert_eq!((-la).0, want(|x, _| -x), "W = {W}");
            assert_eq!(Lanes::<W>::splat(2.5).0, [2.5; W], "W = {W}");
            let mut c = la;
            c -= lb;
            assert_eq!(c.0, want(|x, y| x - y), "W = {W}");
            // Lane k of the mask picks a, the others b.
            for k in 0..W {
                let s = Lanes::select(1 << k, la, lb);
                for j in 0..W {
                    assert_eq!(
                        s.0[j],
                        if j == k { a[j] } else { b[j] },
                        "W = {W}, lane {k}"
                    );
                }
                let mut one = [1.0; W];
                one[k] = f64::NAN;
                assert!(!Lanes(one).is_finite(), "W = {W}, NaN in lane {k}");
                let mut zero = [0.0; W];
                zero[k] = 1e-300;
                assert!(
                    !num_traits::Zero::is_zero(&Lanes(zero)),
                    "W = {W}, lane {k}"
                );
                assert_ne!(Lanes(zero), Lanes([0.0; W]), "W = {W}, lane {k}");
                assert_eq!(lane_mask(Lanes(zero), |v| v != 0.0), 1 << k, "W = {W}");
            }
            assert!(la.is_finite() && la == Lanes(a));
        }
        check::<1>();
        check::<2>();
        check::<3>();
        check::<4>();
        check::<5>();
        check::<7>();
        check::<8>();
        check::<9>();
        check::<16>();
        check::<17>();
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

    /// Sine and cosine on every width: what `f64` computes, bit for bit, and against `libm`
    /// within half an ulp of 1 (absolute, the outputs multiply lengths) up to the bound, on random arguments at
    /// several scales and at the multiples of π/4 where the reduction changes quadrant; a
    /// lane past the bound, infinite or NaN sends the whole block to `libm`, bit for bit.
    #[test]
    fn sine_and_cosine_match_libm_on_every_width() {
        fn check<const W: usize>(x: [f64; W], exact: bool) {
            let (s, c) = Lanes(x).sin_cos();
            for k in 0..W {
                // Bit for bit what the scalar path computes.
                let (fs, fc) = <f64 as Real>::sin_cos(x[k]);
                assert_eq!(s.0[k].to_bits(), fs.to_bits(), "sin({:e}) vs f64", x[k]);
                assert_eq!(c.0[k].to_bits(), fc.to_bits(), "cos({:e}) vs f64", x[k]);
                let (ws, wc) = libm::sincos(x[k]);
                if exact {
                    assert_eq!(s.0[k].to_bits(), ws.to_bits(), "sin({:e})", x[k]);
                    assert_eq!(c.0[k].to_bits(), wc.to_bits(), "cos({:e})", x[k]);
                } else {
                    let err = (s.0[k] - ws).abs().max((c.0[k] - wc).abs());
                    assert!(err <= 0.5 * f64::EPSILON, "x = {:e}: {err:e}", x[k]);
                    // Relative accuracy of small sines (x + x³p: no cancellation).
                    assert!((s.0[k] - ws).abs() <= f64::EPSILON * ws.abs().max(1e-300));
                }
            }
        }
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = |scale: f64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            ((seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * scale
        };
        for scale in [1e-8, 1.0, 4.0, 100.0, VECTOR_TRIG_BOUND] {
            for _ in 0..20_000 {
                check([next(scale), next(scale), next(scale), next(scale)], false);
                check([next(scale), next(scale)], false);
                let x8: [f64; 8] = std::array::from_fn(|_| next(scale));
                check(x8, false);
            }
        }
        for k in -64..=64 {
            let q = k as f64 * std::f64::consts::FRAC_PI_4;
            check([q, q.next_up(), q.next_down(), -q], false);
        }
        check([0.0, -0.0, 1e-310, -1e-310], false);
        let big = VECTOR_TRIG_BOUND.next_up();
        check([0.5, big, -0.25, 1.0], true);
        check([0.5, 1e300, f64::INFINITY, f64::NAN], true);
        check([f64::NAN, 0.5], true);
        // Odd widths take libm.
        check([0.5, 1.5, 2.5], true);
    }

    impl L {
        fn new_from(x: &[f64; 4]) -> L {
            Lanes(*x)
        }
    }
}
