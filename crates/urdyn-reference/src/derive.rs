//! The closed form of a [`PlanarSystem`], derived from its Lagrangian `L = T − V`:
//!
//! * body kinematics: `θ_b = θ_λ + ψ_b + sᵢqᵢ` (revolute), origin `o_b = o_λ + R(θ_λ) t_b`
//!   (`+ R(θ_λ + ψ_b) d qᵢ` for a prismatic joint), centre of mass `c_b = o_b + R(θ_b) r_b`;
//! * `T = Σ_b ½ m_b |ċ_b|² + ½ I_b θ̇_b²`, `M_jk = ∂²T/∂q̇_j∂q̇_k`;
//! * `V = −Σ_b m_b gᵀ c_b` (world positions: the in-plane part plus the constant height `h_b` of
//!   each centre of mass along `n` times gravity's normal component), `g(q) = ∂V/∂q`;
//! * Christoffel `C_ij = Σ_k ½(∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k`, `h = C q̇ + g`;
//! * frame poses `(a, b, φ)` and the task Jacobian `J = ∂(a, b, φ)/∂q` (eq. (10) of the paper).

use crate::expr::Expr;
use crate::planar::{PlanarJoint, PlanarSystem};

/// Pose `(a, b, φ)` of a frame and its Jacobian rows.
#[derive(Clone, Debug, PartialEq)]
pub struct FramePose {
    /// Link name.
    pub name: String,
    /// `[a, b, φ]`: world x, y (m) and orientation about z (rad).
    pub pose: [Expr; 3],
    /// `J[r][k] = ∂pose_r/∂q_k`.
    pub jacobian: [Vec<Expr>; 3],
}

/// Closed-form dynamics of a planar system.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedForm {
    /// The system it was derived from (parameters, names).
    pub system: PlanarSystem,
    /// Kinetic energy `T(q, q̇)`.
    pub kinetic_energy: Expr,
    /// Potential energy `V(q)`.
    pub potential_energy: Expr,
    /// `M(q)`, n × n.
    pub mass_matrix: Vec<Vec<Expr>>,
    /// Christoffel `C(q, q̇)`, n × n.
    pub coriolis: Vec<Vec<Expr>>,
    /// `g(q) = ∂V/∂q`.
    pub gravity: Vec<Expr>,
    /// `h = C q̇ + g`.
    pub nle: Vec<Expr>,
    /// Every frame's pose and Jacobian.
    pub frames: Vec<FramePose>,
}

impl ClosedForm {
    /// The first quantity with a coefficient that is not finite (`"M12"`, `"g1"`, `"FK of
    /// 'tool'"`, …), or `None`: a closed form to print or evaluate has none.
    pub fn non_finite(&self) -> Option<String> {
        let n = self.mass_matrix.len();
        for i in 0..n {
            for j in 0..n {
                if !self.mass_matrix[i][j].is_finite() {
                    return Some(format!("M{}{}", i + 1, j + 1));
                }
                if !self.coriolis[i][j].is_finite() {
                    return Some(format!("C{}{}", i + 1, j + 1));
                }
            }
            if !self.gravity[i].is_finite() {
                return Some(format!("g{}", i + 1));
            }
            if !self.nle[i].is_finite() {
                return Some(format!("h{}", i + 1));
            }
        }
        if !self.kinetic_energy.is_finite() || !self.potential_energy.is_finite() {
            return Some("T or V".into());
        }
        self.frames
            .iter()
            .find(|f| {
                f.pose.iter().any(|e| !e.is_finite())
                    || f.jacobian.iter().flatten().any(|e| !e.is_finite())
            })
            .map(|f| format!("FK and J of '{}'", f.name))
    }
}

type Planar = ([Expr; 2], Vec<i32>, f64); // origin, angle coefficients, angle offset

fn rotate(v: &[Expr; 2], angle: &[i32], offset: f64) -> [Expr; 2] {
    let (c, s) = (Expr::cos(angle, offset), Expr::sin(angle, offset));
    [&(&v[0] * &c) - &(&v[1] * &s), &(&v[0] * &s) + &(&v[1] * &c)]
}

