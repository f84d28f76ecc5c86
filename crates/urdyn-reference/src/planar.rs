//! A planar system (tree of bodies moving in the world xy-plane) with symbolic or numeric
//! parameters, read from a [`Model`].

use crate::expr::Expr;
use crate::render::Symbols;
use thiserror::Error;
use urdyn_model::{FrameKind, JointKind, Model};

/// Why a model has no planar closed form.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NotPlanar {
    /// A structural reason, naming the joint or link.
    #[error("no planar closed form: {0}")]
    Structure(String),
}

fn not_planar(msg: String) -> NotPlanar {
    NotPlanar::Structure(msg)
}

/// How a body moves relative to its joint frame.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanarJoint {
    /// Rotation by `sign · q[coord]` about z.
    Revolute {
        /// Coordinate index.
        coord: usize,
        /// ±1 (axis +z or −z).
        sign: i32,
    },
    /// Translation by `q[coord] · dir` (dir in the joint frame's xy-plane).
    Prismatic {
        /// Coordinate index.
        coord: usize,
        /// Unit direction in the joint frame.
        dir: [f64; 2],
    },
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
    /// Constant rotation ψ (rad) of the joint frame about z, relative to the parent body frame.
    pub offset_angle: f64,
    /// Joint frame origin in the parent body frame.
    pub translation: [Expr; 2],
    /// Centre of mass in the body frame.
    pub com: [Expr; 2],
    /// Mass.
    pub mass: Expr,
    /// Inertia about the centre of mass, about z.
    pub inertia: Expr,
}

/// A frame attached to a body (or to the base).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarFrame {
    /// Link name.
    pub name: String,
    /// Body (`None` = base).
    pub body: Option<usize>,
    /// Constant rotation ψ (rad) relative to the body frame.
    pub offset_angle: f64,
    /// Origin in the body frame.
    pub position: [Expr; 2],
}

/// A planar system: bodies (parents first), frames, gravity in the plane and named parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarSystem {
    /// Number of joint coordinates.
    pub n: usize,
    /// Names of the coordinates.
    pub joint_names: Vec<String>,
    /// Moving bodies, parents first.
    pub bodies: Vec<PlanarBody>,
    /// Link frames.
    pub frames: Vec<PlanarFrame>,
    /// Gravity `[gx, gy]`, m/s².
    pub gravity: [Expr; 2],
    /// Named parameters with their values.
    pub symbols: Symbols,
}

const TOL: f64 = 1e-12;

