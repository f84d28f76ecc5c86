//! The statements of one generated function, in C99 or Rust: each node one assignment to a
//! fresh variable (`v17`), in recording order (a body's quantities together, as the recursion
//! computed them: the order that keeps live values few), each output stored as soon as its
//! node is computed.

use crate::Function;
use crate::trace::Op;
use std::fmt::Write;

/// The language of the statements.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Dialect {
    C,
    Rust,
}

/// A number as a literal of `dialect` (parenthesised when negative).
pub(crate) fn literal(x: f64, dialect: Dialect) -> String {
    let s = if x.is_nan() {
        match dialect {
            Dialect::C => "NAN".to_string(),
            Dialect::Rust => "f64::NAN".to_string(),
        }
    } else if x.is_infinite() {
        match dialect {
            Dialect::C => "INFINITY".to_string(),
            Dialect::Rust => "f64::INFINITY".to_string(),
        }
    } else {
        // Shortest representation that reads back to the same `f64` (`1e-12`, `0.5`, `2.0`).
        format!("{x:?}")
    };
    if x.is_sign_negative() {
        format!("(-{})", s.trim_start_matches('-'))
    } else {
        s
    }
}

/// The sine/cosine kernel of urdyn's `f64` path (`urdyn_spatial::SIN_COS_KERNEL`: Cody–Waite
/// reduction by π/2, Cephes' polynomials, branch-free) as a function `sin_cos_kernel` of
/// `dialect`, with the C library's (Rust: `f64`'s) `sin`/`cos` beyond
/// [`urdyn_spatial::VECTOR_TRIG_BOUND`] and for NaN: generated code then takes the same sines
/// and cosines as the generic path, bit for bit, at about a third of the C library's cost.
pub(crate) fn sin_cos_kernel(dialect: Dialect) -> String {
    let k = urdyn_spatial::SIN_COS_KERNEL;
    let l = |x: f64| literal(x, dialect);
    let horner = |p: &[f64; 6]| {
        let mut e = l(p[0]);
        for &c in &p[1..] {
            e = format!("({e} * r2 + {})", l(c));
        }
        e
    };
    let (ps, pc) = (horner(&k.sin), horner(&k.cos));
    let (p1, p2, p3, round) = (l(k.pio2[0]), l(k.pio2[1]), l(k.pio2[2]), l(k.round));
    let bound = l(urdyn_spatial::VECTOR_TRIG_BOUND);
    let two_pi = l(std::f64::consts::FRAC_2_PI);
    match dialect {
        Dialect::C => format!(
            "static inline void sin_cos_kernel(double x, double *s_out, double *c_out)\n{{\n    if (!(fabs(x) <= {bound})) {{\n        *s_out = sin(x);\n        *c_out = cos(x);\n        return;\n    }}\n    const double a = fabs(x);\n    const double shifted = a * {two_pi} + {round};\n    uint64_t quadrant, xbits;\n    memcpy(&quadrant, &shifted, sizeof quadrant);\n    memcpy(&xbits, &x, sizeof xbits);\n    const double q = shifted - {round};\n    const double r = ((a - q * {p1}) - q * {p2}) - q * {p3};\n    const double r2 = r * r;\n    const double ps = {ps};\n    const double pc = {pc};\n    double s = r + r * r2 * ps;\n    double c = (1.0 - 0.5 * r2) + r2 * r2 * pc;\n    if (quadrant & 1) {{\n        const double t = s;\n        s = c;\n        c = t;\n    }}\n    uint64_t sb, cb;\n    memcpy(&sb, &s, sizeof sb);\n    memcpy(&cb, &c, sizeof cb);\n    sb ^= ((quadrant & 2) << 62) ^ (xbits & ((uint64_t)1 << 63));\n    cb ^= ((quadrant + 1) & 2) << 62;\n    memcpy(s_out, &sb, sizeof sb);\n    memcpy(c_out, &cb, sizeof cb);\n}}\n"
        ),
        Dialect::Rust => format!(
            "#[inline(always)]\n#[allow(dead_code)]\nfn sin_cos_kernel(x: f64) -> (f64, f64) {{\n    if !(x.abs() <= {bound}) {{\n        return x.sin_cos();\n    }}\n    let a = x.abs();\n    let shifted = a * {two_pi} + {round};\n    let quadrant = shifted.to_bits();\n    let q = shifted - {round};\n    let r = ((a - q * {p1}) - q * {p2}) - q * {p3};\n    let r2 = r * r;\n    let ps = {ps};\n    let pc = {pc};\n    let s = r + r * r2 * ps;\n    let c = (1.0 - 0.5 * r2) + r2 * r2 * pc;\n    let (s, c) = if quadrant & 1 != 0 {{ (c, s) }} else {{ (s, c) }};\n    let sin_sign = ((quadrant & 2) << 62) ^ (x.to_bits() & (1 << 63));\n    let cos_sign = ((quadrant + 1) & 2) << 62;\n    (f64::from_bits(s.to_bits() ^ sin_sign), f64::from_bits(c.to_bits() ^ cos_sign))\n}}\n"
        ),
    }
}

