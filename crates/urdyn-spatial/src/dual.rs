//! Forward-mode dual numbers: a value and its derivatives along `N` directions at once.

use crate::Real;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// `x + Σₖ εₖ ẋₖ` with `εᵢεⱼ = 0`: the value `re` of a quantity and its derivatives `eps[k]`
/// along `N` input directions, propagated exactly (to rounding) through every operation.
///
/// Run any algorithm on `Model<Dual<f64, N>>` (from [`cast`](https://docs.rs/urdyn-model)) with
/// the inputs seeded by [`Dual::variable`] and read the derivatives of its outputs off `eps`.
/// `T` may itself be a `Dual` (`Dual<Dual<f64, N>, M>` gives second derivatives).
///
/// Comparisons the algorithms make look at the real part only ([`Real::re`]): each branch is
/// one analytic expression, differentiated exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<T: Real, const N: usize> {
    /// The value.
    pub re: T,
    /// The derivatives along the `N` directions.
    pub eps: [T; N],
}

impl<T: Real, const N: usize> Dual<T, N> {
    /// A constant (all derivatives zero).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn constant(re: T) -> Self {
        Self {
            re,
            eps: [T::zero(); N],
        }
    }
    /// The input `re` varied along direction `k` (derivative 1 there, 0 elsewhere).
    #[inline]
    pub fn variable(re: T, k: usize) -> Self {
        let mut d = Self::constant(re);
        d.eps[k] = T::one();
        d
    }
    /// A value with the given derivatives.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn new(re: T, eps: [T; N]) -> Self {
        Self { re, eps }
    }
    /// `f(re) + f′(re) · ε` for a function with value `f` and derivative `df` at `re`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn chain(self, f: T, df: T) -> Self {
        let mut eps = self.eps;
        for e in &mut eps {
            *e *= df;
        }
        Self { re: f, eps }
    }
}

impl<T: Real, const N: usize> Default for Dual<T, N> {
    fn default() -> Self {
        Self::constant(T::zero())
    }
}

impl<T: Real, const N: usize> num_traits::Zero for Dual<T, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn zero() -> Self {
        Self::constant(T::zero())
    }
    fn is_zero(&self) -> bool {
        self.re.is_zero() && self.eps.iter().all(|e| e.is_zero())
    }
}

impl<T: Real, const N: usize> num_traits::One for Dual<T, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn one() -> Self {
        Self::constant(T::one())
    }
}

impl<T: Real, const N: usize> Add for Dual<T, N> {
    type Output = Self;
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn add(mut self, o: Self) -> Self {
        self += o;
        self
    }
}
impl<T: Real, const N: usize> AddAssign for Dual<T, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn add_assign(&mut self, o: Self) {
        self.re += o.re;
        for (a, b) in self.eps.iter_mut().zip(o.eps) {
            *a += b;
        }
    }
}
impl<T: Real, const N: usize> Sub for Dual<T, N> {
    type Output = Self;
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sub(mut self, o: Self) -> Self {
        self -= o;
        self
    }
}
impl<T: Real, const N: usize> SubAssign for Dual<T, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sub_assign(&mut self, o: Self) {
        self.re -= o.re;
        for (a, b) in self.eps.iter_mut().zip(o.eps) {
            *a -= b;
        }
    }
}
impl<T: Real, const N: usize> Neg for Dual<T, N> {
    type Output = Self;
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn neg(mut self) -> Self {
        self.re = -self.re;
        for e in &mut self.eps {
            *e = -*e;
        }
        self
    }
}
impl<T: Real, const N: usize> Mul for Dual<T, N> {
    type Output = Self;
    /// `(a + ȧε)(b + ḃε) = ab + (ȧb + aḃ)ε`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn mul(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, d) in eps.iter_mut().zip(o.eps) {
            *e = *e * o.re + self.re * d;
        }
        Self {
            re: self.re * o.re,
            eps,
        }
    }
}
impl<T: Real, const N: usize> MulAssign for Dual<T, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}
impl<T: Real, const N: usize> Div for Dual<T, N> {
    type Output = Self;
    /// `(a + ȧε)/(b + ḃε) = a/b + (ȧ − (a/b) ḃ)/b ε`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn div(self, o: Self) -> Self {
        let inv = T::one() / o.re;
        let re = self.re * inv;
        let mut eps = self.eps;
        for (e, d) in eps.iter_mut().zip(o.eps) {
            *e = (*e - re * d) * inv;
        }
        Self { re, eps }
    }
}
impl<T: Real, const N: usize> DivAssign for Dual<T, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn div_assign(&mut self, o: Self) {
        *self = *self / o;
    }
}
impl<T: Real, const N: usize> Sum for Dual<T, N> {
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::constant(T::zero()), |a, b| a + b)
    }
}

impl<T: Real, const N: usize> Real for Dual<T, N> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn from_f64(x: f64) -> Self {
        Self::constant(T::from_f64(x))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn re(self) -> f64 {
        self.re.re()
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, T::one() / (r + r))
    }
    /// `d atan2(y, x) = (x dy − y dx) / (x² + y²)`.
    #[inline]
    fn atan2(self, x: Self) -> Self {
        let y = self;
        let den = T::one() / (x.re * x.re + y.re * y.re);
        let mut eps = y.eps;
        for (e, dx) in eps.iter_mut().zip(x.eps) {
            *e = (x.re * *e - y.re * dx) * den;
        }
        Self {
            re: y.re.atan2(x.re),
            eps,
        }
    }
    fn is_finite(self) -> bool {
        self.re.is_finite() && self.eps.iter().all(|e| e.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type D = Dual<f64, 2>;

    /// Each elementary rule against a central difference of the `f64` function.
    #[test]
    fn rules_match_finite_differences() {
        let (x0, y0) = (0.7, -1.3);
        let f = |x: D, y: D| -> D {
            let (s, c) = (x * y).sin_cos();
            (s + c * x) / (y * y + D::from_f64(2.0)).sqrt() - y.atan2(x) + (-x).abs()
        };
        let g = |x: f64, y: f64| -> f64 {
            let (s, c) = (x * y).sin_cos();
            (s + c * x) / (y * y + 2.0).sqrt() - y.atan2(x) + x.abs()
        };
        let r = f(D::variable(x0, 0), D::variable(y0, 1));
        let h = 1e-6;
        let dx = (g(x0 + h, y0) - g(x0 - h, y0)) / (2.0 * h);
        let dy = (g(x0, y0 + h) - g(x0, y0 - h)) / (2.0 * h);
        assert!((r.re - g(x0, y0)).abs() < 1e-15);
        assert!((r.eps[0] - dx).abs() < 1e-8, "{} {dx}", r.eps[0]);
        assert!((r.eps[1] - dy).abs() < 1e-8, "{} {dy}", r.eps[1]);
    }

    /// Nested duals give the second derivative: d²/dx² (x³ sin x).
    #[test]
    fn nested_duals_give_second_derivatives() {
        type DD = Dual<Dual<f64, 1>, 1>;
        let x0 = 0.9;
        let x = DD::new(Dual::variable(x0, 0), [Dual::constant(1.0)]);
        let y = x * x * x * x.sin();
        let exact = 6.0 * x0 * x0f(x0) + 6.0 * x0 * x0 * x0.cos() - x0.powi(3) * x0.sin();
        fn x0f(x: f64) -> f64 {
            x.sin()
        }
        assert!((y.eps[0].eps[0] - exact).abs() < 1e-12);
        assert!(!Dual::<f64, 1>::new(1.0, [f64::NAN]).is_finite());
    }
}
