//! Symbolic expressions in a canonical form suited to planar chains.
//!
//! An [`Expr`] is a sum of terms `c · Π pₖ^eₖ · Π qᵢ^aᵢ · Π q̇ᵢ^bᵢ · T`, where `c` is a real
//! coefficient, `pₖ` are named parameters (lengths, masses, …), `qᵢ` joint coordinates (they
//! appear polynomially for prismatic joints), `q̇ᵢ` joint velocities, and `T` is at most one
//! trigonometric factor `cos(Σ kᵢqᵢ)` or `sin(Σ kᵢqᵢ)` with integer `kᵢ`.
//!
//! Products of trigonometric factors are reduced by the product-to-sum identities and the
//! angle is normalised (first non-zero `kᵢ` positive; `cos 0 = 1`, `sin 0 = 0`), so equal
//! expressions have equal term maps: angle sums simplify by construction
//! (`s₁s₁₂ + c₁c₁₂ = c₂`, `s₁² + c₁² = 1`).

use std::collections::BTreeMap;
use std::ops::{Add, Mul, Neg, Sub};

/// A trigonometric factor `cos(Σ kᵢqᵢ)` (`sin == false`) or `sin(Σ kᵢqᵢ)`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Trig {
    /// `true` for sine, `false` for cosine.
    pub sin: bool,
    /// Integer coefficient of each joint coordinate in the angle.
    pub angle: Vec<i32>,
}

/// The non-coefficient part of a term.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Monomial {
    /// `(parameter index, power)`, sorted by index, powers non-zero.
    pub params: Vec<(usize, i32)>,
    /// Power of each joint coordinate `qᵢ`.
    pub q: Vec<u32>,
    /// Power of each joint velocity `q̇ᵢ`.
    pub qd: Vec<u32>,
    /// The trigonometric factor, if any.
    pub trig: Option<Trig>,
}

impl Monomial {
    fn one(n: usize) -> Self {
        Self {
            params: Vec::new(),
            q: vec![0; n],
            qd: vec![0; n],
            trig: None,
        }
    }
}

/// A symbolic expression over `n` joint coordinates (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    n: usize,
    terms: BTreeMap<Monomial, f64>,
}

/// Canonical angle: first non-zero coefficient positive. Returns the sign flip applied.
fn normalise(angle: &mut [i32]) -> i32 {
    match angle.iter().find(|k| **k != 0) {
        Some(k) if *k < 0 => {
            angle.iter_mut().for_each(|k| *k = -*k);
            -1
        }
        Some(_) => 1,
        None => 0,
    }
}

/// `(sin x, cos x)`, exactly `0, ±1` when `x` is a multiple of π/2 up to rounding (so a
/// frame turned by a quarter turn adds no `6e-17` terms).
fn exact_sin_cos(x: f64) -> (f64, f64) {
    let quarters = x / std::f64::consts::FRAC_PI_2;
    let k = quarters.round();
    if (quarters - k).abs() < 1e-12 {
        match (k as i64).rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        }
    } else {
        x.sin_cos()
    }
}

impl Expr {
    /// The zero expression over `n` joints.
    pub fn zero(n: usize) -> Self {
        Self {
            n,
            terms: BTreeMap::new(),
        }
    }

    /// A constant.
    pub fn constant(n: usize, c: f64) -> Self {
        let mut e = Self::zero(n);
        e.add_term(Monomial::one(n), c);
        e
    }

    /// Parameter number `index` (see [`crate::Symbols`]).
    pub fn param(n: usize, index: usize) -> Self {
        let mut m = Monomial::one(n);
        m.params.push((index, 1));
        let mut e = Self::zero(n);
        e.add_term(m, 1.0);
        e
    }

    /// The joint coordinate `qᵢ`.
    pub fn q(n: usize, i: usize) -> Self {
        let mut m = Monomial::one(n);
        m.q[i] = 1;
        let mut e = Self::zero(n);
        e.add_term(m, 1.0);
        e
    }

