//! The immutable kinematic tree.

use crate::InputError;
use crate::joint::{Joint, JointKind};
use nalgebra::Vector3;
use urdyn_spatial::{SpatialInertia, Transform};

/// What a [`Frame`] marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameKind {
    /// A URDF link (moving or merged through fixed joints).
    Link,
    /// A URDF joint (moving or fixed); it coincides with its child link's frame.
    Joint,
}

/// A named frame rigidly attached to a body. Every URDF link and joint has one, including
/// links merged into their parent through fixed joints.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Link or joint name.
    pub name: String,
    /// Link or joint frame.
    pub kind: FrameKind,
    /// Index of the body it is attached to (0 = the world/root body of a fixed base).
    pub body: usize,
    /// Placement of the frame in the body frame.
    pub placement: Transform,
    /// For a link: its own inertia, in the link frame, **before** merging (`None` when the
    /// URDF has no `<inertial>`; then the link counts as massless). For joints: `None`.
    pub inertia: Option<SpatialInertia>,
}

/// How `<mimic>` joints are treated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MimicMode {
    /// A mimic joint follows its master: `q = multiplier · q_master + offset`, and has no
    /// coordinate of its own (reduced coordinates). The default.
    #[default]
    Follow,
    /// Mimic tags are ignored and every joint is an independent DoF (Pinocchio's default).
    Independent,
}

/// Options for [`ModelBuilder::build`](crate::ModelBuilder::build).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BuildOptions {
    /// Attach the root link to the world with a floating joint named `root_joint`.
    pub floating_base: bool,
    /// Mimic-joint treatment.
    pub mimic: MimicMode,
    /// Gravity acceleration in the world frame, m/s².
    pub gravity: Vector3<f64>,
}

impl Default for BuildOptions {
    fn default() -> Self {
        Self {
            floating_base: false,
            mimic: MimicMode::Follow,
            gravity: Vector3::new(0.0, 0.0, -9.81),
        }
    }
}

/// The kinematic tree: bodies in topological order (every parent before its children), the
/// joints that connect them, their inertias and all frames.
///
/// # Indexing
/// * Body 0 is the world. With a fixed base the URDF root link (and everything welded to it)
///   is merged into body 0; with a floating base body 1 is the root link.
/// * `parents[i] < i` for every body `i ≥ 1`; `joints[i]` connects `parents[i]` to body `i`.
///   `joints[0]` is a placeholder for the world and is never used.
/// * Generalized coordinates `q` (length `nq`) and velocities `v` (length `nv`) are the
///   independent joints' coordinates in body order: depth-first from the root, siblings
///   sorted by joint name (Pinocchio's order). Mimic joints in [`MimicMode::Follow`] have none.
#[derive(Clone, Debug)]
pub struct Model {
    /// Robot name.
    pub name: String,
    /// Number of configuration coordinates.
    pub nq: usize,
    /// Number of velocity coordinates (degrees of freedom).
    pub nv: usize,
    /// Number of velocity coordinates of the tree before mimic reduction (`≥ nv`).
    pub nv_tree: usize,
    /// Gravity in the world frame, m/s² (default `(0, 0, −9.81)`).
    pub gravity: Vector3<f64>,
    /// Parent body of each body (`parents[0] = 0`).
    pub parents: Vec<usize>,
    /// Joint of each body (`joints[0]` is a placeholder).
    pub joints: Vec<Joint>,
    /// Name of the link that defines each body (`body_names[0]` is the root link for a fixed
    /// base, `universe` for a floating one).
    pub body_names: Vec<String>,
    /// Inertia of each body in its own frame, including links welded to it by fixed joints.
    pub inertias: Vec<SpatialInertia>,
    /// All link and joint frames.
    pub frames: Vec<Frame>,
    /// Bodies whose joints own coordinates, in coordinate order.
    pub coordinate_bodies: Vec<usize>,
    /// Whether a floating base was added.
    pub floating_base: bool,
    /// Name of the URDF root link.
    pub root_link: String,
    /// Index in `q` of the quaternion `[qx, qy, qz, qw]` of every floating joint.
    pub quaternion_indices: Vec<usize>,
    /// Number of tree velocity coordinates of the subtree rooted at each body (the body's own
    /// included; `nv_subtree[0] = nv_tree`). Bodies are in depth-first order, so the subtree
    /// of body `i` owns the contiguous tree columns `idx_tree_v .. idx_tree_v + nv_subtree[i]`.
    pub nv_subtree: Vec<usize>,
}

