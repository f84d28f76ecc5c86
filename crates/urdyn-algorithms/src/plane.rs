//! The plane a planar model moves in: its normal `n`, the plane frame `P`, and the test that
//! decides whether a model is planar at all.
//!
//! # Definition
//! A model is **planar** when every moving joint keeps every body in one plane, whatever the
//! configuration:
//! * revolute/continuous axes are all parallel (either sign) to one world direction `n`;
//! * prismatic axes are perpendicular to `n`;
//! * URDF `planar` joints have their plane normal (the joint frame's z axis) along `n`;
//! * there is no floating base or floating joint;
//! * fixed joints (mounts) and link/joint frames may have any orientation; trees are fine;
//!   mimic joints (follow mode) are fine.
//!
//! The test is made once, at the neutral configuration: a rotation about `n` maps directions
//! parallel to `n` to themselves and directions perpendicular to `n` to perpendicular ones, so
//! if the conditions hold at one configuration they hold at all. Directions count as parallel
//! or perpendicular within [`PLANARITY_TOLERANCE`] (rad); every planar command (`derive`,
//! `compare`, `draw`, `jacobian --convention planar`) uses this one test.
//!
//! # The plane frame `P`
//! * origin: the world origin (the offset of the bodies along `n` does no work and is dropped);
//! * in-plane axes `e₁, e₂`: when `n` is a world axis, the other two world axes in index order
//!   — (x, y) for `n = +z`, (x, z) for `n = −y`, (y, z) for `n = +x` — so equations read in
//!   world coordinates; otherwise the two world axes least aligned with `n`, projected into
//!   the plane and orthonormalised in index order;
//! * `n = e₁ × e₂` (so a joint about `+y` turns by `−q` in the (x, z)-plane);
//! * a frame's angle `φ` is the angle in `P` of its x axis projected into the plane (of its y
//!   axis when the x axis is within 45° of `n`), measured from `e₁` towards `e₂`.
//!
//! Gravity's component along `n` does no work on a planar model; only its in-plane part
//! [`MotionPlane::gravity`] enters the dynamics.

use nalgebra::{Matrix3, Vector3};
use thiserror::Error;
use urdyn_model::{JointModel, Model, MotionGeometry};
use urdyn_spatial::Transform;

/// Largest angle (rad) by which a joint axis may deviate from parallel (revolute, planar) or
/// perpendicular (prismatic) to the plane normal and still count as planar.
pub const PLANARITY_TOLERANCE: f64 = 1e-9;

/// Why a model is not planar, naming the first joint that leaves the plane.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NotPlanarError {
    /// The model has a 6-DoF floating base or floating joint.
    #[error("joint '{joint}' is a floating (6-DoF) joint: bodies leave every plane")]
    Floating {
        /// The floating joint.
        joint: String,
    },
    /// A helical joint with non-zero pitch: it translates along its rotation axis.
    #[error(
        "joint '{joint}' is helical (pitch {pitch} m/rad): it translates along its rotation axis, out of every plane it turns in"
    )]
    Screw {
        /// The helical joint.
        joint: String,
        /// Its pitch, m/rad.
        pitch: f64,
    },
    /// A revolute axis (or a planar joint's normal) is not parallel to the plane normal.
    #[error(
        "joint '{joint}' ({kind}) turns about world [{axis}], not parallel to the plane normal [{normal}] set by {by} (off by {angle:.3e} rad, tolerance {PLANARITY_TOLERANCE:e})"
    )]
    AxisNotParallel {
        /// The offending joint.
        joint: String,
        /// Its type.
        kind: &'static str,
        /// Its world axis at the neutral configuration.
        axis: String,
        /// The plane normal.
        normal: String,
        /// What fixed the normal (`joint 'j'`).
        by: String,
        /// The angle between them, rad.
        angle: f64,
    },
    /// A prismatic axis has a component along the plane normal.
    #[error(
        "prismatic joint '{joint}' slides along world [{axis}], out of the plane with normal [{normal}] set by {by} (off by {angle:.3e} rad, tolerance {PLANARITY_TOLERANCE:e})"
    )]
    PrismaticOutOfPlane {
        /// The offending joint.
        joint: String,
        /// Its world axis at the neutral configuration.
        axis: String,
        /// The plane normal.
        normal: String,
        /// What fixed the normal (`joint 'j'` or `the prismatic joints 'a' and 'b'`).
        by: String,
        /// The angle out of the plane, rad.
        angle: f64,
    },
}

/// The plane of a planar model and its plane frame `P` (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct MotionPlane {
    /// Unit normal `n = e₁ × e₂`, world axes.
    pub normal: Vector3<f64>,
    /// In-plane unit axes `[e₁, e₂]`, world axes.
    pub axes: [Vector3<f64>; 2],
    /// Names of the in-plane coordinates: world axis letters (`["x", "z"]`) for a coordinate
    /// plane, else `["u", "w"]`.
    pub axis_names: [&'static str; 2],
    /// Largest deviation from exact planarity seen among the joints, rad (0 for exact models;
    /// rounding of `rpy = π/2` gives ~1e-16).
    pub deviation: f64,
    /// World placement of every body at the neutral configuration (the reference pose of the
    /// planar description: each body's plane frame is aligned with `P` there).
    pub neutral: Vec<Transform>,
}

