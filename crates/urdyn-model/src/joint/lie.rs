//! The coefficient functions of the SE(2)/SE(3) exponential and its Jacobians, accurate at
//! every angle: closed forms above 1 rad, their Taylor series below, where the
//! closed forms cancel catastrophically.
//!
//! Every function is even in `θ` and takes `θ²` (`t2`): the series never needs `θ` itself, so
//! a derivative type stays exact at `θ = 0` (where `d√(θ²)` is infinite), and the switch tests
//! the real part only.

use urdyn_spatial::Real;

/// Below this angle (rad) the series is used: with ten terms its truncation is below 1e-20
/// relative, while the closed forms of the higher coefficients lose up to `ε/θ⁴`.
const SMALL: f64 = 1.0;

/// `Σₖ (−1)ᵏ c(k) θ²ᵏ` for `k = 0..10`, `c(k)` the k-th coefficient.
fn series<S: Real>(t2: S, c: impl Fn(u32) -> f64) -> S {
    let (mut sum, mut power) = (S::zero(), S::one());
    for k in 0..10 {
        let term = power * S::from_f64(c(k));
        sum += if k % 2 == 0 { term } else { -term };
        power *= t2;
    }
    sum
}

fn factorial(n: u32) -> f64 {
    (1..=n).map(f64::from).product()
}

/// `series()` where `θ² = t2` is in the series' range, `closed()` elsewhere (tested on the
/// real part, lane by lane: a batch whose lanes disagree computes both and selects).
#[inline]
fn switch<S: Real>(t2: S, series: impl FnOnce() -> S, closed: impl FnOnce() -> S) -> S {
    urdyn_spatial::lane_switch(t2, |v| v < SMALL * SMALL, series, closed, S::select)
}

/// `sin θ / θ` of `θ² = t2`.
pub fn sinc<S: Real>(t2: S) -> S {
    switch(
        t2,
        || series(t2, |k| 1.0 / factorial(2 * k + 1)),
        || {
            let t = t2.sqrt();
            t.sin() / t
        },
    )
}

/// `cos θ` of `θ² = t2`.
pub fn cos_of_square<S: Real>(t2: S) -> S {
    switch(
        t2,
        || series(t2, |k| 1.0 / factorial(2 * k)),
        || t2.sqrt().cos(),
    )
}

/// `(1 − cos θ) / θ²` of `θ² = t2`.
pub fn cosc<S: Real>(t2: S) -> S {
    switch(
        t2,
        || series(t2, |k| 1.0 / factorial(2 * k + 2)),
        || (S::one() - t2.sqrt().cos()) / t2,
    )
}

/// `(θ − sin θ) / θ³` of `θ² = t2`.
pub fn sinc3<S: Real>(t2: S) -> S {
    switch(
        t2,
        || series(t2, |k| 1.0 / factorial(2 * k + 3)),
        || {
            let t = t2.sqrt();
            (t - t.sin()) / (t2 * t)
        },
    )
}

/// `(θ² + 2 cos θ − 2) / (2 θ⁴)` of `θ² = t2`.
pub fn coeff4<S: Real>(t2: S) -> S {
    switch(
        t2,
        || series(t2, |k| 1.0 / factorial(2 * k + 4)),
        || {
            let two = S::from_f64(2.0);
            (t2 + two * t2.sqrt().cos() - two) / (two * t2 * t2)
        },
    )
}

/// `(2θ − 3 sin θ + θ cos θ) / (2 θ⁵)` of `θ² = t2`.
pub fn coeff5<S: Real>(t2: S) -> S {
    switch(
        t2,
        || series(t2, |k| f64::from(k + 1) / factorial(2 * k + 5)),
        || {
            let t = t2.sqrt();
            let two = S::from_f64(2.0);
            (two * t - S::from_f64(3.0) * t.sin() + t * t.cos()) / (two * t2 * t2 * t)
        },
    )
}

#[cfg(test)]
mod tests {
    use urdyn_spatial::{Dual, Real};

    #[test]
    fn series_and_closed_forms_meet() {
        for (f, name) in [
            (super::sinc as fn(f64) -> f64, "sinc"),
            (super::cos_of_square, "cos"),
            (super::cosc, "cosc"),
            (super::sinc3, "sinc3"),
            (super::coeff4, "coeff4"),
            (super::coeff5, "coeff5"),
        ] {
            // Just below the switch the series, just above the closed form: they must agree.
            let (a, b) = (f(1.0 - 1e-12), f(1.0 + 1e-12));
            assert!((a - b).abs() < 1e-11 * a.abs(), "{name}: {a} vs {b}");
        }
    }

    /// Lanes on both sides of the switch get their own side: equal to the `f64` function
    /// lane by lane.
    #[test]
    fn lanes_that_disagree_take_their_own_side() {
        use urdyn_spatial::Lanes;
        let t2 = Lanes([0.04, 2.3, 0.9, 9.0]);
        for (f, g, name) in [
            (
                super::sinc as fn(Lanes<4>) -> Lanes<4>,
                super::sinc as fn(f64) -> f64,
                "sinc",
            ),
            (super::cosc, super::cosc, "cosc"),
            (super::coeff5, super::coeff5, "coeff5"),
        ] {
            let got = f(t2);
            for k in 0..4 {
                assert_eq!(got.0[k], g(t2.0[k]), "{name} lane {k}");
            }
        }
    }

    /// The derivative part through the series and through the closed form, against the
    /// derivative of the closed form at θ = 0.3 and 1.7, and finite at θ = 0 (where a
    /// function of `θ = √(θ²)` would give 0·∞).
    #[test]
    fn derivatives_are_exact_on_both_sides_of_the_switch() {
        type D = Dual<f64, 1>;
        // d/dθ sinc(θ) = (θ cos θ − sin θ)/θ².
        for t in [0.3f64, 1.7] {
            let x = D::variable(t, 0);
            let d = super::sinc(x * x).eps[0];
            let exact = (t * t.cos() - t.sin()) / (t * t);
            assert!((d - exact).abs() < 1e-14, "{t}: {d} vs {exact}");
        }
        let zero = super::sinc(D::variable(0.0, 0) * D::variable(0.0, 0));
        assert!(zero.is_finite() && zero.eps[0] == 0.0);
        // cos(θ) of θ² at θ² = 0 with dθ² = 1: d cos(√u)/du = −½ at u = 0.
        let c = super::cos_of_square(D::variable(0.0, 0));
        assert!((c.eps[0] + 0.5).abs() < 1e-15, "{}", c.eps[0]);
    }
}