impl Model {
    /// Number of bodies, the world included.
    #[inline]
    pub fn nbodies(&self) -> usize {
        self.parents.len()
    }

    /// Whether some joint mimics another (in reduced coordinates).
    #[inline]
    pub fn has_mimic(&self) -> bool {
        self.nv_tree != self.nv
    }

    /// Names of the joints that own coordinates, in coordinate order.
    pub fn coordinate_names(&self) -> Vec<&str> {
        self.coordinate_bodies
            .iter()
            .map(|&b| self.joints[b].name.as_str())
            .collect()
    }

    /// The joint (with its body index) that owns the coordinates named `name`.
    pub fn coordinate_joint(&self, name: &str) -> Option<(usize, &Joint)> {
        self.coordinate_bodies
            .iter()
            .map(|&b| (b, &self.joints[b]))
            .find(|(_, j)| j.name == name)
    }

    /// Index of the frame called `name`, preferring a link frame when a link and a joint
    /// share the name.
    pub fn frame_id(&self, name: &str) -> Result<usize, InputError> {
        let mut found = None;
        for (i, f) in self.frames.iter().enumerate() {
            if f.name == name {
                if f.kind == FrameKind::Link {
                    return Ok(i);
                }
                found.get_or_insert(i);
            }
        }
        found.ok_or_else(|| InputError::UnknownFrame(name.to_string()))
    }

    /// Index of the link frame called `name`.
    pub fn link_frame_id(&self, name: &str) -> Result<usize, InputError> {
        self.frames
            .iter()
            .position(|f| f.kind == FrameKind::Link && f.name == name)
            .ok_or_else(|| InputError::UnknownFrame(name.to_string()))
    }

    /// Link frames in model order.
    pub fn link_frames(&self) -> impl Iterator<Item = (usize, &Frame)> {
        self.frames
            .iter()
            .enumerate()
            .filter(|(_, f)| f.kind == FrameKind::Link)
    }

    /// Total mass of the moving bodies plus the root link, kg.
    pub fn total_mass(&self) -> f64 {
        self.inertias.iter().map(|i| i.mass).sum()
    }

    /// Whether body `ancestor` is `body` or one of its ancestors.
    #[inline]
    pub fn supports(&self, ancestor: usize, mut body: usize) -> bool {
        while body > ancestor {
            body = self.parents[body];
        }
        body == ancestor
    }

    /// Checks that `q` has length `nq`, is finite, and that floating-base quaternions have
    /// a norm within 1e-3 of 1 (they are normalised where used).
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), InputError> {
        check_vector("q", q, self.nq)?;
        for &iq in &self.quaternion_indices {
            let norm = q[iq..iq + 4].iter().map(|x| x * x).sum::<f64>().sqrt();
            if (norm - 1.0).abs() > 1e-3 {
                let joint = self.joints[1..]
                    .iter()
                    .find(|j| j.idx_q + 3 == iq && j.kind == JointKind::Floating)
                    .map_or_else(String::new, |j| j.name.clone());
                return Err(InputError::Quaternion { joint, norm });
            }
        }
        Ok(())
    }

    /// Checks that a velocity-space vector (`qd`, `qdd`, `tau`) has length `nv` and is finite.
    pub fn check_velocity(&self, name: &'static str, v: &[f64]) -> Result<(), InputError> {
        check_vector(name, v, self.nv)
    }
}

/// Checks a vector's length and finiteness.
pub fn check_vector(name: &'static str, v: &[f64], expected: usize) -> Result<(), InputError> {
    if v.len() != expected {
        return Err(InputError::Length {
            name,
            expected,
            got: v.len(),
        });
    }
    // Branch-free pass first (`|x| ≤ MAX` is false exactly for ±∞ and NaN; LLVM vectorizes
    // the fold), the index is only searched for when something is wrong.
    let all_finite = v.iter().fold(true, |ok, x| ok & (x.abs() <= f64::MAX));
    if all_finite {
        return Ok(());
    }
    match v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        Some((index, &value)) => Err(InputError::NonFinite { name, index, value }),
        None => Ok(()),
    }
}
