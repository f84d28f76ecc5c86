//! The coefficient functions of the SE(2)/SE(3) exponential and its Jacobians, accurate at
//! every angle: closed forms above 1 rad, their Taylor series below, where the
//! closed forms cancel catastrophically.

/// Below this angle (rad) the series is used: with ten terms its truncation is below 1e-20
/// relative, while the closed forms of the higher coefficients lose up to `ε/θ⁴`.
const SMALL: f64 = 1.0;

/// `Σₖ (−1)ᵏ c(k) θ²ᵏ` for `k = 0..10`, `c(k)` the k-th coefficient.
fn series(t: f64, c: impl Fn(u32) -> f64) -> f64 {
    let t2 = t * t;
    let (mut sum, mut power) = (0.0, 1.0);
    for k in 0..10 {
        let term = c(k) * power;
        sum += if k % 2 == 0 { term } else { -term };
        power *= t2;
    }
    sum
}

fn factorial(n: u32) -> f64 {
    (1..=n).map(f64::from).product()
}

/// `sin θ / θ`.
pub fn sinc(t: f64) -> f64 {
    if t.abs() < SMALL {
        series(t, |k| 1.0 / factorial(2 * k + 1))
    } else {
        t.sin() / t
    }
}

/// `(1 − cos θ) / θ²`.
pub fn cosc(t: f64) -> f64 {
    if t.abs() < SMALL {
        series(t, |k| 1.0 / factorial(2 * k + 2))
    } else {
        (1.0 - t.cos()) / (t * t)
    }
}

/// `(θ − sin θ) / θ³`.
pub fn sinc3(t: f64) -> f64 {
    if t.abs() < SMALL {
        series(t, |k| 1.0 / factorial(2 * k + 3))
    } else {
        (t - t.sin()) / (t * t * t)
    }
}

/// `(θ² + 2 cos θ − 2) / (2 θ⁴)`.
pub fn coeff4(t: f64) -> f64 {
    if t.abs() < SMALL {
        series(t, |k| 1.0 / factorial(2 * k + 4))
    } else {
        (t * t + 2.0 * t.cos() - 2.0) / (2.0 * t.powi(4))
    }
}

/// `(2θ − 3 sin θ + θ cos θ) / (2 θ⁵)`.
pub fn coeff5(t: f64) -> f64 {
    if t.abs() < SMALL {
        series(t, |k| f64::from(k + 1) / factorial(2 * k + 5))
    } else {
        (2.0 * t - 3.0 * t.sin() + t * t.cos()) / (2.0 * t.powi(5))
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn series_and_closed_forms_meet() {
        for (f, name) in [
            (super::sinc as fn(f64) -> f64, "sinc"),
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
}