fn fmt_vec(v: &Vector3<f64>) -> String {
    let c = |x: f64| {
        let x = if x.abs() < 1e-15 { 0.0 } else { x };
        format!("{}", (x * 1e9).round() / 1e9)
    };
    format!("{} {} {}", c(v.x), c(v.y), c(v.z))
}

/// The world axis `±e_k` within `tol` of `v` (unit), if any.
fn snap_to_world_axis(v: &Vector3<f64>, tol: f64) -> Option<(usize, f64)> {
    (0..3).find_map(|k| {
        let s = v[k].signum();
        ((v - Vector3::ith(k, s)).norm() <= tol).then_some((k, s))
    })
}

impl MotionPlane {
    /// Decides whether `model` is planar and, if so, finds its plane and plane frame.
    ///
    /// The normal is set by the first revolute (or URDF planar) joint in body order; a model
    /// with prismatic joints only takes the normal of two non-parallel prismatic axes, and one
    /// whose sliders are all parallel (or that has no moving joint) takes the first world
    /// axis, in the order y, x, z, perpendicular to every slider — preferring one
    /// perpendicular to gravity, so that a cart under default gravity moves in the vertical
    /// (x, z)-plane.
    pub fn of(model: &Model) -> Result<MotionPlane, NotPlanarError> {
        let nb = model.nbodies();
        let q0 = model.tree_configuration(&model.neutral_configuration());
        let mut neutral = vec![Transform::identity(); nb];
        // Each joint's axis (revolute, prismatic) or normal (planar), joint frame, and whether
        // it turns.
        let mut local = vec![(Vector3::z(), true); nb];
        for b in 1..nb {
            let j = &model.joints()[b];
            local[b] = match j.kind().geometry() {
                MotionGeometry::Free => {
                    return Err(NotPlanarError::Floating {
                        joint: j.name().to_string(),
                    });
                }
                MotionGeometry::Screw { pitch, .. } if pitch != 0.0 => {
                    return Err(NotPlanarError::Screw {
                        joint: j.name().to_string(),
                        pitch,
                    });
                }
                MotionGeometry::Screw { axis, .. } | MotionGeometry::Rotation(axis) => (axis, true),
                MotionGeometry::Plane { normal, .. } => (normal, true),
                MotionGeometry::Translation(axis) => (axis, false),
            };
            neutral[b] = neutral[model.parents()[b]] * j.place_in_parent(j.q_of(&q0));
        }
        // World directions at q0.
        let dir = |b: usize| -> Vector3<f64> { neutral[b].rotation * local[b].0 };
        let turns = |b: usize| local[b].1;
        let sliders: Vec<usize> = (1..nb).filter(|&b| !turns(b)).collect();
        // The normal and what set it.
        let (normal, by) = if let Some(b) = (1..nb).find(|&b| turns(b)) {
            (dir(b), format!("joint '{}'", model.joints()[b].name()))
        } else {
            let first = sliders.first().map(|&b| dir(b));
            let second = first.and_then(|a| {
                sliders
                    .iter()
                    .map(|&b| (b, a.cross(&dir(b))))
                    .find(|(_, c)| c.norm() > 1e-6)
            });
            match (first, second) {
                (Some(_), Some((b, c))) => (
                    c.normalize(),
                    format!(
                        "the prismatic joints '{}' and '{}'",
                        model.joints()[sliders[0]].name(),
                        model.joints()[b].name()
                    ),
                ),
                _ => {
                    let g = *model.gravity();
                    let perp_all = |e: &Vector3<f64>| {
                        first.is_none_or(|a| a.dot(e).abs() <= PLANARITY_TOLERANCE)
                    };
                    let order = [Vector3::y(), Vector3::x(), Vector3::z()];
                    let pick = order
                        .iter()
                        .find(|e| perp_all(e) && g.dot(e).abs() <= 1e-12 * g.norm())
                        .or_else(|| order.iter().find(|e| perp_all(e)))
                        .copied();
                    let n = match (pick, first) {
                        (Some(e), _) => e,
                        (None, None) => Vector3::z(),
                        (None, Some(a)) => {
                            let c = a.cross(&g);
                            if c.norm() > 1e-6 * g.norm() {
                                c.normalize()
                            } else {
                                // The world axis least aligned with the slider.
                                let k = (0..3)
                                    .min_by(|&x, &y| a[x].abs().total_cmp(&a[y].abs()))
                                    .unwrap_or(0);
                                a.cross(&Vector3::ith(k, 1.0)).normalize()
                            }
                        }
                    };
                    (n, "the parallel prismatic joints".to_string())
                }
            }
        };
        let mut deviation: f64 = 0.0;
        for b in 1..nb {
            let j = &model.joints()[b];
            let a = dir(b);
            if turns(b) {
                let angle = a.cross(&normal).norm().min(1.0).asin();
                if angle > PLANARITY_TOLERANCE {
                    return Err(NotPlanarError::AxisNotParallel {
                        joint: j.name().to_string(),
                        kind: j.kind().type_name(),
                        axis: fmt_vec(&a),
                        normal: fmt_vec(&normal),
                        by: by.clone(),
                        angle: a.dot(&normal).abs().min(1.0).acos(),
                    });
                }
                deviation = deviation.max(angle);
            } else {
                let angle = a.dot(&normal).abs().min(1.0).asin();
                if angle > PLANARITY_TOLERANCE {
                    return Err(NotPlanarError::PrismaticOutOfPlane {
                        joint: j.name().to_string(),
                        axis: fmt_vec(&a),
                        normal: fmt_vec(&normal),
                        by: by.clone(),
                        angle,
                    });
                }
                deviation = deviation.max(angle);
            }
        }
        // The plane frame: the two world axes least aligned with the normal, projected into the
        // plane and orthonormalised in index order. A normal within tolerance of a world axis
        // is made exact first, so those axes are the other two world axes themselves.
        let snapped = snap_to_world_axis(&normal, PLANARITY_TOLERANCE);
        let normal = snapped.map_or(normal, |(k, s)| Vector3::ith(k, s));
        let mut idx = [0usize, 1, 2];
        idx.sort_by(|&a, &b| normal[a].abs().total_cmp(&normal[b].abs()));
        let (i, j) = (idx[0].min(idx[1]), idx[0].max(idx[1]));
        let proj = |k: usize| Vector3::ith(k, 1.0) - normal * normal[k];
        let e1 = proj(i).normalize();
        let p2 = proj(j);
        let e2 = (p2 - e1 * e1.dot(&p2)).normalize();
        const NAMES: [&str; 3] = ["x", "y", "z"];
        let axis_names = if snapped.is_some() {
            [NAMES[i], NAMES[j]]
        } else {
            ["u", "w"]
        };
        let (axes, normal) = ([e1, e2], e1.cross(&e2));
        Ok(MotionPlane {
            normal,
            axes,
            axis_names,
            deviation,
            neutral,
        })
    }