fn add2(a: &[Expr; 2], b: &[Expr; 2]) -> [Expr; 2] {
    [&a[0] + &b[0], &a[1] + &b[1]]
}

fn angle_expr(n: usize, angle: &[i32], offset: f64) -> Expr {
    let mut e = Expr::constant(n, offset);
    for (i, k) in angle.iter().enumerate() {
        if *k != 0 {
            e = e + Expr::q(n, i).scale(*k as f64);
        }
    }
    e
}

/// Derives the closed form. `prune` drops round-off terms (use for numeric parameters).
pub fn derive(system: &PlanarSystem, prune: bool) -> ClosedForm {
    let n = system.n;
    let tidy = |e: Expr| if prune { e.prune(1e-13) } else { e };
    let mut state: Vec<Planar> = Vec::with_capacity(system.bodies.len());
    let base: Planar = ([Expr::zero(n), Expr::zero(n)], vec![0; n], 0.0);
    let mut t = Expr::zero(n);
    let mut v = Expr::zero(n);
    for b in &system.bodies {
        let parent = b.parent.map_or(&base, |p| &state[p]);
        let joint_origin = add2(&parent.0, &rotate(&b.translation, &parent.1, parent.2));
        let joint_offset = parent.2 + b.offset_angle;
        let (origin, angle) = match &b.joint {
            PlanarJoint::Revolute { coord, coefficient } => {
                let mut a = parent.1.clone();
                a[*coord] += coefficient;
                (joint_origin, a)
            }
            PlanarJoint::Planar {
                coords,
                dir_x,
                dir_y,
                sign,
            } => {
                let (qx, qy) = (Expr::q(n, coords[0]), Expr::q(n, coords[1]));
                let d = [
                    &qx.scale(dir_x[0]) + &qy.scale(dir_y[0]),
                    &qx.scale(dir_x[1]) + &qy.scale(dir_y[1]),
                ];
                let mut a = parent.1.clone();
                a[coords[2]] += sign;
                (add2(&joint_origin, &rotate(&d, &parent.1, joint_offset)), a)
            }
            PlanarJoint::Prismatic { coord, dir } => {
                let d = [
                    Expr::q(n, *coord).scale(dir[0]),
                    Expr::q(n, *coord).scale(dir[1]),
                ];
                (
                    add2(&joint_origin, &rotate(&d, &parent.1, joint_offset)),
                    parent.1.clone(),
                )
            }
        };
        let com = add2(&origin, &rotate(&b.com, &angle, joint_offset));
        let vel = [com[0].time_derivative(), com[1].time_derivative()];
        let omega = angle_expr(n, &angle, joint_offset).time_derivative();
        let speed2 = &(&vel[0] * &vel[0]) + &(&vel[1] * &vel[1]);
        t = t + (&b.mass * &speed2).scale(0.5) + (&b.inertia * &(&omega * &omega)).scale(0.5);
        let gc = &(&system.gravity[0] * &com[0]) + &(&system.gravity[1] * &com[1]);
        v = v - &b.mass * &gc;
        // Gravity along the normal: a constant, so that V is the model's potential energy.
        v = v - b.mass.scale(system.gravity_normal * b.normal_offset);
        state.push((origin, angle, joint_offset));
    }
    // T and V are not pruned as wholes: a term is round-off only next to the terms of the same
    // entry (a 1e8 m link's 1e16 q̇₁² must not prune the 1.25 q̇₂² of M22), so each entry of
    // M, g, C, h, FK and J is pruned on its own.
    let mass_matrix: Vec<Vec<Expr>> = (0..n)
        .map(|j| (0..n).map(|k| tidy(t.diff_qd(j).diff_qd(k))).collect())
        .collect();
    let gravity: Vec<Expr> = (0..n).map(|i| tidy(v.diff_q(i))).collect();
    let dm: Vec<Vec<Vec<Expr>>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| (0..n).map(|k| mass_matrix[i][j].diff_q(k)).collect())
                .collect()
        })
        .collect();
    let coriolis: Vec<Vec<Expr>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let mut c = Expr::zero(n);
                    for k in 0..n {
                        let gamma = &(&dm[i][j][k] + &dm[i][k][j]) - &dm[j][k][i];
                        c = c + (&gamma * &Expr::qd(n, k)).scale(0.5);
                    }
                    tidy(c)
                })
                .collect()
        })
        .collect();
    let nle: Vec<Expr> = (0..n)
        .map(|i| {
            let mut h = gravity[i].clone();
            for j in 0..n {
                h = h + &coriolis[i][j] * &Expr::qd(n, j);
            }
            tidy(h)
        })
        .collect();
    let frames = system
        .frames
        .iter()
        .map(|f| {
            let body = f.body.map_or(&base, |b| &state[b]);
            let p = add2(&body.0, &rotate(&f.position, &body.1, body.2));
            let phi = angle_expr(n, &body.1, body.2 + f.offset_angle);
            let pose = [tidy(p[0].clone()), tidy(p[1].clone()), phi];
            let jacobian = [0, 1, 2].map(|r| (0..n).map(|k| tidy(pose[r].diff_q(k))).collect());
            FramePose {
                name: f.name.clone(),
                pose,
                jacobian,
            }
        })
        .collect();
    ClosedForm {
        system: system.clone(),
        kinetic_energy: t,
        potential_energy: v,
        mass_matrix,
        coriolis,
        gravity,
        nle,
        frames,
    }
}