/// The test the generic path makes of the quaternion at `q[i..i + 4]`: `(n2, test)`, the
/// expression of `|q|²` (summed in the generic path's order) and the condition on a variable
/// `n2` holding it that passes when `|q|²` is within `[(1 − 10⁻³)², (1 + 10⁻³)²]`. The same
/// text in C and Rust.
pub(crate) fn unit_quaternion_test(i: usize, dialect: Dialect) -> (String, String) {
    let (lo, hi) = ((1.0 - 1e-3) * (1.0 - 1e-3), (1.0 + 1e-3) * (1.0 + 1e-3));
    let n2 = (i..i + 4)
        .map(|k| format!("q[{k}] * q[{k}]"))
        .collect::<Vec<_>>()
        .join(" + ");
    let test = format!(
        "n2 >= {} && n2 <= {}",
        literal(lo, dialect),
        literal(hi, dialect)
    );
    (n2, test)
}

/// Where each output number goes: `(output array, index in it)`.
fn output_slots(f: &Function) -> Vec<(&'static str, usize)> {
    let mut slots = Vec::new();
    for &(name, shape) in &f.outputs {
        slots.extend((0..shape.len()).map(|k| (name, k)));
    }
    slots
}

/// The element `k` of array `name` of shape `shape` in `dialect` (`tau[3]`, `m[1][2]` in Rust's
/// nested arrays, `m[5]` in C's flat ones).
fn element(name: &str, shape: crate::Shape, k: usize, dialect: Dialect) -> String {
    use crate::Shape;
    match (dialect, shape) {
        (Dialect::C, _) | (Dialect::Rust, Shape::Vector(_)) => format!("{name}[{k}]"),
        (Dialect::Rust, Shape::Matrix(_, c)) => format!("{name}[{}][{}]", k / c, k % c),
        (Dialect::Rust, Shape::PerFrame(_, r, c)) => {
            format!("{name}[{}][{}][{}]", k / (r * c), (k / c) % r, k % c)
        }
    }
}