    /// The joint velocity `q̇ᵢ`.
    pub fn qd(n: usize, i: usize) -> Self {
        let mut m = Monomial::one(n);
        m.qd[i] = 1;
        let mut e = Self::zero(n);
        e.add_term(m, 1.0);
        e
    }

    /// `cos(Σ kᵢqᵢ + offset)`, expanded as `cos(offset) cos(α) − sin(offset) sin(α)`.
    pub fn cos(angle: &[i32], offset: f64) -> Self {
        let (s, c) = exact_sin_cos(offset);
        Self::trig_pair(angle, (false, c), (true, -s))
    }

    /// `sin(Σ kᵢqᵢ + offset)`, expanded as `cos(offset) sin(α) + sin(offset) cos(α)`.
    pub fn sin(angle: &[i32], offset: f64) -> Self {
        let (s, c) = exact_sin_cos(offset);
        Self::trig_pair(angle, (true, c), (false, s))
    }

    /// `a · T₁(α) + b · T₂(α)` for two trigonometric factors of the same angle
    /// (`(is_sine, coefficient)` each); zero coefficients add nothing.
    fn trig_pair(angle: &[i32], first: (bool, f64), second: (bool, f64)) -> Self {
        let n = angle.len();
        let mut e = Self::zero(n);
        for (sin, coefficient) in [first, second] {
            e.add_trig(
                Monomial::one(n),
                Trig {
                    sin,
                    angle: angle.to_vec(),
                },
                coefficient,
            );
        }
        e
    }

    /// Number of joint coordinates.
    pub fn joints(&self) -> usize {
        self.n
    }