/// How [`ClosedForm::render_with`] writes the equations.
#[derive(Clone, Copy, Debug)]
pub struct RenderOptions<'a> {
    /// Plain text or LaTeX.
    pub style: crate::Style,
    /// Significant digits of numeric coefficients and values (`None`: every digit, the
    /// shortest decimal that reads back as the same `f64`).
    pub digits: Option<u32>,
    /// The frame whose pose and task Jacobian are shown (`None`: [`ClosedForm::tip`]).
    pub frame: Option<&'a str>,
    /// Lines shown first (plain words, as the headings).
    pub title: &'a [String],
}

impl Default for RenderOptions<'_> {
    fn default() -> Self {
        Self {
            style: crate::Style::Text,
            digits: None,
            frame: None,
            title: &[],
        }
    }
}

impl ClosedForm {
    /// The frame shown by default: the last link frame (the `tool` of the paper's arms).
    pub fn tip(&self) -> Option<&FramePose> {
        self.frames
            .iter()
            .find(|f| f.name == "tool")
            .or(self.frames.last())
    }

    /// The pose and Jacobian of frame `name` (`None`: [`tip`](Self::tip)); `None` when there
    /// is no such link frame.
    pub fn frame(&self, name: Option<&str>) -> Option<&FramePose> {
        match name {
            None => self.tip(),
            Some(n) => self.frames.iter().find(|f| f.name == n),
        }
    }

    /// Renders the equations in `style` with every digit (see [`render_with`](Self::render_with)).
    pub fn render(&self, style: crate::Style) -> String {
        self.render_with(&RenderOptions {
            style,
            ..RenderOptions::default()
        })
    }

