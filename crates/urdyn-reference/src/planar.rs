//! A planar system — a tree of bodies moving in one plane — with numeric or symbolic
//! parameters, read from any planar [`Model`].
//!
//! Which models are planar, and the plane frame `P` everything here is expressed in, is
//! decided by [`MotionPlane::of`] (see [`urdyn_algorithms::plane`]): revolute axes parallel
//! to one world direction `n`, prismatic axes perpendicular to it, URDF planar joints with
//! normal `n`, mounts and frames of any orientation.
//!
//! # Reading a model into the plane
//! Each moving body gets a *plane frame*: at the body origin, aligned with `P` at the neutral
//! configuration and turned by the body's angle `θ_b = Σ kᵢqᵢ` (the revolute joints on its
//! support path, `kᵢ = ±1` as the axis is `±n`, times the mimic multiplier) away from it. In
//! it, with `R_b⁰` the body's world rotation at the neutral configuration and `Π` the
//! projection onto `(e₁, e₂)`:
//! * joint origins: `Π (o_b⁰ − o_λ⁰)`; prismatic directions `Π R_b⁰ a`;
//! * centres of mass: `Π R_b⁰ c` (the offset along `n` does no work and is dropped);
//! * moment of inertia: `nᵀ I_c n` about the centre of mass, with `I_c` rotated to the world;
//! * gravity: its in-plane part `Π g`; the component along `n` does no work.

use crate::expr::Expr;
use crate::render::Symbols;
use nalgebra::Vector3;
use thiserror::Error;
use urdyn_algorithms::{MotionPlane, NotPlanarError};
use urdyn_model::{FrameKind, JointModel, Model, MotionGeometry};

/// Why a model has no planar closed form (or no symbolic one).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NotPlanar {
    /// The model does not move in one plane.
    #[error("the model is not planar: {0}")]
    Motion(#[from] NotPlanarError),
    /// It moves in a plane but the closed form cannot express it (e.g. a revolute mimic joint
    /// with a non-integer multiplier).
    #[error("no planar closed form: {0}")]
    Structure(String),
}

/// How a body moves relative to its parent's plane frame.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanarJoint {
    /// Rotation by `coefficient · q[coord]` about `n` (`±1`, times an integer mimic
    /// multiplier).
    Revolute {
        /// Coordinate index.
        coord: usize,
        /// Integer angle coefficient.
        coefficient: i32,
    },
    /// Translation by `q[coord] · dir` (dir in the parent's plane frame; unit, times a mimic
    /// multiplier).
    Prismatic {
        /// Coordinate index.
        coord: usize,
        /// Direction in the parent's plane frame.
        dir: [f64; 2],
    },
    /// A URDF planar joint: translation `qₓ dₓ + q_y d_y` and rotation `sign · q_θ`, with
    /// `q = [qₓ, q_y, q_θ]` the joint's coordinates (in its own frame) and `dₓ`, `d_y` the
    /// joint frame's x and y axes in the parent's plane frame. urdyn's velocity for this joint
    /// is the child-frame `v = [vₓ, v_y, ω]`, related by `[q̇ₓ, q̇_y] = Rot(q_θ) [vₓ, v_y]`,
    /// `q̇_θ = ω`; the closed form is in `q̇`.
    Planar {
        /// Coordinate indices of `qₓ, q_y, q_θ`.
        coords: [usize; 3],
        /// The joint frame's x axis in the parent's plane frame.
        dir_x: [f64; 2],
        /// The joint frame's y axis in the parent's plane frame.
        dir_y: [f64; 2],
        /// ±1 as the joint's z axis is `±n`.
        sign: i32,
    },
}

/// One coordinate `qᵢ` of a planar system.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinate {
    /// The joint it belongs to.
    pub joint: String,
    /// Which of the joint's coordinates: `angle`, `position`, or `x`, `y`, `θ` of a planar joint.
    pub label: &'static str,
    /// Its unit, `rad` or `m`.
    pub unit: &'static str,
    /// One line for a reader: what it is and, for a translation, its direction in the plane.
    pub meaning: String,
}