fn coordinate_names(model: &Model) -> Vec<String> {
    model
        .coordinate_names()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// Rotation about z of a rotation matrix that must keep z fixed.
fn planar_angle(r: &nalgebra::Matrix3<f64>, what: &str) -> Result<f64, NotPlanar> {
    if (r[(2, 2)] - 1.0).abs() > 1e-9 {
        return Err(not_planar(format!(
            "{what} is rotated out of the xy-plane (its z axis is not the world z axis)"
        )));
    }
    Ok(r[(1, 0)].atan2(r[(0, 0)]))
}

/// Per moving body: index, parent (among the moving bodies), joint, angle offset ψ and the
/// joint-origin translation (x, y).
type BodyStructure = (usize, Option<usize>, PlanarJoint, f64, [f64; 2]);

/// Reads the planar structure of `model`: per moving body its index, parent (as an index
/// into the moving bodies), joint, angle offset ψ and joint-origin translation (x, y).
fn structure(model: &Model) -> Result<Vec<BodyStructure>, NotPlanar> {
    if model.floating_base {
        return Err(not_planar("the model has a floating base".into()));
    }
    let mut out = Vec::new();
    for b in 1..model.nbodies() {
        let j = &model.joints[b];
        if j.mimic.is_some() {
            return Err(not_planar(format!(
                "joint '{}' is a mimic joint (use --mimic independent)",
                j.name
            )));
        }
        let psi = planar_angle(
            &j.placement.rotation,
            &format!("the frame of joint '{}'", j.name),
        )?;
        let t = j.placement.translation;
        let joint = match j.kind {
            JointKind::Revolute(axis) => {
                let a = axis.vector();
                if a.x.abs() > TOL || a.y.abs() > TOL {
                    return Err(not_planar(format!(
                        "revolute joint '{}' has axis [{} {} {}], not ±z",
                        j.name, a.x, a.y, a.z
                    )));
                }
                PlanarJoint::Revolute {
                    coord: j.idx_v,
                    sign: if a.z > 0.0 { 1 } else { -1 },
                }
            }
            JointKind::Prismatic(axis) => {
                let a = axis.vector();
                if a.z.abs() > TOL {
                    return Err(not_planar(format!(
                        "prismatic joint '{}' moves out of the xy-plane",
                        j.name
                    )));
                }
                PlanarJoint::Prismatic {
                    coord: j.idx_v,
                    dir: [a.x, a.y],
                }
            }
            JointKind::Planar | JointKind::Floating => {
                return Err(not_planar(format!(
                    "joint '{}' is {} (only revolute about z and prismatic in the plane)",
                    j.name,
                    j.kind.type_name()
                )));
            }
        };
        let parent = (model.parents[b] != 0).then(|| model.parents[b] - 1);
        out.push((b, parent, joint, psi, [t.x, t.y]));
    }
    Ok(out)
}

impl PlanarSystem {
    /// The planar system of `model` with numeric parameters from the URDF.
    pub fn numeric(model: &Model) -> Result<PlanarSystem, NotPlanar> {
        let n = model.nv;
        let c = |x: f64| Expr::constant(n, x);
        let mut bodies = Vec::new();
        for (b, parent, joint, psi, t) in structure(model)? {
            let inertia = &model.inertias[b];
            let com = inertia.com().unwrap_or_default();
            bodies.push(PlanarBody {
                name: model.body_names[b].clone(),
                parent,
                joint,
                offset_angle: psi,
                translation: [c(t[0]), c(t[1])],
                com: [c(com.x), c(com.y)],
                mass: c(inertia.mass),
                inertia: c(inertia.inertia_about_com()[(2, 2)]),
            });
        }
        let mut frames = Vec::new();
        for (_, f) in model.link_frames() {
            let psi = planar_angle(&f.placement.rotation, &format!("link frame '{}'", f.name))?;
            let p = f.placement.translation;
            frames.push(PlanarFrame {
                name: f.name.clone(),
                body: (f.body != 0).then(|| f.body - 1),
                offset_angle: psi,
                position: [c(p.x), c(p.y)],
            });
        }
        Ok(PlanarSystem {
            n,
            joint_names: coordinate_names(model),
            bodies,
            frames,
            gravity: [c(model.gravity.x), c(model.gravity.y)],
            symbols: Symbols::default(),
        })
    }

    /// The planar system of `model` in the paper's symbols, for a serial chain whose links lie
    /// along their x axes (no angle offsets, no y offsets, revolute joints): `Lᵢ` the distance
    /// from joint i to joint i+1 (or to the last link frame), `mᵢ` the masses, and the centre
    /// of mass and inertia of each link as `Lᵢ` with no inertia (a point mass at the link end,
    /// the paper's 2R), `Lᵢ/2` with `mᵢLᵢ²/12` (a uniform slender rod), or free symbols
    /// `rᵢ`, `Iᵢ`. Gravity must lie along ±x or ±y and becomes the symbol `g`.
    pub fn symbolic(model: &Model) -> Result<PlanarSystem, NotPlanar> {
        let n = model.nv;
        let s = structure(model)?;
        let mut symbols = Symbols::default();
        let gmag = model.gravity.norm();
        let g_dir = if gmag == 0.0 {
            [0.0, 0.0]
        } else {
            let d = model.gravity / gmag;
            let axes = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]];
            *axes
                .iter()
                .find(|a| (d.x - a[0]).abs() < TOL && (d.y - a[1]).abs() < TOL)
                .ok_or_else(|| {
                    not_planar(
                        "the symbolic form needs gravity along ±x or ±y (use --gravity 0,-9.81,0)"
                            .into(),
                    )
                })?
        };
        let g = symbols.add("g", None, gmag);
        let gravity = [
            Expr::param(n, g).scale(g_dir[0]),
            Expr::param(n, g).scale(g_dir[1]),
        ];
        let mut bodies: Vec<PlanarBody> = Vec::new();
        // Link lengths: translation of the next joint, or of the last link frame.
        for (k, (b, parent, joint, psi, t)) in s.iter().enumerate() {
            if *parent != k.checked_sub(1) {
                return Err(not_planar(format!(
                    "the symbolic form needs a serial chain; body '{}' branches",
                    model.body_names[*b]
                )));
            }
            if psi.abs() > TOL
                || t[1].abs() > TOL
                || !matches!(joint, PlanarJoint::Revolute { sign: 1, .. })
            {
                return Err(not_planar(format!(
                    "the symbolic form needs links along x and revolute joints about +z ('{}' is not)",
                    model.joints[*b].name
                )));
            }
        }
        let len_of = |k: usize| -> Option<f64> {
            if k + 1 < s.len() {
                Some(s[k + 1].4[0])
            } else {
                // The farthest link frame on the last body.
                model
                    .link_frames()
                    .filter(|(_, f)| f.body == s[k].0)
                    .map(|(_, f)| f.placement.translation.x)
                    .fold(None, |a: Option<f64>, x| Some(a.map_or(x, |a| a.max(x))))
                    .filter(|x| *x > 0.0)
            }
        };
        // Masses first, so products read like the paper's (m₂L₁L₂).
        let masses: Vec<usize> = s
            .iter()
            .enumerate()
            .map(|(k, (b, ..))| symbols.add("m", Some(k + 1), model.inertias[*b].mass))
            .collect();
        let lens: Vec<Option<usize>> = (0..s.len())
            .map(|k| len_of(k).map(|l| symbols.add("L", Some(k + 1), l)))
            .collect();
        for (k, (b, parent, joint, _, _)) in s.iter().enumerate() {
            let inertia = &model.inertias[*b];
            let com = inertia.com().unwrap_or_default();
            if com.y.abs() > TOL {
                return Err(not_planar(format!(
                    "the centre of mass of '{}' is off the link's x axis",
                    model.body_names[*b]
                )));
            }
            let izz = inertia.inertia_about_com()[(2, 2)];
            let m = inertia.mass;
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300);
            let l = lens[k].map(|li| (li, symbols.values[li]));
            let (com_x, inertia_e) = match l {
                Some((li, lv)) if close(com.x, lv) && izz.abs() <= 1e-15 => {
                    (Expr::param(n, li), Expr::zero(n))
                }
                Some((li, lv)) if close(com.x, lv / 2.0) && close(izz, m * lv * lv / 12.0) => (
                    Expr::param(n, li).scale(0.5),
                    &(&Expr::param(n, masses[k]) * &Expr::param(n, li))
                        * &Expr::param(n, li).scale(1.0 / 12.0),
                ),
                _ => {
                    let r = symbols.add("r", Some(k + 1), com.x);
                    let ie = if izz.abs() <= 1e-15 {
                        Expr::zero(n)
                    } else {
                        Expr::param(n, symbols.add("I", Some(k + 1), izz))
                    };
                    (Expr::param(n, r), ie)
                }
            };
            let translation = if k == 0 {
                let t = s[0].4[0];
                if t.abs() > TOL {
                    return Err(not_planar(
                        "the symbolic form needs the first joint at the base origin".into(),
                    ));
                }
                [Expr::zero(n), Expr::zero(n)]
            } else {
                [
                    Expr::param(n, lens[k - 1].expect("length of a link with a child")),
                    Expr::zero(n),
                ]
            };
            bodies.push(PlanarBody {
                name: model.body_names[*b].clone(),
                parent: *parent,
                joint: joint.clone(),
                offset_angle: 0.0,
                translation,
                com: [com_x, Expr::zero(n)],
                mass: Expr::param(n, masses[k]),
                inertia: inertia_e,
            });
        }
        // Frames: base frames at the origin, the last body's farthest frame at L_n, joint-frame
        // coincident link frames at 0.
        let mut frames = Vec::new();
        for (_, f) in model.link_frames() {
            if f.kind != FrameKind::Link {
                continue;
            }
            let body = (f.body != 0).then(|| f.body - 1);
            let p = f.placement.translation;
            if f.placement.rotation[(0, 0)] < 1.0 - 1e-12 || p.y.abs() > TOL {
                continue;
            }
            let x = if p.x.abs() <= TOL {
                Expr::zero(n)
            } else {
                match body.and_then(|k| {
                    lens[k].filter(|li| (symbols.values[*li] - p.x).abs() <= 1e-12 * p.x.abs())
                }) {
                    Some(li) => Expr::param(n, li),
                    None => continue,
                }
            };
            frames.push(PlanarFrame {
                name: f.name.clone(),
                body,
                offset_angle: 0.0,
                position: [x, Expr::zero(n)],
            });
        }
        Ok(PlanarSystem {
            n,
            joint_names: coordinate_names(model),
            bodies,
            frames,
            gravity,
            symbols,
        })
    }
}