    /// In-plane coordinates `[e₁·v, e₂·v]` of a world vector or point (m).
    #[inline]
    pub fn coordinates(&self, v: &Vector3<f64>) -> [f64; 2] {
        [self.axes[0].dot(v), self.axes[1].dot(v)]
    }

    /// The sign (±1) of a world direction that is parallel to the normal.
    #[inline]
    pub fn sign_along_normal(&self, v: &Vector3<f64>) -> i32 {
        if self.normal.dot(v) >= 0.0 { 1 } else { -1 }
    }

    /// The in-plane direction that measures the angle `φ` of a frame with world rotation `r`:
    /// its x axis, or its y axis when the x axis is within 45° of the normal.
    fn reference_axis(&self, r: &Matrix3<f64>) -> Vector3<f64> {
        let x = r.column(0).into_owned();
        if self.normal.dot(&x).abs() <= std::f64::consts::FRAC_1_SQRT_2 {
            x
        } else {
            r.column(1).into_owned()
        }
    }

    /// The angle `φ` (rad, in `(−π, π]`) of a frame with world rotation `r` in the plane: see
    /// the [module docs](self). Under a rotation by `θ` about `n` it grows by exactly `θ`.
    pub fn angle(&self, r: &Matrix3<f64>) -> f64 {
        let [a, b] = self.coordinates(&self.reference_axis(r));
        b.atan2(a)
    }

    /// Gravity's in-plane components `[e₁·g, e₂·g]` (m/s²); the rest, along the normal,
    /// does no work.
    pub fn gravity(&self, g: &Vector3<f64>) -> [f64; 2] {
        self.coordinates(g)
    }

    /// Gravity's component along the normal `n·g` (m/s²), which does no work.
    pub fn gravity_normal(&self, g: &Vector3<f64>) -> f64 {
        self.normal.dot(g)
    }

    /// A one-line description: `the (x, z)-plane (normal −y)` or the numeric normal.
    pub fn describe(&self) -> String {
        match snap_to_world_axis(&self.normal, 0.0) {
            Some((k, s)) => format!(
                "the world ({}, {})-plane (normal {}{})",
                self.axis_names[0],
                self.axis_names[1],
                if s < 0.0 { "−" } else { "+" },
                ["x", "y", "z"][k]
            ),
            None => format!(
                "the plane with normal [{}] (u = [{}], w = [{}])",
                fmt_vec(&self.normal),
                fmt_vec(&self.axes[0]),
                fmt_vec(&self.axes[1])
            ),
        }
    }
}