/// One moving body of a planar system; lengths in m, masses in kg, inertias in kg·m².
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarBody {
    /// Link name.
    pub name: String,
    /// Parent body (`None` = the fixed base).
    pub parent: Option<usize>,
    /// The joint.
    pub joint: PlanarJoint,
    /// Constant rotation ψ (rad) of the joint frame about `n`, relative to the parent's plane
    /// frame (0 for systems read from a model, whose plane frames are aligned at q = 0).
    pub offset_angle: f64,
    /// Joint origin in the parent's plane frame.
    pub translation: [Expr; 2],
    /// Centre of mass in the body's plane frame.
    pub com: [Expr; 2],
    /// Mass.
    pub mass: Expr,
    /// Moment of inertia about the centre of mass, about `n`.
    pub inertia: Expr,
    /// Height of the centre of mass along `n` (m), the same at every configuration: with
    /// gravity's normal component it adds a constant to the potential energy.
    pub normal_offset: f64,
}

/// A frame attached to a body (or to the base).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarFrame {
    /// Link name.
    pub name: String,
    /// Body (`None` = base).
    pub body: Option<usize>,
    /// Angle φ (rad) of the frame relative to the body's plane frame.
    pub offset_angle: f64,
    /// Origin in the body's plane frame.
    pub position: [Expr; 2],
}

/// A planar system: bodies (parents first), frames, gravity in the plane and named parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarSystem {
    /// Number of joint coordinates.
    pub n: usize,
    /// What each coordinate `qᵢ` is.
    pub coordinates: Vec<Coordinate>,
    /// Moving bodies, parents first.
    pub bodies: Vec<PlanarBody>,
    /// Link frames.
    pub frames: Vec<PlanarFrame>,
    /// Gravity's in-plane part `[g·e₁, g·e₂]`, m/s².
    pub gravity: [Expr; 2],
    /// Gravity's component along the normal (m/s²), which does no work.
    pub gravity_normal: f64,
    /// The plane and plane frame `P` of the model.
    pub plane: MotionPlane,
    /// Named parameters with their values.
    pub symbols: Symbols,
}

/// Components below this (relative to the vector's size) are rounding, e.g. `cos(π/2)`.
const ROUNDING: f64 = 1e-13;

fn clean2(v: [f64; 2]) -> [f64; 2] {
    let s = v[0].abs().max(v[1].abs());
    v.map(|x| if x.abs() <= ROUNDING * s { 0.0 } else { x })
}

/// Planar geometry of one body, in numbers.
struct BodyGeometry {
    body: usize,
    parent: Option<usize>,
    joint: PlanarJoint,
    translation: [f64; 2],
    com: [f64; 2],
    mass: f64,
    inertia: f64,
    normal_offset: f64,
}

struct FrameGeometry {
    name: String,
    kind: FrameKind,
    body: Option<usize>,
    angle: f64,
    position: [f64; 2],
}

struct Geometry {
    plane: MotionPlane,
    bodies: Vec<BodyGeometry>,
    frames: Vec<FrameGeometry>,
    gravity: [f64; 2],
}

