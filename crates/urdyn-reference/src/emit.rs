//! The closed form as code: a Python module, a Rust module, a C99 header and source, a sympy
//! module, or JSON expressions in a documented grammar — all written from the same [`Expr`]
//! objects that are rendered and evaluated, so no equation is typed by hand.
//!
//! Every language gets the same functions of the coordinates `q` and their rates `q̇` (for a
//! URDF planar joint the rates of its `x, y, θ`, not urdyn's child-frame velocity):
//!
//! | function | value |
//! |---|---|
//! | `mass_matrix(q)` | `M(q)`, n × n |
//! | `coriolis(q, qd)` | Christoffel `C(q, q̇)`, n × n |
//! | `gravity(q)` | `g(q) = ∂V/∂q`, n |
//! | `nle(q, qd)` | `h = C q̇ + g`, n |
//! | `kinetic_energy(q, qd)` | `T`, J |
//! | `potential_energy(q)` | `V`, J |
//! | `fk(q)` | `(a, b, φ)` of the frame: position in the plane frame, angle about the normal |
//! | `jacobian(q)` | `∂(a, b, φ)/∂q`, 3 × n |
//!
//! Shared subexpressions: each function computes the sine and cosine of every angle sum it
//! uses once, the upper triangle of the symmetric `M` once, and writes `C`, `h` and `T` as
//! `Σ_μ P_μ(q) μ` over the monomials μ of `q̇` with each distinct `P_μ` (up to sign) computed
//! once — for `C` these are the Christoffel symbols, `Γ_ijk = Γ_ikj` shared by `C_ij` and `C_ik`. With symbolic parameters the
//! parameters that appear are arguments with the URDF's values as defaults (Python keyword
//! arguments, a Rust `Params` struct with `Default`, a C `struct` with a `const` default, a
//! sympy dictionary); a parameter that appears nowhere is dropped.

use crate::derive::{ClosedForm, FramePose};
use crate::expr::{Expr, Monomial, Trig};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::str::FromStr;

/// A target language of [`emit`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    /// A Python module (numpy arrays when numpy is installed, else nested lists).
    Python,
    /// A dependency-free Rust module on `[f64; N]` arrays.
    Rust,
    /// A C99 header and source on `double` arrays.
    C,
    /// A Python module building sympy matrices.
    Sympy,
    /// JSON: every entry as an expression tree (see `docs/planar.md`).
    Json,
}

impl Language {
    /// Every language, in the order `--help` lists them.
    pub const ALL: [Language; 5] = [
        Language::Python,
        Language::Rust,
        Language::C,
        Language::Sympy,
        Language::Json,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Language::Python => "python",
            Language::Rust => "rust",
            Language::C => "c",
            Language::Sympy => "sympy",
            Language::Json => "json",
        }
    }
}

impl FromStr for Language {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Language::ALL
            .into_iter()
            .find(|l| l.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown language '{}' (expected one of: {})",
                    urdyn_model::one_line(s),
                    Language::ALL.map(|l| l.name()).join(", ")
                )
            })
    }
}

/// What [`emit`] writes besides the equations.
#[derive(Clone, Copy, Debug, Default)]
pub struct EmitOptions<'a> {
    /// The frame of `fk` and `jacobian` (`None`: [`ClosedForm::tip`]).
    pub frame: Option<&'a str>,
    /// The robot's name (C prefix, comments).
    pub robot: &'a str,
    /// Where the model came from (the URDF path), for the header comment.
    pub source: &'a str,
    /// C only: the file name the source includes its header by (`None`: `ROBOT.h`, the
    /// robot's name as the C prefix); refused ([`EmitError::HeaderName`]) unless
    /// [`urdyn_text::c_include_name`] accepts it.
    pub c_header: Option<&'a str>,
}

/// The emitted code: one file, or for C a header and a source.
#[derive(Clone, Debug, PartialEq)]
pub struct Emitted {
    /// The module (Python, Rust, sympy), the JSON document, or the C source (which includes
    /// `header_name` when written as two files).
    pub main: String,
    /// C only: the header, to be written as `header_name`.
    pub header: Option<String>,
    /// C only: the header's file name the source includes.
    pub header_name: Option<String>,
}

impl Emitted {
    /// Everything as one file: for C the header's declarations followed by the source, one
    /// translation unit that compiles on its own.
    pub fn single_file(&self) -> String {
        match &self.header {
            None => self.main.clone(),
            Some(h) => {
                let include = self
                    .header_name
                    .as_ref()
                    .map(|n| format!("#include \"{n}\"\n"))
                    .unwrap_or_default();
                format!("{h}\n{}", self.main.replacen(&include, "", 1))
            }
        }
    }
}

/// Why the closed form cannot be emitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EmitError {
    /// `--frame` names no link frame.
    #[error("no link frame '{0}' in the closed form (frames: {1})")]
    UnknownFrame(String, String),
    /// The model has no coordinate.
    #[error("the model has no moving joint: there is nothing to emit")]
    NoCoordinates,
    /// The C header's file name cannot stand in `#include "…"` as it is.
    #[error(
        "the header name '{}' cannot be written in #include \"...\": use letters, digits and . _ + - (not first: . or -)",
        urdyn_text::comment(.0)
    )]
    HeaderName(String),
}

