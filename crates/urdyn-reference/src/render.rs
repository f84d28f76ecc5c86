//! Rendering expressions in the paper's notation, as plain text (`2m₂L₁L₂c₂q̇₁`) or LaTeX
//! (`2 m_{2} L_{1} L_{2} c_{2} \dot{q}_{1}`). Rendering reads the same [`Expr`] objects that
//! are evaluated numerically; no equation is typed by hand.

use crate::expr::{Expr, Monomial, Trig};
use std::fmt::Write;

/// Named parameters: index → (text name, LaTeX name, value).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Symbols {
    /// Text names (`L₁`).
    pub text: Vec<String>,
    /// LaTeX names (`L_{1}`).
    pub latex: Vec<String>,
    /// Numeric values, for evaluation.
    pub values: Vec<f64>,
    /// What each parameter is, with its unit (`mass of 'link1' (kg)`); may be empty.
    pub descriptions: Vec<String>,
}

impl Symbols {
    /// Adds a parameter `base` with subscript `sub` (e.g. `("m", Some(2))`), returning its index.
    pub fn add(&mut self, base: &str, sub: Option<usize>, value: f64) -> usize {
        let (t, l) = match sub {
            Some(s) => (
                format!("{base}{}", subscript(&s.to_string())),
                format!("{base}_{{{s}}}"),
            ),
            None => (base.to_string(), base.to_string()),
        };
        if let Some(i) = self.text.iter().position(|x| *x == t) {
            return i;
        }
        self.text.push(t);
        self.latex.push(l);
        self.values.push(value);
        self.descriptions.push(String::new());
        self.text.len() - 1
    }

    /// Sets what parameter `index` is (shown next to its value).
    pub fn describe(&mut self, index: usize, what: &str) {
        self.descriptions[index] = what.to_string();
    }
}

/// `v` to `digits` significant digits, or unchanged (`None`: every digit, the shortest
/// decimal that reads back as the same `f64`).
fn rounded(v: f64, digits: Option<u32>) -> f64 {
    match digits {
        Some(d) if v.is_finite() => format!("{v:.*e}", d.saturating_sub(1) as usize)
            .parse()
            .unwrap_or(v),
        _ => v,
    }
}

/// A number as text: the shortest decimal that reads back as the same `f64` (or `digits`
/// significant digits), plain for magnitudes in [1e-3, 1e6), else `6.0123·10⁻⁵` (LaTeX
/// `6.0123 \cdot 10^{-5}`); negative numbers with `−` (U+2212) in text, `-` in LaTeX.
pub fn format_number(v: f64, style: Style, digits: Option<u32>) -> String {
    let minus = if style == Style::Latex { "-" } else { "−" };
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}").replace('-', minus);
    }
    let r = rounded(v.abs(), digits);
    let sci = format!("{r:e}");
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i64 = exp.parse().unwrap_or(0);
    let body = if (-3..6).contains(&exp) {
        format!("{r}")
    } else {
        match style {
            Style::Text => format!("{mantissa}·10{}", superscript(exp)),
            Style::Latex => format!("{mantissa} \\cdot 10^{{{exp}}}"),
        }
    };
    if v < 0.0 {
        format!("{minus}{body}")
    } else {
        body
    }
}

/// A parameter value: every digit (see [`format_number`]), as plain text.
pub fn format_value(v: f64) -> String {
    format_number(v, Style::Text, None)
}

/// Output flavour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Unicode plain text.
    Text,
    /// LaTeX math.
    Latex,
}

pub(crate) fn subscript(s: &str) -> String {
    s.chars()
        .map(|c| match c {
            '0'..='9' => char::from_u32('₀' as u32 + c.to_digit(10).unwrap()).unwrap(),
            ',' => ',',
            other => other,
        })
        .collect()
}

fn superscript(p: i64) -> String {
    p.to_string()
        .chars()
        .map(|c| match c {
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '-' => '⁻',
            d => char::from_u32(0x2070 + d.to_digit(10).unwrap()).unwrap(),
        })
        .collect()
}

/// A (positive) coefficient as a fraction `p/q` when it is exactly one in f64 (to `digits`
/// when given) with `q ≤ 48` a product of 2s and 3s (the halves, thirds and twelfths of
/// mechanics; `0.12` stays a decimal, not `3/25`), else as [`format_number`].
fn coefficient(c: f64, style: Style, digits: Option<u32>) -> String {
    let target = rounded(c, digits);
    let smooth = |mut d: u32| {
        while d.is_multiple_of(2) {
            d /= 2;
        }
        while d.is_multiple_of(3) {
            d /= 3;
        }
        d == 1
    };
    for den in (1..=48u32).filter(|d| smooth(*d)) {
        let num = (c * den as f64).round();
        if num.abs() < 1e6 && num != 0.0 && rounded(num / den as f64, digits) == target {
            let p = num as i64;
            return match (den, style) {
                (1, _) => p.to_string(),
                (_, Style::Text) => format!("{p}/{den}"),
                (_, Style::Latex) => format!("\\tfrac{{{p}}}{{{den}}}"),
            };
        }
    }
    format_number(c, style, digits)
}