    /// Renders the equations: the plane and gravity, what every coordinate is, pose and task
    /// Jacobian of the chosen frame, then M, C, g and the parameter values. Plain text is one
    /// equation per line under section headings (ending in `:`); LaTeX is one complete
    /// `align*` environment with the title and headings as `\text{…}` rows.
    pub fn render_with(&self, opts: &RenderOptions<'_>) -> String {
        use crate::render::{format_number, render_digits};
        let style = opts.style;
        let digits = opts.digits;
        let title = opts.title;
        let render = |e: &Expr, sy: &crate::Symbols, style| render_digits(e, sy, style, digits);
        let format_value = |v: f64| format_number(v, style, digits);
        let latex = style == crate::Style::Latex;
        let sy = &self.system.symbols;
        let plane = &self.system.plane;
        let n = self.system.n;
        let sub = |i: usize, j: Option<usize>| -> String {
            let digits = match j {
                None => format!("{}", i + 1),
                Some(j) if n >= 10 => format!("{},{}", i + 1, j + 1),
                Some(j) => format!("{}{}", i + 1, j + 1),
            };
            if latex {
                format!("_{{{digits}}}")
            } else {
                digits
            }
        };
        // Lines: (heading?, text).
        let mut lines: Vec<(bool, String)> = Vec::new();
        let head = |lines: &mut Vec<(bool, String)>, t: String| lines.push((true, t));
        let eq = |lhs: String, rhs: String| {
            if latex {
                format!("{lhs} &= {rhs}")
            } else {
                format!("  {lhs} = {rhs}")
            }
        };
        let [g1, g2] = [0, 1].map(|k| {
            format_value(self.system.gravity[k].eval(&sy.values, &vec![0.0; n], &vec![0.0; n]))
        });
        head(
            &mut lines,
            format!(
                "motion in {}; gravity in the plane ({}, {}) = ({g1}, {g2}) m/s²{}",
                plane.describe(),
                plane.axis_names[0],
                plane.axis_names[1],
                if self.system.gravity_normal.abs() > 0.0 {
                    format!(
                        "; its component along the normal ({} m/s²) does no work",
                        format_value(self.system.gravity_normal)
                    )
                } else {
                    String::new()
                }
            ),
        );
        if n > 0 {
            head(
                &mut lines,
                if self
                    .system
                    .bodies
                    .iter()
                    .any(|b| matches!(b.joint, PlanarJoint::Planar { .. }))
                {
                    "coordinates (the equations are in their rates q̇; for a planar joint urdyn's velocity is the child-frame [vx, vy, ω], with [q̇x, q̇y] = Rot(qθ) [vx, vy] and q̇θ = ω)".to_string()
                } else {
                    "coordinates".to_string()
                },
            );
            for (i, c) in self.system.coordinates.iter().enumerate() {
                lines.push((
                    false,
                    if latex {
                        format!("q{} &: \\text{{{}}}", sub(i, None), latex_text(&c.meaning))
                    } else {
                        format!(
                            "  q{}: {}",
                            crate::render::subscript(&(i + 1).to_string()),
                            c.meaning
                        )
                    },
                ));
            }
        }
        // With symbols, which body each subscript is (the parameter list says it again).
        if !sy.text.is_empty() && !self.system.bodies.is_empty() {
            let list: Vec<String> = self
                .system
                .bodies
                .iter()
                .enumerate()
                .map(|(i, b)| format!("{} '{}'", i + 1, urdyn_model::one_line(&b.name)))
                .collect();
            head(
                &mut lines,
                format!(
                    "bodies (the subscripts of the parameters): {}",
                    list.join(", ")
                ),
            );
        }
        if let Some(tip) = self.frame(opts.frame) {
            let [a, b] = plane.axis_names;
            let phi = if latex { "\\phi" } else { "φ" };
            head(
                &mut lines,
                format!(
                    "forward kinematics of frame '{}': position ({a}, {b}) in the plane and angle φ about the normal",
                    urdyn_model::one_line(&tip.name)
                ),
            );
            for (r, name) in [a, b, phi].into_iter().enumerate() {
                lines.push((false, eq(name.to_string(), render(&tip.pose[r], sy, style))));
            }
            head(
                &mut lines,
                format!(
                    "task Jacobian J = ∂({a}, {b}, φ)/∂q of frame '{}'",
                    urdyn_model::one_line(&tip.name)
                ),
            );
            for r in 0..3 {
                for k in 0..n {
                    lines.push((
                        false,
                        eq(
                            format!("J{}", sub(r, Some(k))),
                            render(&tip.jacobian[r][k], sy, style),
                        ),
                    ));
                }
            }
        }
        head(
            &mut lines,
            "mass matrix M(q) (symmetric; upper triangle)".into(),
        );
        for i in 0..n {
            for j in i..n {
                lines.push((
                    false,
                    eq(
                        format!("M{}", sub(i, Some(j))),
                        render(&self.mass_matrix[i][j], sy, style),
                    ),
                ));
            }
        }
        head(
            &mut lines,
            "Coriolis matrix C(q, q̇) (Christoffel symbols of the first kind, Ṁ = C + Cᵀ)".into(),
        );
        for i in 0..n {
            for j in 0..n {
                lines.push((
                    false,
                    eq(
                        format!("C{}", sub(i, Some(j))),
                        render(&self.coriolis[i][j], sy, style),
                    ),
                ));
            }
        }
        head(
            &mut lines,
            "gravity torques g(q) = ∂V/∂q (M q̈ + C q̇ + g = τ)".into(),
        );
        for i in 0..n {
            lines.push((
                false,
                eq(
                    format!("g{}", sub(i, None)),
                    render(&self.gravity[i], sy, style),
                ),
            ));
        }
        // Parameters that appear in what is shown (a cart's moment of inertia does not).
        let mut used = vec![false; sy.text.len()];
        let shown = self
            .frame(opts.frame)
            .into_iter()
            .flat_map(|t| t.pose.iter().chain(t.jacobian.iter().flatten()))
            .chain(self.mass_matrix.iter().flatten())
            .chain(self.coriolis.iter().flatten())
            .chain(self.gravity.iter());
        for e in shown {
            for (m, _) in e.terms() {
                for &(p, _) in &m.params {
                    used[p] = true;
                }
            }
        }
        if used.iter().any(|u| *u) {
            head(&mut lines, "parameters".into());
            for (i, t) in sy.text.iter().enumerate().filter(|(i, _)| used[*i]) {
                let name = if latex {
                    sy.latex[i].clone()
                } else {
                    t.clone()
                };
                let what = &sy.descriptions[i];
                let value = format_value(sy.values[i]);
                lines.push((
                    false,
                    if latex {
                        format!("{name} &= {value} && \\text{{{}}}", latex_text(what))
                    } else if what.is_empty() {
                        format!("  {name} = {value}")
                    } else {
                        format!("  {name} = {value}  ({what})")
                    },
                ));
            }
        }
        if latex {
            let text_row = |t: &str| format!("&\\text{{{}}}", latex_text(t));
            let body: Vec<String> = title
                .iter()
                .map(|t| text_row(t))
                .chain(
                    lines
                        .into_iter()
                        .map(|(h, t)| if h { text_row(&t) } else { t }),
                )
                .collect();
            format!(
                "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
                body.join(" \\\\\n")
            )
        } else {
            let mut s = String::new();
            for t in title {
                s += t;
                s.push('\n');
            }
            for (h, t) in lines {
                s += &t;
                if h {
                    s.push(':');
                }
                s.push('\n');
            }
            s
        }
    }
}