/// The shape of a function's value.
#[derive(Clone, Copy, PartialEq)]
enum Shape {
    Scalar,
    Vector(usize),
    Matrix(usize, usize),
}

/// One emitted function.
struct Function {
    name: &'static str,
    doc: String,
    velocities: bool,
    shape: Shape,
    /// Row-major entries.
    entries: Vec<Expr>,
    symmetric: bool,
}

fn functions(cf: &ClosedForm, frame: &FramePose) -> Vec<Function> {
    let n = cf.system.n;
    let flat = |m: &Vec<Vec<Expr>>| m.iter().flatten().cloned().collect::<Vec<_>>();
    let [a, b] = cf.system.plane.axis_names;
    vec![
        Function {
            name: "mass_matrix",
            doc: "M(q), n x n (kg, kg m, kg m^2 as the coordinates are lengths or angles)".into(),
            velocities: false,
            shape: Shape::Matrix(n, n),
            entries: flat(&cf.mass_matrix),
            symmetric: true,
        },
        Function {
            name: "coriolis",
            doc: "Christoffel C(q, qd), n x n: C qd is the Coriolis and centrifugal term".into(),
            velocities: true,
            shape: Shape::Matrix(n, n),
            entries: flat(&cf.coriolis),
            symmetric: false,
        },
        Function {
            name: "gravity",
            doc: "g(q) = dV/dq, n".into(),
            velocities: false,
            shape: Shape::Vector(n),
            entries: cf.gravity.clone(),
            symmetric: false,
        },
        Function {
            name: "nle",
            doc: "h(q, qd) = C(q, qd) qd + g(q), n".into(),
            velocities: true,
            shape: Shape::Vector(n),
            entries: cf.nle.clone(),
            symmetric: false,
        },
        Function {
            name: "kinetic_energy",
            doc: "kinetic energy T(q, qd), J".into(),
            velocities: true,
            shape: Shape::Scalar,
            entries: vec![cf.kinetic_energy.clone()],
            symmetric: false,
        },
        Function {
            name: "potential_energy",
            doc: "potential energy V(q) = -sum m g . c (world positions), J".into(),
            velocities: false,
            shape: Shape::Scalar,
            entries: vec![cf.potential_energy.clone()],
            symmetric: false,
        },
        Function {
            name: "fk",
            doc: format!(
                "pose ({a}, {b}, phi) of frame '{}': position in the plane frame (m), angle about the normal (rad)",
                ascii_line(&frame.name)
            ),
            velocities: false,
            shape: Shape::Vector(3),
            entries: frame.pose.to_vec(),
            symmetric: false,
        },
        Function {
            name: "jacobian",
            doc: format!(
                "task Jacobian d({a}, {b}, phi)/dq of frame '{}', 3 x n",
                ascii_line(&frame.name)
            ),
            velocities: false,
            shape: Shape::Matrix(3, n),
            entries: frame.jacobian.iter().flatten().cloned().collect(),
            symmetric: false,
        },
    ]
}

/// Text safe inside any comment or docstring of the five languages: the one guard every
/// generated file's names go through ([`urdyn_text::comment`]).
fn ascii_line(s: &str) -> String {
    urdyn_text::comment(s)
}

/// An identifier in every language (`m₂` → `m2`, anything else → `_`).
fn identifier(text: &str) -> String {
    let mut s: String = text
        .chars()
        .map(|c| match c {
            '₀'..='₉' => char::from_digit(c as u32 - '₀' as u32, 10).unwrap(),
            c if c.is_ascii_alphanumeric() => c,
            _ => '_',
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'p');
    }
    s
}

/// The parameters that appear in `fns`, by index.
fn used_parameters(fns: &[Function]) -> Vec<usize> {
    let mut used = std::collections::BTreeSet::new();
    for f in fns {
        for e in &f.entries {
            for (m, _) in e.terms() {
                for &(p, _) in &m.params {
                    used.insert(p);
                }
            }
        }
    }
    used.into_iter().collect()
}

/// The language-specific spelling of the pieces of an expression.
struct Syntax {
    lang: Language,
    /// Parameter names by index (identifiers).
    params: Vec<String>,
}