/// Subscripts of a trigonometric shorthand (`c₁₂` = cos(q₁ + q₂)); with 10 or more
/// coordinates separated by commas (`c₁,₁₀`), so `c₁₂` there is cos(q₁₂).
fn joint_list(idx: &[usize], n: usize, style: Style) -> String {
    let sep = if n >= 10 { "," } else { "" };
    let s: Vec<String> = idx.iter().map(|i| (i + 1).to_string()).collect();
    match style {
        Style::Text => subscript(&s.join(sep)),
        Style::Latex => format!("_{{{}}}", s.join(sep)),
    }
}

fn q_name(i: usize, dot: bool, style: Style) -> String {
    match (style, dot) {
        (Style::Text, false) => format!("q{}", subscript(&(i + 1).to_string())),
        (Style::Text, true) => format!("q̇{}", subscript(&(i + 1).to_string())),
        (Style::Latex, false) => format!("q_{{{}}}", i + 1),
        (Style::Latex, true) => format!("\\dot{{q}}_{{{}}}", i + 1),
    }
}

fn trig(t: &Trig, style: Style) -> String {
    let n = t.angle.len();
    let nz: Vec<(usize, i32)> = t
        .angle
        .iter()
        .enumerate()
        .filter(|(_, k)| **k != 0)
        .map(|(i, k)| (i, *k))
        .collect();
    if nz.iter().all(|(_, k)| *k == 1) {
        let idx: Vec<usize> = nz.iter().map(|(i, _)| *i).collect();
        let f = if t.sin { "s" } else { "c" };
        return format!("{f}{}", joint_list(&idx, n, style));
    }
    let mut arg = String::new();
    for (n, (i, k)) in nz.iter().enumerate() {
        let minus = if style == Style::Latex { "-" } else { "−" };
        let sign = match (*k < 0, n) {
            (true, 0) => minus.to_string(),
            (true, _) => format!(" {minus} "),
            (false, 0) => String::new(),
            (false, _) => " + ".to_string(),
        };
        let mag = if k.abs() == 1 {
            String::new()
        } else {
            k.abs().to_string()
        };
        write!(arg, "{sign}{mag}{}", q_name(*i, false, style)).unwrap();
    }
    match style {
        Style::Text => format!("{}({arg})", if t.sin { "sin" } else { "cos" }),
        Style::Latex => format!("\\{}({arg})", if t.sin { "sin" } else { "cos" }),
    }
}

fn power(base: String, p: i64, style: Style) -> String {
    match (p, style) {
        (1, _) => base,
        (_, Style::Text) => format!("{base}{}", superscript(p)),
        (_, Style::Latex) => format!("{base}^{{{p}}}"),
    }
}

fn factors(m: &Monomial, symbols: &Symbols, style: Style) -> Vec<String> {
    let mut f = Vec::new();
    for &(p, e) in &m.params {
        let name = match style {
            Style::Text => symbols.text[p].clone(),
            Style::Latex => symbols.latex[p].clone(),
        };
        f.push(power(name, e as i64, style));
    }
    if let Some(t) = &m.trig {
        f.push(trig(t, style));
    }
    for (i, &p) in m.q.iter().enumerate() {
        if p > 0 {
            f.push(power(q_name(i, false, style), p as i64, style));
        }
    }
    for (i, &p) in m.qd.iter().enumerate() {
        if p > 0 {
            f.push(power(q_name(i, true, style), p as i64, style));
        }
    }
    f
}

/// Renders `e` (terms without a trigonometric factor first, then by angle) with every digit
/// of its coefficients.
pub fn render(e: &Expr, symbols: &Symbols, style: Style) -> String {
    render_digits(e, symbols, style, None)
}

/// [`render`] with coefficients to `digits` significant digits (`None`: every digit, the
/// shortest decimal that reads back as the same `f64`).
pub fn render_digits(e: &Expr, symbols: &Symbols, style: Style, digits: Option<u32>) -> String {
    if e.is_zero() {
        return "0".into();
    }
    let mut terms: Vec<(&Monomial, f64)> = e.terms().collect();
    terms.sort_by(|(a, _), (b, _)| {
        use std::cmp::Reverse;
        (
            a.trig.is_some(),
            &a.trig,
            Reverse(&a.qd),
            Reverse(&a.q),
            &a.params,
        )
            .cmp(&(
                b.trig.is_some(),
                &b.trig,
                Reverse(&b.qd),
                Reverse(&b.q),
                &b.params,
            ))
    });
    let mut s = String::new();
    for (n, (m, c)) in terms.iter().enumerate() {
        let neg = *c < 0.0;
        let mag = c.abs();
        let f = factors(m, symbols, style);
        let coef = coefficient(mag, style, digits);
        let body = match (f.is_empty(), coef.as_str()) {
            (true, _) => coef,
            (false, "1") => f.join(if style == Style::Latex { " " } else { "" }),
            (false, _) => {
                let sep = if style == Style::Latex { " " } else { "" };
                let c = if style == Style::Text && coef.contains('/') {
                    format!("({coef})")
                } else if style == Style::Text && coef.contains('·') {
                    format!("{coef}·")
                } else {
                    coef
                };
                format!("{c}{sep}{}", f.join(sep))
            }
        };
        let sign = match (n, neg, style) {
            (0, true, Style::Text) => "−".to_string(),
            (0, true, Style::Latex) => "-".to_string(),
            (0, false, _) => String::new(),
            (_, true, Style::Text) => " − ".into(),
            (_, true, Style::Latex) => " - ".into(),
            (_, false, _) => " + ".into(),
        };
        s += &sign;
        s += &body;
    }
    s
}