/// Plain words for `\text{…}`: Unicode symbols of the headings spelled in LaTeX (math in
/// `$…$`), LaTeX's special characters escaped, so any link or joint name is safe.
fn latex_text(t: &str) -> String {
    let mut s = String::new();
    let mut chars = t.chars().peekable();
    while let Some(ch) = chars.next() {
        // A letter with a combining dot (U+0307) or diaeresis (U+0308) above: q̇, q̈.
        let accent = match chars.peek() {
            Some('\u{307}') => Some("dot"),
            Some('\u{308}') => Some("ddot"),
            _ => None,
        };
        if let Some(accent) = accent
            && ch.is_ascii_alphabetic()
        {
            chars.next();
            s += &format!("$\\{accent}{{{ch}}}$");
            continue;
        }
        match ch {
            'Ṁ' => s += "$\\dot{M}$",
            'φ' => s += "$\\phi$",
            'τ' => s += "$\\tau$",
            'θ' => s += "$\\theta$",
            'ω' => s += "$\\omega$",
            '∂' => s += "$\\partial$",
            'ᵀ' => s += "$^T$",
            '−' => s += "$-$",
            '²' => s += "$^2$",
            '·' => s += "$\\cdot$",
            '\\' => s += "\\textbackslash{}",
            '~' => s += "\\textasciitilde{}",
            '^' => s += "\\textasciicircum{}",
            '_' | '&' | '%' | '#' | '$' | '{' | '}' => {
                s.push('\\');
                s.push(ch)
            }
            _ => s.push(ch),
        }
    }
    s
}