    /// The terms, in canonical order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, f64)> {
        self.terms.iter().map(|(m, c)| (m, *c))
    }

    /// Whether the expression is identically zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    fn add_term(&mut self, m: Monomial, c: f64) {
        if c == 0.0 {
            return;
        }
        let entry = self.terms.entry(m);
        match entry {
            std::collections::btree_map::Entry::Occupied(mut o) => {
                *o.get_mut() += c;
                if *o.get() == 0.0 {
                    o.remove();
                }
            }
            std::collections::btree_map::Entry::Vacant(v) => {
                v.insert(c);
            }
        }
    }

    /// Adds `c · m · trig` with the angle normalised.
    fn add_trig(&mut self, mut m: Monomial, mut t: Trig, c: f64) {
        let sign = normalise(&mut t.angle);
        match (sign, t.sin) {
            (0, true) => {}
            (0, false) => {
                m.trig = None;
                self.add_term(m, c);
            }
            (s, true) => {
                m.trig = Some(t);
                self.add_term(m, c * s as f64);
            }
            (_, false) => {
                m.trig = Some(t);
                self.add_term(m, c);
            }
        }
    }

    /// Multiplies every coefficient by `s`.
    pub fn scale(&self, s: f64) -> Expr {
        let mut e = Expr::zero(self.n);
        if s != 0.0 {
            for (m, c) in &self.terms {
                e.add_term(m.clone(), c * s);
            }
        }
        e
    }

    /// `∂/∂qᵢ`.
    pub fn diff_q(&self, i: usize) -> Expr {
        let mut e = Expr::zero(self.n);
        for (m, c) in &self.terms {
            if m.q[i] > 0 {
                let mut d = m.clone();
                d.q[i] -= 1;
                e.add_term(d, c * m.q[i] as f64);
            }
            if let Some(t) = &m.trig {
                let k = t.angle[i];
                if k != 0 {
                    let mut d = m.clone();
                    let mut t2 = t.clone();
                    t2.sin = !t.sin;
                    // d cos = −k sin, d sin = k cos.
                    let s = if t.sin { k as f64 } else { -(k as f64) };
                    d.trig = None;
                    e.add_trig(d, t2, c * s);
                }
            }
        }
        e
    }

    /// `∂/∂q̇ᵢ`.
    pub fn diff_qd(&self, i: usize) -> Expr {
        let mut e = Expr::zero(self.n);
        for (m, c) in &self.terms {
            if m.qd[i] > 0 {
                let mut d = m.clone();
                d.qd[i] -= 1;
                e.add_term(d, c * m.qd[i] as f64);
            }
        }
        e
    }

    /// Total time derivative along the motion, `Σₖ ∂/∂qₖ · q̇ₖ` (for expressions in q only).
    pub fn time_derivative(&self) -> Expr {
        let mut d = Expr::zero(self.n);
        for k in 0..self.n {
            d = d + &self.diff_q(k) * &Expr::qd(self.n, k);
        }
        d
    }

    /// The expression grouped by its monomials in the velocities, `Σ_μ P_μ(q) μ`: each
    /// `(powers of q̇, P_μ)` with `P_μ` free of velocities, in canonical order.
    pub fn by_rate_monomial(&self) -> Vec<(Vec<u32>, Expr)> {
        let mut out: BTreeMap<Vec<u32>, Expr> = BTreeMap::new();
        for (m, c) in &self.terms {
            let mut rest = m.clone();
            let rates = std::mem::replace(&mut rest.qd, vec![0; self.n]);
            out.entry(rates)
                .or_insert_with(|| Expr::zero(self.n))
                .add_term(rest, *c);
        }
        out.into_iter().collect()
    }

    /// Whether every coefficient is finite (a numeric closed form of a model with 1e160 m
    /// links overflows).
    pub fn is_finite(&self) -> bool {
        self.terms.values().all(|c| c.is_finite())
    }

    /// Drops terms whose coefficient is below `rel · max|coefficient|` (round-off of numeric
    /// coefficients); exact symbolic work never needs it.
    pub fn prune(&self, rel: f64) -> Expr {
        let max = self.terms.values().fold(0.0f64, |a, c| a.max(c.abs()));
        let mut e = Expr::zero(self.n);
        for (m, c) in &self.terms {
            if c.abs() > rel * max {
                e.add_term(m.clone(), *c);
            }
        }
        e
    }

    /// Numeric value for parameter values `params`, coordinates `q` and velocities `qd`.
    pub fn eval(&self, params: &[f64], q: &[f64], qd: &[f64]) -> f64 {
        let mut sum = 0.0;
        for (m, c) in &self.terms {
            let mut v = *c;
            for &(p, e) in &m.params {
                v *= params[p].powi(e);
            }
            for i in 0..self.n {
                if m.q[i] > 0 {
                    v *= q[i].powi(m.q[i] as i32);
                }
                if m.qd[i] > 0 {
                    v *= qd[i].powi(m.qd[i] as i32);
                }
            }
            if let Some(t) = &m.trig {
                let a: f64 = t.angle.iter().zip(q).map(|(k, x)| *k as f64 * x).sum();
                v *= if t.sin { a.sin() } else { a.cos() };
            }
            sum += v;
        }
        sum
    }
}

fn mul_monomials(a: &Monomial, b: &Monomial) -> Monomial {
    let mut params = a.params.clone();
    for &(p, e) in &b.params {
        match params.iter_mut().find(|(q, _)| *q == p) {
            Some(x) => x.1 += e,
            None => params.push((p, e)),
        }
    }
    params.retain(|(_, e)| *e != 0);
    params.sort();
    Monomial {
        params,
        q: a.q.iter().zip(&b.q).map(|(x, y)| x + y).collect(),
        qd: a.qd.iter().zip(&b.qd).map(|(x, y)| x + y).collect(),
        trig: None,
    }
}