fn geometry(model: &Model) -> Result<Geometry, NotPlanar> {
    let plane = MotionPlane::of(model)?;
    let nb = model.nbodies();
    let x0 = &plane.neutral;
    let p2 = |v: &Vector3<f64>| clean2(plane.coordinates(v));
    let mut bodies = Vec::with_capacity(nb.saturating_sub(1));
    for b in 1..nb {
        let j = &model.joints()[b];
        let r = &x0[b].rotation;
        let k = j.coupling().multiplier;
        let joint = match j.kind().geometry() {
            MotionGeometry::Rotation(a)
            | MotionGeometry::Screw {
                axis: a,
                pitch: 0.0,
            } => {
                let s = plane.sign_along_normal(&(r * a));
                let kr = k.round();
                if (k - kr).abs() > 1e-12 || kr.abs() > 1e6 {
                    return Err(NotPlanar::Structure(format!(
                        "joint '{}' turns and mimics with multiplier {k}; the closed form needs an integer multiplier (angles are integer sums of joint angles)",
                        j.name()
                    )));
                }
                PlanarJoint::Revolute {
                    coord: j.idx_v(),
                    coefficient: s * kr as i32,
                }
            }
            MotionGeometry::Translation(a) => {
                let d = p2(&(r * a));
                PlanarJoint::Prismatic {
                    coord: j.idx_v(),
                    dir: [d[0] * k, d[1] * k],
                }
            }
            MotionGeometry::Plane { normal, axes } => PlanarJoint::Planar {
                coords: [j.idx_v(), j.idx_v() + 1, j.idx_v() + 2],
                dir_x: p2(&(r * axes[0])),
                dir_y: p2(&(r * axes[1])),
                sign: plane.sign_along_normal(&(r * normal)),
            },
            MotionGeometry::Screw { .. } | MotionGeometry::Free => {
                // MotionPlane::of refuses these before.
                return Err(NotPlanar::Structure(format!(
                    "joint '{}' ({}) leaves the plane",
                    j.name(),
                    j.kind().type_name()
                )));
            }
        };
        let parent = model.parents()[b];
        let inertia = &model.inertias()[b];
        let com = inertia.com().unwrap_or_default();
        let n_body = r.transpose() * plane.normal;
        let i_n = (n_body.transpose() * inertia.inertia_about_com() * n_body)[(0, 0)];
        bodies.push(BodyGeometry {
            body: b,
            parent: (parent != 0).then(|| parent - 1),
            joint,
            translation: p2(&(x0[b].translation - x0[parent].translation)),
            com: p2(&(r * com)),
            mass: inertia.mass,
            normal_offset: plane.normal.dot(&(x0[b].translation + r * com)),
            inertia: if i_n.abs() <= 1e-15 * inertia.mass.max(1.0) {
                0.0
            } else {
                i_n
            },
        });
    }
    let frames = model
        .link_frames()
        .map(|(_, f)| {
            let xb = &x0[f.body];
            FrameGeometry {
                name: f.name.clone(),
                kind: f.kind,
                body: (f.body != 0).then(|| f.body - 1),
                angle: plane.angle(&(xb.rotation * f.placement.rotation)),
                position: p2(&(xb.rotation * f.placement.translation)),
            }
        })
        .collect();
    let gravity = clean2(plane.gravity(model.gravity()));
    Ok(Geometry {
        plane,
        bodies,
        frames,
        gravity,
    })
}

/// What each coordinate is, from the bodies' planar joints (directions in the plane frame of
/// the joint's parent: `P` itself for a joint on the base).
fn coordinates(model: &Model, geo: &Geometry) -> Vec<Coordinate> {
    let [e1, e2] = geo.plane.axis_names;
    let num = |x: f64| crate::render::format_value(x);
    let mut out: Vec<(usize, Coordinate)> = Vec::with_capacity(model.nv());
    for b in &geo.bodies {
        let j = &model.joints()[b.body];
        if j.mimic().is_some() {
            continue;
        }
        let name = urdyn_model::one_line(j.name());
        let frame = match b.parent {
            None => format!("({e1}, {e2})"),
            Some(p) => format!(
                "the plane frame of '{}'",
                urdyn_model::one_line(&model.body_names()[geo.bodies[p].body])
            ),
        };
        let along = |d: [f64; 2]| format!("along ({}, {}) in {frame}", num(d[0]), num(d[1]));
        let turns = |k: i32| {
            let (from, to) = if k < 0 { (e2, e1) } else { (e1, e2) };
            match k.abs() {
                1 => format!("positive turns the body from {from} towards {to}"),
                k => format!("positive turns the body by {k}× it from {from} towards {to}"),
            }
        };
        // (coordinate index, label, unit, meaning) of each of the joint's coordinates.
        let of_joint: Vec<(usize, &'static str, &'static str, String)> = match &b.joint {
            PlanarJoint::Revolute { coefficient, coord } => vec![(
                *coord,
                "angle",
                "rad",
                format!("angle of '{name}' (rad; {})", turns(*coefficient)),
            )],
            PlanarJoint::Prismatic { dir, coord } => vec![(
                *coord,
                "position",
                "m",
                format!("position of '{name}' (m, {})", along(*dir)),
            )],
            PlanarJoint::Planar {
                dir_x,
                dir_y,
                sign,
                coords,
            } => vec![
                (
                    coords[0],
                    "x",
                    "m",
                    format!("x of planar joint '{name}' (m, {})", along(*dir_x)),
                ),
                (
                    coords[1],
                    "y",
                    "m",
                    format!("y of planar joint '{name}' (m, {})", along(*dir_y)),
                ),
                (
                    coords[2],
                    "θ",
                    "rad",
                    format!("θ of planar joint '{name}' (rad; {})", turns(*sign)),
                ),
            ],
        };
        out.extend(of_joint.into_iter().map(|(i, label, unit, meaning)| {
            (
                i,
                Coordinate {
                    joint: j.name().to_string(),
                    label,
                    unit,
                    meaning,
                },
            )
        }));
    }
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, c)| c).collect()
}