impl Syntax {
    fn number(&self, c: f64) -> String {
        match self.lang {
            // `{:?}` is the shortest decimal that reads back as the same f64, with a `.0` or an
            // exponent, a valid float literal in Python, Rust and C.
            Language::Sympy => match exact_fraction(c) {
                Some((p, 1)) => format!("sympy.Integer({p})"),
                Some((p, q)) => format!("sympy.Rational({p}, {q})"),
                None => format!("sympy.Float({c:?}, 17)"),
            },
            _ => format!("{c:?}"),
        }
    }
    fn q(&self, i: usize, rate: bool) -> String {
        match (self.lang, rate) {
            // C reads the arguments into locals first: `out` may alias `q` for all the
            // compiler knows, so every store would force the loads again.
            (Language::C, false) => format!("q_{i}"),
            (Language::C, true) => format!("qd_{i}"),
            (_, false) => format!("q[{i}]"),
            (_, true) => format!("qd[{i}]"),
        }
    }
    fn param(&self, p: usize) -> String {
        match self.lang {
            Language::Rust => format!("p.{}", self.params[p]),
            Language::C => format!("p->{}", self.params[p]),
            _ => self.params[p].clone(),
        }
    }
    fn power(&self, base: String, k: u32) -> String {
        match (self.lang, k) {
            (_, 1) => base,
            (Language::Python | Language::Sympy, _) => format!("{base}**{k}"),
            _ => vec![base; k as usize].join(" * "),
        }
    }
    fn trig(&self, sin: bool, angle: &str) -> String {
        let f = if sin { "sin" } else { "cos" };
        match self.lang {
            Language::Python => format!("math.{f}({angle})"),
            Language::Rust => format!("({angle}).{f}()"),
            Language::C => format!("{f}({angle})"),
            Language::Sympy => format!("sympy.{f}({angle})"),
            Language::Json => unreachable!("JSON is written as a tree"),
        }
    }
    /// `Σ kᵢ qᵢ` with integer coefficients.
    fn angle(&self, angle: &[i32]) -> String {
        let mut s = String::new();
        for (i, &k) in angle.iter().enumerate().filter(|(_, k)| **k != 0) {
            let q = self.q(i, false);
            let mag = if k.abs() == 1 {
                q
            } else {
                match self.lang {
                    Language::Rust | Language::C => format!("{}.0 * {q}", k.abs()),
                    _ => format!("{} * {q}", k.abs()),
                }
            };
            match (s.is_empty(), k < 0) {
                (true, false) => s += &mag,
                (true, true) => s += &format!("-{mag}"),
                (false, false) => s += &format!(" + {mag}"),
                (false, true) => s += &format!(" - {mag}"),
            }
        }
        s
    }
}

/// The coordinates and rates that `entries` read.
fn used_coordinates(entries: &[Expr]) -> (Vec<usize>, Vec<usize>) {
    let (mut q, mut qd) = (
        std::collections::BTreeSet::new(),
        std::collections::BTreeSet::new(),
    );
    for e in entries {
        for (m, _) in e.terms() {
            q.extend(
                m.q.iter()
                    .enumerate()
                    .filter(|(_, k)| **k > 0)
                    .map(|(i, _)| i),
            );
            qd.extend(
                m.qd.iter()
                    .enumerate()
                    .filter(|(_, k)| **k > 0)
                    .map(|(i, _)| i),
            );
            if let Some(t) = &m.trig {
                q.extend(
                    t.angle
                        .iter()
                        .enumerate()
                        .filter(|(_, k)| **k != 0)
                        .map(|(i, _)| i),
                );
            }
        }
    }
    (q.into_iter().collect(), qd.into_iter().collect())
}

/// `c = p/q` exactly in f64 with `q ≤ 48` and `|p| < 10⁶`.
fn exact_fraction(c: f64) -> Option<(i64, u32)> {
    (1..=48u32).find_map(|den| {
        let num = (c * den as f64).round();
        (num.abs() < 1e6 && num / den as f64 == c).then_some((num as i64, den))
    })
}

/// Angles (as coefficient vectors) whose sine or cosine `entries` use, each with whether its
/// sine and its cosine are needed.
fn trig_table(entries: &[Expr]) -> BTreeMap<Vec<i32>, (bool, bool)> {
    let mut table: BTreeMap<Vec<i32>, (bool, bool)> = BTreeMap::new();
    for e in entries {
        for (m, _) in e.terms() {
            if let Some(t) = &m.trig {
                let entry = table.entry(t.angle.clone()).or_default();
                if t.sin {
                    entry.0 = true;
                } else {
                    entry.1 = true;
                }
            }
        }
    }
    table
}

/// The code of one entry: a sum of products, with the sines and cosines named by `trig`.
fn entry_code(e: &Expr, syn: &Syntax, trig: &dyn Fn(&Trig) -> String) -> String {
    if e.is_zero() {
        return syn.number(0.0);
    }
    let mut s = String::new();
    for (k, (m, c)) in e.terms().enumerate() {
        let factors = monomial_factors(m, syn, trig);
        let neg = c < 0.0;
        let mag = c.abs();
        let mut term = Vec::new();
        if mag != 1.0 || factors.is_empty() {
            term.push(syn.number(mag));
        }
        term.extend(factors);
        let body = term.join(" * ");
        match (k, neg) {
            (0, false) => s += &body,
            (0, true) => s += &format!("-{body}"),
            (_, false) => s += &format!(" + {body}"),
            (_, true) => s += &format!(" - {body}"),
        }
    }
    s
}

fn monomial_factors(m: &Monomial, syn: &Syntax, trig: &dyn Fn(&Trig) -> String) -> Vec<String> {
    let mut f = Vec::new();
    for &(p, e) in &m.params {
        f.push(syn.power(syn.param(p), e as u32));
    }
    if let Some(t) = &m.trig {
        f.push(trig(t));
    }
    for (i, &k) in m.q.iter().enumerate().filter(|(_, k)| **k > 0) {
        f.push(syn.power(syn.q(i, false), k));
    }
    for (i, &k) in m.qd.iter().enumerate().filter(|(_, k)| **k > 0) {
        f.push(syn.power(syn.q(i, true), k));
    }
    f
}