impl Mul for &Expr {
    type Output = Expr;
    fn mul(self, o: &Expr) -> Expr {
        let mut e = Expr::zero(self.n);
        for (ma, ca) in &self.terms {
            for (mb, cb) in &o.terms {
                let m = mul_monomials(ma, mb);
                let c = ca * cb;
                match (&ma.trig, &mb.trig) {
                    (None, None) => e.add_term(m, c),
                    (Some(t), None) | (None, Some(t)) => e.add_trig(m, t.clone(), c),
                    (Some(x), Some(y)) => {
                        let sum: Vec<i32> =
                            x.angle.iter().zip(&y.angle).map(|(a, b)| a + b).collect();
                        let diff: Vec<i32> =
                            x.angle.iter().zip(&y.angle).map(|(a, b)| a - b).collect();
                        let h = 0.5 * c;
                        match (x.sin, y.sin) {
                            // cos a cos b = ½[cos(a−b) + cos(a+b)]
                            (false, false) => {
                                e.add_trig(
                                    m.clone(),
                                    Trig {
                                        sin: false,
                                        angle: diff,
                                    },
                                    h,
                                );
                                e.add_trig(
                                    m,
                                    Trig {
                                        sin: false,
                                        angle: sum,
                                    },
                                    h,
                                );
                            }
                            // sin a sin b = ½[cos(a−b) − cos(a+b)]
                            (true, true) => {
                                e.add_trig(
                                    m.clone(),
                                    Trig {
                                        sin: false,
                                        angle: diff,
                                    },
                                    h,
                                );
                                e.add_trig(
                                    m,
                                    Trig {
                                        sin: false,
                                        angle: sum,
                                    },
                                    -h,
                                );
                            }
                            // sin a cos b = ½[sin(a+b) + sin(a−b)]
                            (true, false) => {
                                e.add_trig(
                                    m.clone(),
                                    Trig {
                                        sin: true,
                                        angle: sum,
                                    },
                                    h,
                                );
                                e.add_trig(
                                    m,
                                    Trig {
                                        sin: true,
                                        angle: diff,
                                    },
                                    h,
                                );
                            }
                            // cos a sin b = ½[sin(a+b) − sin(a−b)]
                            (false, true) => {
                                e.add_trig(
                                    m.clone(),
                                    Trig {
                                        sin: true,
                                        angle: sum,
                                    },
                                    h,
                                );
                                e.add_trig(
                                    m,
                                    Trig {
                                        sin: true,
                                        angle: diff,
                                    },
                                    -h,
                                );
                            }
                        }
                    }
                }
            }
        }
        e
    }
}

impl Add for &Expr {
    type Output = Expr;
    fn add(self, o: &Expr) -> Expr {
        let mut e = self.clone();
        for (m, c) in &o.terms {
            e.add_term(m.clone(), *c);
        }
        e
    }
}

impl Sub for &Expr {
    type Output = Expr;
    fn sub(self, o: &Expr) -> Expr {
        let mut e = self.clone();
        for (m, c) in &o.terms {
            e.add_term(m.clone(), -*c);
        }
        e
    }
}

impl Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self.scale(-1.0)
    }
}

macro_rules! owned_ops {
    ($($tr:ident $f:ident),*) => {$(
        impl $tr for Expr { type Output = Expr; fn $f(self, o: Expr) -> Expr { (&self).$f(&o) } }
        impl $tr<&Expr> for Expr { type Output = Expr; fn $f(self, o: &Expr) -> Expr { (&self).$f(o) } }
    )*};
}
owned_ops!(Add add, Sub sub, Mul mul);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_sums_simplify() {
        let n = 2;
        let (s1, c1) = (Expr::sin(&[1, 0], 0.0), Expr::cos(&[1, 0], 0.0));
        let (s12, c12) = (Expr::sin(&[1, 1], 0.0), Expr::cos(&[1, 1], 0.0));
        let e = &s1 * &s12 + &c1 * &c12;
        assert_eq!(e, Expr::cos(&[0, 1], 0.0));
        assert_eq!(&s1 * &s1 + &c1 * &c1, Expr::constant(n, 1.0));
        // d/dq2 cos(q1 + q2) = −sin(q1 + q2)
        assert_eq!(c12.diff_q(1), -&s12);
        let q = [0.3, -1.1];
        assert!(
            (Expr::cos(&[1, -2], 0.4).eval(&[], &q, &[0.0; 2]) - (0.3f64 + 2.2 + 0.4).cos()).abs()
                < 1e-15
        );
    }
}