/// The body of `f`: the checks are the caller's; `singular` is the statement a failed pivot
/// test runs.
pub(crate) fn body(f: &Function, dialect: Dialect, singular: &str, indent: &str) -> String {
    let g = &f.graph;
    // The array and index of each input number.
    let mut input_ref = Vec::with_capacity(g.inputs);
    for &(name, n) in &f.inputs {
        input_ref.extend((0..n).map(|k| format!("{name}[{k}]")));
    }
    let shapes: std::collections::HashMap<&str, crate::Shape> = f.outputs.iter().copied().collect();
    let slots = output_slots(f);
    // The outputs each node is stored into.
    let mut stores: Vec<Vec<usize>> = vec![Vec::new(); g.ops.len()];
    for (j, &node) in g.outputs.iter().enumerate() {
        stores[node as usize].push(j);
    }
    let operand = |a: u32| -> String {
        match g.ops[a as usize] {
            Op::Const(bits) => literal(f64::from_bits(bits), dialect),
            Op::Input(k) => input_ref[k as usize].clone(),
            _ => format!("v{a}"),
        }
    };
    // For sin/cos: the node of the other function of the same argument, if it is live.
    let mut sin_of = std::collections::HashMap::new();
    let mut cos_of = std::collections::HashMap::new();
    for (k, op) in g.ops.iter().enumerate() {
        match *op {
            Op::Sin(a) => {
                sin_of.insert(a, k);
            }
            Op::Cos(a) => {
                cos_of.insert(a, k);
            }
            _ => {}
        }
    }
    // C declares each value where it is computed. Rust declares them all in one `let` at the
    // top and assigns each once: a `let` per value opens a scope per value, and debug builds
    // (DWARF scopes, emitted recursively) overflowed rustc's stack at ~7000 nested scopes.
    let decl = match dialect {
        Dialect::C => "const double ",
        Dialect::Rust => "",
    };
    let mut out = String::new();
    if dialect == Dialect::Rust {
        let names: Vec<String> = g
            .ops
            .iter()
            .enumerate()
            .filter(|(_, op)| !matches!(op, Op::Const(_) | Op::Input(_) | Op::Guard(..)))
            .map(|(k, _)| format!("v{k}"))
            .collect();
        if !names.is_empty() {
            let _ = writeln!(
                out,
                "{indent}let ({},): ({},);",
                names.join(", "),
                vec!["f64"; names.len()].join(", ")
            );
        }
    }
    for (k, op) in g.ops.iter().enumerate() {
        let v = format!("v{k}");
        let expr = match *op {
            Op::Const(_) | Op::Input(_) => None,
            Op::Add(a, b) => Some(format!("{} + {}", operand(a), operand(b))),
            Op::Sub(a, b) => Some(format!("{} - {}", operand(a), operand(b))),
            Op::Mul(a, b) => Some(format!("{} * {}", operand(a), operand(b))),
            Op::Div(a, b) => Some(format!("{} / {}", operand(a), operand(b))),
            Op::Neg(a) => Some(format!("-{}", operand(a))),
            Op::Sqrt(a) => Some(match dialect {
                Dialect::C => format!("sqrt({})", operand(a)),
                Dialect::Rust => format!("{}.sqrt()", operand(a)),
            }),
            Op::Abs(a) => Some(match dialect {
                Dialect::C => format!("fabs({})", operand(a)),
                Dialect::Rust => format!("{}.abs()", operand(a)),
            }),
            Op::Atan2(a, b) => Some(match dialect {
                Dialect::C => format!("atan2({}, {})", operand(a), operand(b)),
                Dialect::Rust => format!("{}.atan2({})", operand(a), operand(b)),
            }),
            Op::Sin(a) | Op::Cos(a) => {
                // One kernel call per argument, at the first of its sin and cos; a dead
                // partner is a throwaway the compiler removes.
                let is_sin = matches!(op, Op::Sin(_));
                let partner = if is_sin {
                    cos_of.get(&a)
                } else {
                    sin_of.get(&a)
                };
                // The dead partner: a C temporary the compiler drops, `_` in Rust.
                let throwaway = |k: usize| match dialect {
                    Dialect::C => format!("t{k}"),
                    Dialect::Rust => "_".to_string(),
                };
                if partner.is_none_or(|&p| p > k) {
                    let (s, c) = match (is_sin, partner) {
                        (true, Some(&p)) => (v.clone(), format!("v{p}")),
                        (true, None) => (v.clone(), throwaway(k)),
                        (false, Some(&p)) => (format!("v{p}"), v.clone()),
                        (false, None) => (throwaway(k), v.clone()),
                    };
                    let _ = match dialect {
                        Dialect::C => writeln!(
                            out,
                            "{indent}double {s}, {c};\n{indent}sin_cos_kernel({}, &{s}, &{c});",
                            operand(a)
                        ),
                        Dialect::Rust => {
                            writeln!(out, "{indent}({s}, {c}) = sin_cos_kernel({});", operand(a))
                        }
                    };
                }
                None
            }
            Op::Guard(a, b, factor) => {
                let factor = f64::from_bits(factor);
                let bound = match g.ops[b as usize] {
                    Op::Const(bits) => literal(factor * f64::from_bits(bits), dialect),
                    _ => format!("{} * {}", literal(factor, dialect), operand(b)),
                };
                let _ = match dialect {
                    Dialect::C => {
                        writeln!(out, "{indent}if (!({} > {bound})) {singular}", operand(a))
                    }
                    Dialect::Rust => {
                        writeln!(
                            out,
                            "{indent}if !({} > {bound}) {{ {singular} }}",
                            operand(a)
                        )
                    }
                };
                None
            }
        };
        if let Some(e) = expr {
            let _ = writeln!(out, "{indent}{decl}{v} = {e};");
        }
        if matches!(op, Op::Const(_) | Op::Input(_)) {
            continue;
        }
        for &j in &stores[k] {
            let (name, idx) = slots[j];
            let _ = writeln!(
                out,
                "{indent}{} = {v};",
                element(name, shapes[name], idx, dialect)
            );
        }
    }
    // Outputs that are constants or inputs.
    for (j, &node) in g.outputs.iter().enumerate() {
        if matches!(g.ops[node as usize], Op::Const(_) | Op::Input(_)) {
            let (name, idx) = slots[j];
            let _ = writeln!(
                out,
                "{indent}{} = {};",
                element(name, shapes[name], idx, dialect),
                operand(node)
            );
        }
    }
    out
}