/// The statements computing a function's sines and cosines (`let`, `const double`, plain
/// assignment) and the code of each entry. A function of the velocities (C, h, T) is written
/// as `Σ_μ P_μ(q) μ` over the monomials μ of `q̇`, each distinct `P_μ` computed once as a local
/// `k…`: the Christoffel symbols `Γ_ijk = Γ_ikj` are shared between `C_ij` and `C_ik`.
fn body(f: &Function, syn: &Syntax, declare: &str, end: &str) -> (String, Vec<String>) {
    // (monomial in q̇, index of its coefficient) per entry, and the distinct coefficients.
    // A coefficient equal to minus one already there is that one, negated.
    let mut shared: Vec<Expr> = Vec::new();
    let mut grouped: Vec<Vec<(Vec<u32>, usize, bool)>> = Vec::new();
    if f.velocities {
        for e in &f.entries {
            let mut parts = Vec::new();
            for (rates, p) in e.by_rate_monomial() {
                let neg = -&p;
                let (i, negated) = match shared.iter().position(|x| *x == p) {
                    Some(i) => (i, false),
                    None => match shared.iter().position(|x| *x == neg) {
                        Some(i) => (i, true),
                        None => {
                            shared.push(p);
                            (shared.len() - 1, false)
                        }
                    },
                };
                parts.push((rates, i, negated));
            }
            grouped.push(parts);
        }
    }
    let table = trig_table(if f.velocities { &shared } else { &f.entries });
    let mut names = BTreeMap::new();
    let mut pre = String::new();
    for (i, (angle, (sin, cos))) in table.iter().enumerate() {
        names.insert(angle.clone(), i);
        let a = syn.angle(angle);
        if *sin {
            writeln!(pre, "    {declare}s{i} = {}{end}", syn.trig(true, &a)).unwrap();
        }
        if *cos {
            writeln!(pre, "    {declare}c{i} = {}{end}", syn.trig(false, &a)).unwrap();
        }
    }
    let name = |t: &Trig| format!("{}{}", if t.sin { "s" } else { "c" }, names[&t.angle]);
    if !f.velocities {
        let codes = f
            .entries
            .iter()
            .map(|e| entry_code(e, syn, &name))
            .collect();
        return (pre, codes);
    }
    for (i, p) in shared.iter().enumerate() {
        writeln!(
            pre,
            "    {declare}k{i} = {}{end}",
            entry_code(p, syn, &name)
        )
        .unwrap();
    }
    let codes = grouped
        .iter()
        .map(|parts| {
            if parts.is_empty() {
                return syn.number(0.0);
            }
            let mut code = String::new();
            for (n, (rates, i, negated)) in parts.iter().enumerate() {
                let mut f = vec![format!("k{i}")];
                for (j, &k) in rates.iter().enumerate().filter(|(_, k)| **k > 0) {
                    f.push(syn.power(syn.q(j, true), k));
                }
                let sign = match (n, negated) {
                    (0, false) => "",
                    (0, true) => "-",
                    (_, false) => " + ",
                    (_, true) => " - ",
                };
                code += sign;
                code += &f.join(" * ");
            }
            code
        })
        .collect();
    (pre, codes)
}

/// Writes the closed form `cf` as code in `lang`.
pub fn emit(cf: &ClosedForm, lang: Language, opts: &EmitOptions<'_>) -> Result<Emitted, EmitError> {
    let n = cf.system.n;
    if n == 0 {
        return Err(EmitError::NoCoordinates);
    }
    if lang == Language::C
        && let Some(h) = opts.c_header
        && urdyn_text::c_include_name(h).is_err()
    {
        return Err(EmitError::HeaderName(h.to_string()));
    }
    let frame = cf.frame(opts.frame).ok_or_else(|| {
        EmitError::UnknownFrame(
            urdyn_model::one_line(opts.frame.unwrap_or("")).into_owned(),
            cf.frames
                .iter()
                .map(|f| format!("'{}'", urdyn_model::one_line(&f.name)))
                .collect::<Vec<_>>()
                .join(", "),
        )
    })?;
    let fns = functions(cf, frame);
    let used = used_parameters(&fns);
    let sy = &cf.system.symbols;
    let syn = Syntax {
        lang,
        params: sy.text.iter().map(|t| identifier(t)).collect(),
    };
    let header = Header::new(cf, frame, opts, &used, &syn);
    let main = match lang {
        Language::Python => python(&fns, &syn, &header, &used, sy, n),
        Language::Rust => rust(&fns, &syn, &header, &used, sy, n),
        Language::Sympy => sympy(&fns, &syn, &header, &used, sy, n),
        Language::Json => json(cf, frame, &fns, &used, &syn, opts),
        Language::C => return Ok(c(&fns, &syn, &header, &used, sy, n, opts)),
    };
    Ok(Emitted {
        main,
        header: None,
        header_name: None,
    })
}

/// The comment every emitted file starts with.
struct Header {
    lines: Vec<String>,
}

