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

/// A parameter value as a reader wants it: at most 12 significant digits, shortest form
/// (`0.083`, not `0.08300000000000002`).
pub fn format_value(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let r: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    format!("{r}")
}

/// Output flavour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Unicode plain text.
    Text,
    /// LaTeX math.
    Latex,
}

fn subscript(s: &str) -> String {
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

/// A coefficient as a small fraction when it is one (`1/12`), else with 6 significant
/// digits: plain for magnitudes in [1e-3, 1e6), else as `6.0123·10⁻⁵` (`6.0123 \cdot 10^{-5}`).
fn coefficient(c: f64, style: Style) -> String {
    for den in 1..=48u32 {
        let num = c * den as f64;
        if (num - num.round()).abs() < 1e-9 * num.abs().max(1.0) && num.round().abs() < 1e6 {
            let p = num.round() as i64;
            return match (den, style) {
                (1, _) => p.to_string(),
                (_, Style::Text) => format!("{p}/{den}"),
                (_, Style::Latex) => format!("\\tfrac{{{p}}}{{{den}}}"),
            };
        }
    }
    let sci = format!("{:.5e}", c);
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i64 = exp.parse().unwrap_or(0);
    if (-3..6).contains(&exp) {
        let v: f64 = sci.parse().unwrap_or(c);
        return format!("{v}");
    }
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    match style {
        Style::Text => format!("{mantissa}·10{}", superscript(exp)),
        Style::Latex => format!("{mantissa} \\cdot 10^{{{exp}}}"),
    }
}

fn joint_list(idx: &[usize], style: Style) -> String {
    let sep = if idx.iter().any(|i| *i >= 9) { "," } else { "" };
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
        return format!("{f}{}", joint_list(&idx, style));
    }
    let mut arg = String::new();
    for (n, (i, k)) in nz.iter().enumerate() {
        let sign = if *k < 0 {
            if n == 0 { "-" } else { " - " }
        } else if n == 0 {
            ""
        } else {
            " + "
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

/// Renders `e` (terms without a trigonometric factor first, then by angle).
pub fn render(e: &Expr, symbols: &Symbols, style: Style) -> String {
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
        let coef = coefficient(mag, style);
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