/// `|a − b| ≤ tol · max(|a|, |b|)`.
fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs())
}

fn norm2(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

/// A unit direction with components within 1e-12 of 0 or ±1 made exact.
fn unit(v: [f64; 2]) -> [f64; 2] {
    let l = norm2(v);
    let u = [v[0] / l, v[1] / l];
    let snap = |x: f64| {
        if x.abs() < 1e-12 {
            0.0
        } else if (x.abs() - 1.0).abs() < 1e-12 {
            x.signum()
        } else {
            x
        }
    };
    [snap(u[0]), snap(u[1])]
}

/// The unit direction of `v` when it lies along a plane axis (`(±1, 0)` or `(0, ±1)` within
/// 1e-12): a symbol times it squares to exactly the symbol squared. Other directions would
/// put `cos²α + sin²α` rounded to `1.0000000000000002` into the equations, so such vectors
/// stay numbers in the symbolic form.
fn axis_unit(v: [f64; 2]) -> Option<[f64; 2]> {
    let u = unit(v);
    (u[0] == 0.0 || u[1] == 0.0).then_some(u)
}

impl PlanarSystem {
    /// The planar system of `model` with numeric parameters from the URDF (trees, any
    /// plane, revolute, prismatic, planar and mimic joints).
    pub fn numeric(model: &Model) -> Result<PlanarSystem, NotPlanar> {
        let n = model.nv();
        let g = geometry(model)?;
        let c = |x: f64| Expr::constant(n, x);
        let c2 = |v: [f64; 2]| [c(v[0]), c(v[1])];
        let bodies = g
            .bodies
            .iter()
            .map(|b| PlanarBody {
                name: model.body_names()[b.body].clone(),
                parent: b.parent,
                joint: b.joint.clone(),
                offset_angle: 0.0,
                translation: c2(b.translation),
                com: c2(b.com),
                mass: c(b.mass),
                inertia: c(b.inertia),
                normal_offset: b.normal_offset,
            })
            .collect();
        let frames = g
            .frames
            .iter()
            .map(|f| PlanarFrame {
                name: f.name.clone(),
                body: f.body,
                offset_angle: f.angle,
                position: c2(f.position),
            })
            .collect();
        Ok(PlanarSystem {
            n,
            coordinates: coordinates(model, &g),
            bodies,
            frames,
            gravity: c2(g.gravity),
            gravity_normal: g.plane.gravity_normal(model.gravity()),
            plane: g.plane,
            symbols: Symbols::default(),
        })
    }

    /// The planar system of any planar `model` in symbols — chains and trees, in any plane,
    /// with revolute, prismatic, URDF planar and (integer) mimic joints, links along any
    /// in-plane direction. Subscripts are body numbers (1 = the first moving body in the
    /// model's order, `bodies[i − 1].name`):
    /// * `mᵢ`: mass of body i (omitted when 0);
    /// * `Lᵢ`: length of body i when it leads to one joint (the distance from its joint to
    ///   that child's joint) or, with no child, to its farthest link frame (a `tool`, a pole
    ///   tip); the direction is kept as a number (exact when it is along a plane axis);
    /// * `dᵢ`: where body i's joint sits on a parent that branches: the distance from the
    ///   parent's joint;
    /// * centre of mass: `Lᵢ` with no inertia when it is a point mass at the link end,
    ///   `Lᵢ/2` with `mᵢLᵢ²/12` for a uniform slender rod, else a distance `rᵢ` along its
    ///   direction and a moment of inertia `Iᵢ` about `n` (omitted when 0);
    /// * `g`: the magnitude of gravity's in-plane part.
    ///
    /// Joint origins of the bodies on the base (the first joint, a planar root), the axes of
    /// prismatic and planar joints, and frames not at a link end stay numeric.
    pub fn symbolic(model: &Model) -> Result<PlanarSystem, NotPlanar> {
        let n = model.nv();
        let geo = geometry(model)?;
        let s = &geo.bodies;
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); s.len()];
        for (k, b) in s.iter().enumerate() {
            if let Some(p) = b.parent {
                children[p].push(k);
            }
        }
        let tiny = |v: [f64; 2], scale: f64| norm2(v) <= 1e-12 * scale.max(1e-300);
        let scale = s
            .iter()
            .map(|b| norm2(b.translation).max(norm2(b.com)))
            .chain(geo.frames.iter().map(|f| norm2(f.position)))
            .fold(0.0, f64::max)
            .max(1e-3);
        let mut symbols = Symbols::default();
        let c = |x: f64| Expr::constant(n, x);
        let p = |i: usize| Expr::param(n, i);
        // Gravity.
        let gmag = norm2(geo.gravity);
        let gravity = if gmag == 0.0 {
            [Expr::zero(n), Expr::zero(n)]
        } else {
            let gi = symbols.add("g", None, gmag);
            symbols.describe(gi, "gravity in the plane (m/s²)");
            let d = unit(geo.gravity);
            [p(gi).scale(d[0]), p(gi).scale(d[1])]
        };
        // Masses first, so products read like the paper's (m₂L₁L₂).
        let masses: Vec<Option<usize>> = s
            .iter()
            .enumerate()
            .map(|(k, b)| {
                (b.mass != 0.0).then(|| {
                    let i = symbols.add("m", Some(k + 1), b.mass);
                    symbols.describe(
                        i,
                        &format!(
                            "mass of '{}' (kg)",
                            urdyn_model::one_line(&model.body_names()[b.body])
                        ),
                    );
                    i
                })
            })
            .collect();
        let link_name = |k: usize| urdyn_model::one_line(&model.body_names()[s[k].body]);
        // Link vectors: to the one child's joint, or to the farthest link frame of a body with
        // no child; a body that branches has none (its children get offsets dᵢ).
        let link: Vec<Option<([f64; 2], String)>> = (0..s.len())
            .map(|k| {
                let v = match children[k].as_slice() {
                    [c] => Some((
                        s[*c].translation,
                        format!("to the joint of '{}'", link_name(*c)),
                    )),
                    [] => geo
                        .frames
                        .iter()
                        .filter(|f| f.body == Some(k) && f.kind == FrameKind::Link)
                        .max_by(|a, b| norm2(a.position).total_cmp(&norm2(b.position)))
                        .map(|f| {
                            (
                                f.position,
                                format!("to its frame '{}'", urdyn_model::one_line(&f.name)),
                            )
                        }),
                    _ => None,
                };
                v.filter(|(v, _)| !tiny(*v, scale) && axis_unit(*v).is_some())
            })
            .collect();
        let lens: Vec<Option<(usize, [f64; 2])>> = link
            .iter()
            .enumerate()
            .map(|(k, v)| {
                v.as_ref().map(|(v, to)| {
                    let i = symbols.add("L", Some(k + 1), norm2(*v));
                    symbols.describe(
                        i,
                        &format!("length of '{}' from its joint {to} (m)", link_name(k)),
                    );
                    (i, unit(*v))
                })
            })
            .collect();
        // Offsets of the joints on a branching parent.
        let offsets: Vec<Option<(usize, [f64; 2])>> = (0..s.len())
            .map(|k| {
                let p = s[k].parent?;
                if children[p].len() < 2
                    || tiny(s[k].translation, scale)
                    || axis_unit(s[k].translation).is_none()
                {
                    return None;
                }
                let i = symbols.add("d", Some(k + 1), norm2(s[k].translation));
                symbols.describe(
                    i,
                    &format!(
                        "distance of the joint of '{}' from the joint of '{}' (m)",
                        link_name(k),
                        link_name(p)
                    ),
                );
                Some((i, unit(s[k].translation)))
            })
            .collect();
        let along = |li: usize, u: [f64; 2], scale: f64| {
            [p(li).scale(u[0] * scale), p(li).scale(u[1] * scale)]
        };
        let mut bodies = Vec::with_capacity(s.len());
        for (k, b) in s.iter().enumerate() {
            let name = &model.body_names()[b.body];
            let translation = match (b.parent.and_then(|p| lens[p]), offsets[k]) {
                (_, Some((di, u))) => along(di, u, 1.0),
                (Some((li, u)), None) if !tiny(b.translation, scale) => along(li, u, 1.0),
                _ => [c(b.translation[0]), c(b.translation[1])],
            };
            let zero_inertia = b.inertia.abs() <= 1e-15 * b.mass.max(1.0);
            let (com, inertia) = match masses[k] {
                None => ([Expr::zero(n), Expr::zero(n)], Expr::zero(n)),
                Some(mi) => {
                    let w = (!tiny(b.com, scale)).then(|| axis_unit(b.com));
                    let r = norm2(b.com);
                    let same_dir =
                        |u: [f64; 2], w: [f64; 2]| norm2([u[0] - w[0], u[1] - w[1]]) <= 1e-9;
                    match (w, lens[k]) {
                        (None | Some(None), _) => (
                            match w {
                                None => [Expr::zero(n), Expr::zero(n)],
                                Some(_) => [c(b.com[0]), c(b.com[1])],
                            },
                            if zero_inertia {
                                Expr::zero(n)
                            } else {
                                let ii = symbols.add("I", Some(k + 1), b.inertia);
                                symbols.describe(ii, &format!("moment of inertia of '{}' about its centre of mass (kg·m²)", link_name(k)));
                                p(ii)
                            },
                        ),
                        (Some(Some(w)), Some((li, u)))
                            if same_dir(u, w)
                                && close(r, symbols.values[li], 1e-12)
                                && zero_inertia =>
                        {
                            (along(li, u, 1.0), Expr::zero(n))
                        }
                        (Some(Some(w)), Some((li, u)))
                            if same_dir(u, w)
                                && close(r, symbols.values[li] / 2.0, 1e-12)
                                && close(
                                    b.inertia,
                                    b.mass * symbols.values[li].powi(2) / 12.0,
                                    1e-12,
                                ) =>
                        {
                            (
                                along(li, u, 0.5),
                                &(&p(mi) * &p(li)) * &p(li).scale(1.0 / 12.0),
                            )
                        }
                        (Some(Some(w)), _) => {
                            let ri = symbols.add("r", Some(k + 1), r);
                            symbols.describe(
                                ri,
                                &format!(
                                    "distance of the centre of mass of '{}' from its joint (m)",
                                    link_name(k)
                                ),
                            );
                            let ie = if zero_inertia {
                                Expr::zero(n)
                            } else {
                                let ii = symbols.add("I", Some(k + 1), b.inertia);
                                symbols.describe(ii, &format!("moment of inertia of '{}' about its centre of mass (kg·m²)", link_name(k)));
                                p(ii)
                            };
                            (along(ri, w, 1.0), ie)
                        }
                    }
                }
            };
            bodies.push(PlanarBody {
                name: name.clone(),
                parent: b.parent,
                joint: b.joint.clone(),
                offset_angle: 0.0,
                translation,
                com,
                mass: masses[k].map_or(Expr::zero(n), p),
                inertia,
                normal_offset: b.normal_offset,
            });
        }
        let frames = geo
            .frames
            .iter()
            .map(|f| {
                let position = match f.body.and_then(|k| lens[k]) {
                    _ if tiny(f.position, scale) => [Expr::zero(n), Expr::zero(n)],
                    Some((li, u))
                        if norm2([
                            f.position[0] - symbols.values[li] * u[0],
                            f.position[1] - symbols.values[li] * u[1],
                        ]) <= 1e-12 * scale =>
                    {
                        along(li, u, 1.0)
                    }
                    _ => [c(f.position[0]), c(f.position[1])],
                };
                PlanarFrame {
                    name: f.name.clone(),
                    body: f.body,
                    offset_angle: f.angle,
                    position,
                }
            })
            .collect();
        Ok(PlanarSystem {
            n,
            coordinates: coordinates(model, &geo),
            bodies,
            frames,
            gravity,
            gravity_normal: geo.plane.gravity_normal(model.gravity()),
            plane: geo.plane,
            symbols,
        })
    }
}