impl Header {
    fn new(
        cf: &ClosedForm,
        frame: &FramePose,
        opts: &EmitOptions<'_>,
        used: &[usize],
        syn: &Syntax,
    ) -> Self {
        let sy = &cf.system.symbols;
        let [a, b] = cf.system.plane.axis_names;
        let mut lines = vec![
            format!(
                "Closed-form dynamics of '{}' (from {}), written by urdyn {}.",
                ascii_line(opts.robot),
                ascii_line(opts.source),
                env!("CARGO_PKG_VERSION")
            ),
            format!(
                "Motion in {}; gravity in the plane ({a}, {b}) = ({:?}, {:?}) m/s^2.",
                ascii_line(&cf.system.plane.describe()),
                cf.system.gravity[0].eval(
                    &sy.values,
                    &vec![0.0; cf.system.n],
                    &vec![0.0; cf.system.n]
                ),
                cf.system.gravity[1].eval(
                    &sy.values,
                    &vec![0.0; cf.system.n],
                    &vec![0.0; cf.system.n]
                ),
            ),
            "M(q) qdd + C(q, qd) qd + g(q) = tau, in the coordinates q and their rates qd:".into(),
        ];
        for (i, c) in cf.system.coordinates.iter().enumerate() {
            lines.push(format!("  q[{i}]: {}", ascii_line(&c.meaning)));
        }
        if cf
            .system
            .bodies
            .iter()
            .any(|b| matches!(b.joint, crate::planar::PlanarJoint::Planar { .. }))
        {
            lines.push("  (urdyn's velocity of a planar joint is the child-frame [vx, vy, w]; [qd_x, qd_y] = Rot(q_theta) [vx, vy], qd_theta = w)".into());
        }
        lines.push(format!(
            "fk and jacobian are of frame '{}'.",
            ascii_line(&frame.name)
        ));
        if !used.is_empty() {
            lines.push("Parameters (defaults are the URDF's values):".into());
            for &p in used {
                lines.push(format!(
                    "  {} = {:?}: {}",
                    syn.params[p],
                    sy.values[p],
                    ascii_line(&sy.descriptions[p])
                ));
            }
        }
        Header { lines }
    }

    fn with(&self, prefix: &str) -> String {
        self.lines
            .iter()
            .map(|l| format!("{prefix}{l}").trim_end().to_string() + "\n")
            .collect()
    }
}

fn python(
    fns: &[Function],
    syn: &Syntax,
    header: &Header,
    used: &[usize],
    sy: &crate::Symbols,
    n: usize,
) -> String {
    let mut s = String::new();
    s += "\"\"\"\n";
    s += &header.with("");
    s += "\nEach function takes q (and qd) as sequences of floats and returns numpy arrays\n(nested lists when numpy is not installed).\n\"\"\"\n\n";
    s += "import math\n\ntry:\n    import numpy as _np\nexcept ImportError:  # pragma: no cover - plain lists without numpy\n    _np = None\n\n";
    writeln!(s, "N = {n}").unwrap();
    writeln!(
        s,
        "PARAMETERS = {{{}}}",
        parameter_items(used, syn, sy, "\"")
    )
    .unwrap();
    s += "\n\ndef _out(x):\n    return x if _np is None else _np.array(x, dtype=float)\n";
    let kwargs: String = used
        .iter()
        .map(|&p| format!(", {}={:?}", syn.params[p], sy.values[p]))
        .collect();
    let kwargs = if kwargs.is_empty() {
        String::new()
    } else {
        format!(", *{kwargs}")
    };
    for f in fns {
        let args = if f.velocities { "q, qd" } else { "q" };
        writeln!(s, "\n\ndef {}({args}{kwargs}):", f.name).unwrap();
        writeln!(s, "    \"\"\"{}.\"\"\"", f.doc).unwrap();
        let (pre, codes) = body(f, syn, "", "");
        s += &pre;
        // A scalar is a plain float.
        s += &value(
            f,
            &codes,
            |e| e.to_string(),
            ("return _out(", "return float(", ")"),
        );
    }
    s
}

/// `name: value` pairs of the parameters in `used`, for a Python dict literal: the names as
/// strings (`quote` `"`) or as the sympy symbols of that name (`quote` empty).
fn parameter_items(used: &[usize], syn: &Syntax, sy: &crate::Symbols, quote: &str) -> String {
    used.iter()
        .map(|&p| format!("{quote}{}{quote}: {:?}", syn.params[p], sy.values[p]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The statements assigning a function's value: locals for the upper triangle of a symmetric
/// matrix, then `open … close` around the nested `[…]` literal (Python lists, Rust arrays), or
/// `scalar_open … close` around a scalar.
fn value(
    f: &Function,
    codes: &[String],
    local: impl Fn(&str) -> String,
    (open, scalar_open, close): (&str, &str, &str),
) -> String {
    let mut s = String::new();
    let (indent, lb, rb) = ("    ", "[", "]");
    match f.shape {
        Shape::Scalar => {
            writeln!(s, "{indent}{scalar_open}{}{close}", codes[0]).unwrap();
        }
        Shape::Vector(_) => {
            writeln!(s, "{indent}{open}{lb}{}{rb}{close}", codes.join(", ")).unwrap();
        }
        Shape::Matrix(r, c) => {
            let mut cell: Vec<String> = codes.to_vec();
            if f.symmetric {
                for i in 0..r {
                    for j in i..c {
                        let name = format!("m{i}_{j}");
                        writeln!(
                            s,
                            "{indent}{}",
                            local(&format!("{name} = {}", codes[i * c + j]))
                        )
                        .unwrap();
                        cell[i * c + j] = name.clone();
                        cell[j * c + i] = name;
                    }
                }
            }
            let rows: Vec<String> = (0..r)
                .map(|i| format!("{lb}{}{rb}", cell[i * c..(i + 1) * c].join(", ")))
                .collect();
            writeln!(s, "{indent}{open}{lb}").unwrap();
            for row in rows {
                writeln!(s, "{indent}    {row},").unwrap();
            }
            writeln!(s, "{indent}{rb}{close}").unwrap();
        }
    }
    s
}

fn rust(
    fns: &[Function],
    syn: &Syntax,
    header: &Header,
    used: &[usize],
    sy: &crate::Symbols,
    n: usize,
) -> String {
    let mut s = header.with("//! ");
    s += "//!\n//! Functions on `[f64; N]` arrays; no dependencies. Add it to a crate as a module file\n//! (`mod closed_form;` for `closed_form.rs`).\n\n";
    s += "#![allow(clippy::all, dead_code, non_snake_case, unused_variables, unused_parens)]\n\n";
    writeln!(s, "/// Number of coordinates.\npub const N: usize = {n};\n").unwrap();
    let p_arg = if used.is_empty() {
        ""
    } else {
        s += "/// The parameters (see the module documentation); `Params::default()` holds the\n/// URDF's values.\n#[derive(Clone, Copy, Debug, PartialEq)]\npub struct Params {\n";
        for &p in used {
            writeln!(s, "    /// {}", ascii_line(&sy.descriptions[p])).unwrap();
            writeln!(s, "    pub {}: f64,", syn.params[p]).unwrap();
        }
        s += "}\n\nimpl Default for Params {\n    fn default() -> Self {\n        Self {\n";
        for &p in used {
            writeln!(s, "            {}: {:?},", syn.params[p], sy.values[p]).unwrap();
        }
        s += "        }\n    }\n}\n";
        ", p: &Params"
    };
    for f in fns {
        let args = if f.velocities {
            "q: &[f64; N], qd: &[f64; N]"
        } else {
            "q: &[f64; N]"
        };
        let ret = match f.shape {
            Shape::Scalar => "f64".to_string(),
            Shape::Vector(k) => {
                format!("[f64; {}]", if k == n { "N".into() } else { k.to_string() })
            }
            Shape::Matrix(r, _) => format!(
                "[[f64; N]; {}]",
                if r == n { "N".into() } else { r.to_string() }
            ),
        };
        writeln!(
            s,
            "\n/// {}.\npub fn {}({args}{p_arg}) -> {ret} {{",
            f.doc, f.name
        )
        .unwrap();
        let (pre, codes) = body(f, syn, "let ", ";");
        s += &pre;
        s += &value(f, &codes, |e| format!("let {e};"), ("", "", ""));
        s += "}\n";
    }
    s
}

fn c_prefix(robot: &str) -> String {
    urdyn_text::identifier(robot)
}

fn c(
    fns: &[Function],
    syn: &Syntax,
    header: &Header,
    used: &[usize],
    sy: &crate::Symbols,
    n: usize,
    opts: &EmitOptions<'_>,
) -> Emitted {
    let robot = opts.robot;
    let px = c_prefix(robot);
    let guard = format!("URDYN_{}_H", px.to_ascii_uppercase());
    let mut h = String::from("/*\n");
    h += &header.with(" * ");
    h += " *\n * Arrays are row-major: out[i * cols + j]. C99, no dependencies but <math.h> (-lm).\n */\n";
    writeln!(
        h,
        "#ifndef {guard}\n#define {guard}\n\n#define {}_N {n}\n",
        px.to_ascii_uppercase()
    )
    .unwrap();
    let p_arg = if used.is_empty() {
        String::new()
    } else {
        writeln!(h, "/* The parameters; {px}_default_params holds the URDF's values. */\nstruct {px}_params {{").unwrap();
        for &p in used {
            writeln!(
                h,
                "    double {}; /* {} */",
                syn.params[p],
                ascii_line(&sy.descriptions[p])
            )
            .unwrap();
        }
        writeln!(
            h,
            "}};\n\nextern const struct {px}_params {px}_default_params;\n"
        )
        .unwrap();
        format!(", const struct {px}_params *p")
    };
    let signature = |f: &Function| {
        let args = if f.velocities {
            "const double q[], const double qd[]"
        } else {
            "const double q[]"
        };
        match f.shape {
            Shape::Scalar => format!("double {px}_{}({args}{p_arg})", f.name),
            _ => format!("void {px}_{}({args}{p_arg}, double out[])", f.name),
        }
    };
    for f in fns {
        let size = match f.shape {
            Shape::Scalar => String::new(),
            Shape::Vector(k) => format!(" out[{k}]."),
            Shape::Matrix(r, c) => format!(" out[{}] row-major.", r * c),
        };
        writeln!(h, "/* {}.{size} */\n{};", f.doc, signature(f)).unwrap();
    }
    h += "\n#endif\n";
    let header_name = opts
        .c_header
        .map_or_else(|| format!("{px}.h"), |h| h.to_string());
    let mut s = format!(
        "/* Closed-form dynamics of '{}', written by urdyn {}; see {header_name}. */\n#include \"{header_name}\"\n#include <math.h>\n",
        ascii_line(robot),
        env!("CARGO_PKG_VERSION")
    );
    if !used.is_empty() {
        writeln!(s, "\nconst struct {px}_params {px}_default_params = {{").unwrap();
        for &p in used {
            writeln!(s, "    {:?}, /* {} */", sy.values[p], syn.params[p]).unwrap();
        }
        s += "};\n";
    }
    for f in fns {
        writeln!(s, "\n{} {{", signature(f)).unwrap();
        // Every argument is used or marked so (-Wunused-parameter).
        s += "    (void)q;\n";
        if f.velocities {
            s += "    (void)qd;\n";
        }
        if !used.is_empty() {
            s += "    (void)p;\n";
        }
        let (uq, uqd) = used_coordinates(&f.entries);
        for i in uq {
            writeln!(s, "    const double q_{i} = q[{i}];").unwrap();
        }
        for i in uqd {
            writeln!(s, "    const double qd_{i} = qd[{i}];").unwrap();
        }
        let (pre, codes) = body(f, syn, "const double ", ";");
        s += &pre;
        match f.shape {
            Shape::Scalar => writeln!(s, "    return {};", codes[0]).unwrap(),
            Shape::Vector(_) => {
                for (i, e) in codes.iter().enumerate() {
                    writeln!(s, "    out[{i}] = {e};").unwrap();
                }
            }
            Shape::Matrix(r, cols) => {
                for i in 0..r {
                    for j in 0..cols {
                        if f.symmetric && j < i {
                            writeln!(s, "    out[{}] = out[{}];", i * cols + j, j * cols + i)
                                .unwrap();
                        } else {
                            writeln!(s, "    out[{}] = {};", i * cols + j, codes[i * cols + j])
                                .unwrap();
                        }
                    }
                }
            }
        }
        s += "}\n";
    }
    Emitted {
        main: s,
        header: Some(h),
        header_name: Some(header_name),
    }
}

fn sympy(
    fns: &[Function],
    syn: &Syntax,
    header: &Header,
    used: &[usize],
    sy: &crate::Symbols,
    n: usize,
) -> String {
    let mut s = String::from("\"\"\"\n");
    s += &header.with("");
    s += "\nThe sympy matrices of the closed form, named as the functions of the other languages
(mass_matrix, coriolis, gravity, nle, kinetic_energy, potential_energy, fk, jacobian);
q and qd are the coordinate and rate symbols, PARAMETERS maps each parameter symbol to
its value; matrices() returns all of them in a dict.\n\"\"\"\n\nimport sympy\n\n";
    writeln!(s, "q = sympy.symbols(\"q1:{}\", real=True)", n + 1).unwrap();
    writeln!(s, "qd = sympy.symbols(\"qd1:{}\", real=True)", n + 1).unwrap();
    if !used.is_empty() {
        let names: Vec<&str> = used.iter().map(|&p| syn.params[p].as_str()).collect();
        writeln!(
            s,
            "{}{} = sympy.symbols(\"{}\", positive=True)",
            names.join(", "),
            if names.len() == 1 { "," } else { "" },
            names.join(" ")
        )
        .unwrap();
    }
    writeln!(s, "PARAMETERS = {{{}}}", parameter_items(used, syn, sy, "")).unwrap();
    for f in fns {
        writeln!(s, "\n# {}.", f.doc).unwrap();
        let codes: Vec<String> = f
            .entries
            .iter()
            .map(|e| entry_code_inline(e, syn))
            .collect();
        let v = f.name;
        match f.shape {
            Shape::Scalar => writeln!(s, "{v} = {}", codes[0]).unwrap(),
            Shape::Vector(_) => writeln!(s, "{v} = sympy.Matrix([{}])", codes.join(", ")).unwrap(),
            Shape::Matrix(r, c) => {
                writeln!(s, "{v} = sympy.Matrix([").unwrap();
                for i in 0..r {
                    writeln!(s, "    [{}],", codes[i * c..(i + 1) * c].join(", ")).unwrap();
                }
                s += "])\n";
            }
        }
    }
    s += "\n\ndef matrices():\n    \"\"\"The closed form as sympy objects: a dict of the eight quantities (named as the\n    functions of the other languages), the symbols q and qd, and the parameter values.\"\"\"\n    return {\n";
    for f in fns {
        writeln!(s, "        \"{0}\": {0},", f.name).unwrap();
    }
    s += "        \"q\": q,\n        \"qd\": qd,\n        \"parameters\": PARAMETERS,\n    }\n";
    s
}

/// An entry with `sympy.sin(…)` written in place (sympy shares subexpressions itself).
fn entry_code_inline(e: &Expr, syn: &Syntax) -> String {
    entry_code(e, syn, &|t: &Trig| syn.trig(t.sin, &syn.angle(&t.angle)))
}

fn json(
    cf: &ClosedForm,
    frame: &FramePose,
    fns: &[Function],
    used: &[usize],
    syn: &Syntax,
    opts: &EmitOptions<'_>,
) -> String {
    use serde_json::{Value, json};
    let sy = &cf.system.symbols;
    let n = cf.system.n;
    let tree = |e: &Expr| expr_json(e, syn);
    let mut doc = serde_json::Map::new();
    doc.insert("format".into(), json!("urdyn closed form"));
    doc.insert("version".into(), json!(1));
    doc.insert("robot".into(), json!(opts.robot));
    doc.insert("source".into(), json!(opts.source));
    doc.insert("urdyn".into(), json!(env!("CARGO_PKG_VERSION")));
    let plane = &cf.system.plane;
    let zeros = vec![0.0; n];
    doc.insert(
        "plane".into(),
        json!({
            "description": plane.describe(),
            "axes": plane.axis_names,
            "e1": [plane.axes[0].x, plane.axes[0].y, plane.axes[0].z],
            "e2": [plane.axes[1].x, plane.axes[1].y, plane.axes[1].z],
            "normal": [plane.normal.x, plane.normal.y, plane.normal.z],
            "gravity": [cf.system.gravity[0].eval(&sy.values, &zeros, &zeros), cf.system.gravity[1].eval(&sy.values, &zeros, &zeros)],
            "gravity_normal": cf.system.gravity_normal,
        }),
    );
    doc.insert(
        "coordinates".into(),
        Value::Array(
            cf.system
                .coordinates
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    json!({"symbol": format!("q{}", i + 1), "rate": format!("qd{}", i + 1), "joint": c.joint, "coordinate": c.label, "unit": c.unit, "meaning": c.meaning})
                })
                .collect(),
        ),
    );
    doc.insert(
        "parameters".into(),
        Value::Array(
            used.iter()
                .map(|&p| json!({"symbol": syn.params[p], "value": sy.values[p], "meaning": sy.descriptions[p]}))
                .collect(),
        ),
    );
    doc.insert("frame".into(), json!(frame.name));
    for f in fns {
        let v = match f.shape {
            Shape::Scalar => tree(&f.entries[0]),
            Shape::Vector(_) => Value::Array(f.entries.iter().map(tree).collect()),
            Shape::Matrix(r, c) => Value::Array(
                (0..r)
                    .map(|i| Value::Array(f.entries[i * c..(i + 1) * c].iter().map(tree).collect()))
                    .collect(),
            ),
        };
        doc.insert(f.name.into(), v);
    }
    let mut out =
        serde_json::to_string_pretty(&Value::Object(doc)).expect("JSON of finite numbers");
    out.push('\n');
    out
}

/// An expression as a JSON tree (grammar in `docs/planar.md`): a number, `["rational", p, q]`,
/// a symbol (`"q1"`, `"qd1"`, a parameter), `["+", …]`, `["*", …]`, `["pow", e, k]`,
/// `["sin", e]`, `["cos", e]`.
fn expr_json(e: &Expr, syn: &Syntax) -> serde_json::Value {
    use serde_json::{Value, json};
    let number = |c: f64| match exact_fraction(c) {
        Some((p, 1)) => json!(p),
        Some((p, q)) => json!(["rational", p, q]),
        None => json!(c),
    };
    let pow = |v: Value, k: u32| if k == 1 { v } else { json!(["pow", v, k]) };
    let terms: Vec<Value> = e
        .terms()
        .map(|(m, c)| {
            let mut f = Vec::new();
            if c != 1.0 {
                f.push(number(c));
            }
            for &(p, k) in &m.params {
                f.push(pow(json!(syn.params[p]), k as u32));
            }
            if let Some(t) = &m.trig {
                let parts: Vec<Value> = t
                    .angle
                    .iter()
                    .enumerate()
                    .filter(|(_, k)| **k != 0)
                    .map(|(i, &k)| {
                        let q = json!(format!("q{}", i + 1));
                        if k == 1 { q } else { json!(["*", k, q]) }
                    })
                    .collect();
                let arg = if parts.len() == 1 {
                    parts.into_iter().next().unwrap()
                } else {
                    let mut v = vec![json!("+")];
                    v.extend(parts);
                    Value::Array(v)
                };
                f.push(json!([if t.sin { "sin" } else { "cos" }, arg]));
            }
            for (i, &k) in m.q.iter().enumerate().filter(|(_, k)| **k > 0) {
                f.push(pow(json!(format!("q{}", i + 1)), k));
            }
            for (i, &k) in m.qd.iter().enumerate().filter(|(_, k)| **k > 0) {
                f.push(pow(json!(format!("qd{}", i + 1)), k));
            }
            match f.len() {
                0 => number(c),
                1 => f.pop().unwrap(),
                _ => {
                    let mut v = vec![json!("*")];
                    v.extend(f);
                    Value::Array(v)
                }
            }
        })
        .collect();
    match terms.len() {
        0 => json!(0),
        1 => terms.into_iter().next().unwrap(),
        _ => {
            let mut v = vec![json!("+")];
            v.extend(terms);
            Value::Array(v)
        }
    }
}
