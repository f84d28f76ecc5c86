//! The immutable kinematic tree.

use crate::InputError;
use crate::error::Owner;
use crate::joint::Joint;
use crate::{MimicMap, ModelError};
use nalgebra::Vector3;
use urdyn_spatial::{Real, SpatialInertia, Transform};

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
pub struct Frame<S: Real = f64> {
    /// Link or joint name.
    pub name: String,
    /// Link or joint frame.
    pub kind: FrameKind,
    /// Index of the body it is attached to (0 = the world/root body of a fixed base).
    pub body: usize,
    /// Placement of the frame in the body frame.
    pub placement: Transform<S>,
    /// For a link: its own inertia, in the link frame, **before** merging (`None` when the
    /// URDF has no `<inertial>`; then the link counts as massless). For joints: `None`.
    pub inertia: Option<SpatialInertia<S>>,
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
/// joints that connect them, their inertias and all frames. Built by
/// [`ModelBuilder`](crate::ModelBuilder); read through accessors, changed only through the
/// setters ([`Model::set_joint_placement`], [`Model::set_body_inertia`],
/// [`Model::set_gravity`]), which validate and keep every derived quantity in step.
///
/// # Indexing
/// * Body 0 is the world. With a fixed base the URDF root link (and everything welded to it)
///   is merged into body 0; with a floating base body 1 is the root link.
/// * `parents()[i] < i` for every body `i ≥ 1`; `joints()[i]` connects `parents()[i]` to body
///   `i`. `joints()[0]` is a placeholder for the world and is never used.
/// * Generalized coordinates `q` (length `nq`) and velocities `v` (length `nv`) are the
///   independent joints' coordinates in body order: depth-first from the root, siblings
///   sorted by joint name (Pinocchio's order). Mimic joints in [`MimicMode::Follow`] have none
///   of their own; [`Model::mimic`] maps `q` to the tree coordinates the algorithms use.
#[derive(Clone, Debug)]
pub struct Model<S: Real = f64> {
    pub(crate) id: u64,
    pub(crate) name: String,
    pub(crate) nq: usize,
    pub(crate) nv: usize,
    pub(crate) nq_tree: usize,
    pub(crate) nv_tree: usize,
    pub(crate) gravity: Vector3<S>,
    pub(crate) parents: Vec<usize>,
    pub(crate) joints: Vec<Joint<S>>,
    pub(crate) body_names: Vec<String>,
    pub(crate) inertias: Vec<SpatialInertia<S>>,
    pub(crate) frames: Vec<Frame<S>>,
    pub(crate) coordinate_bodies: Vec<usize>,
    pub(crate) floating_base: bool,
    pub(crate) root_link: String,
    /// (index in q of a unit quaternion, body of its joint).
    pub(crate) quaternions: Vec<(usize, usize)>,
    pub(crate) nv_subtree: Vec<usize>,
    pub(crate) parent_columns: Vec<usize>,
    pub(crate) mimic: MimicMap,
}

impl Frame<f64> {
    /// This frame with its placement and inertia in the scalar `T`.
    pub fn cast<T: Real>(&self) -> Frame<T> {
        Frame {
            name: self.name.clone(),
            kind: self.kind,
            body: self.body,
            placement: self.placement.cast(),
            inertia: self.inertia.map(|i| i.cast()),
        }
    }
}

impl Model<f64> {
    /// The same model computing in the scalar `T` (Pinocchio's `model.cast<T>()`): every
    /// placement, inertia and gravity entry converted by [`Real::from_f64`], the structure
    /// shared. A `Data<T>` made for the result runs every algorithm in `T` — `f32`, or
    /// [`Dual`](urdyn_spatial::Dual) numbers for derivatives of any output. The cast model
    /// keeps this model's [`id`](Model::id) (same structure).
    pub fn cast<T: Real>(&self) -> Model<T> {
        Model {
            id: self.id,
            name: self.name.clone(),
            nq: self.nq,
            nv: self.nv,
            nq_tree: self.nq_tree,
            nv_tree: self.nv_tree,
            gravity: self.gravity.map(T::from_f64),
            parents: self.parents.clone(),
            joints: self.joints.iter().map(Joint::cast).collect(),
            body_names: self.body_names.clone(),
            inertias: self.inertias.iter().map(SpatialInertia::cast).collect(),
            frames: self.frames.iter().map(Frame::cast).collect(),
            coordinate_bodies: self.coordinate_bodies.clone(),
            floating_base: self.floating_base,
            root_link: self.root_link.clone(),
            quaternions: self.quaternions.clone(),
            nv_subtree: self.nv_subtree.clone(),
            parent_columns: self.parent_columns.clone(),
            mimic: self.mimic.clone(),
        }
    }
}

/// In [`Model::parent_columns`]: no column before this one on its support path.
pub const NO_COLUMN: usize = usize::MAX;

/// A process-unique identity for every built model (clones share it: same structure).
pub(crate) fn next_model_id() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

impl<S: Real> Model<S> {
    /// An identity shared by this model and its clones, distinct from every other model
    /// built in this process: a `Data` records the one it was made for.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn id(&self) -> u64 {
        self.id
    }
    /// Robot name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Number of configuration coordinates.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn nq(&self) -> usize {
        self.nq
    }
    /// Number of velocity coordinates (degrees of freedom).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// Number of tree configuration coordinates (mimic joints included, `≥ nq`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn nq_tree(&self) -> usize {
        self.nq_tree
    }
    /// Number of tree velocity coordinates (mimic joints included, `≥ nv`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn nv_tree(&self) -> usize {
        self.nv_tree
    }
    /// Gravity in the world frame, m/s² (default `(0, 0, −9.81)`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn gravity(&self) -> &Vector3<S> {
        &self.gravity
    }
    /// Parent body of each body (`parents()[0] = 0`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn parents(&self) -> &[usize] {
        &self.parents
    }
    /// Joint of each body (`joints()[0]` is a placeholder).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn joints(&self) -> &[Joint<S>] {
        &self.joints
    }
    /// Name of the link that defines each body (`body_names()[0]` is the root link for a
    /// fixed base, `universe` for a floating one).
    pub fn body_names(&self) -> &[String] {
        &self.body_names
    }
    /// Inertia of each body in its own frame, including links welded to it by fixed joints.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn inertias(&self) -> &[SpatialInertia<S>] {
        &self.inertias
    }
    /// All link and joint frames.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn frames(&self) -> &[Frame<S>] {
        &self.frames
    }
    /// Bodies whose joints own coordinates, in coordinate order.
    pub fn coordinate_bodies(&self) -> &[usize] {
        &self.coordinate_bodies
    }
    /// Whether a floating base was added.
    pub fn floating_base(&self) -> bool {
        self.floating_base
    }
    /// Name of the URDF root link.
    pub fn root_link(&self) -> &str {
        &self.root_link
    }
    /// Index in `q` of the quaternion `[qx, qy, qz, qw]` of every floating joint.
    pub fn quaternion_indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.quaternions.iter().map(|&(i, _)| i)
    }
    /// Number of tree velocity coordinates of the subtree rooted at each body (the body's own
    /// included; `nv_subtree()[0] = nv_tree`). Bodies are in depth-first order, so the subtree
    /// of body `i` owns the contiguous tree columns `idx_v_tree .. idx_v_tree + nv_subtree[i]`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn nv_subtree(&self) -> &[usize] {
        &self.nv_subtree
    }
    /// For each tree velocity column `c`, the column before it on its support path (towards
    /// the root): the previous coordinate of the same joint, else the last coordinate of the
    /// nearest ancestor joint that has one; [`NO_COLUMN`] for the first coordinate of a joint
    /// with no moving ancestor. Following it from `c` visits every column `j` with
    /// `M_jc ≠ 0` structurally (Pinocchio's `parents_fromRow`), in decreasing order.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn parent_columns(&self) -> &[usize] {
        &self.parent_columns
    }
    /// The map from the model's coordinates to the tree's (see [`MimicMap`]).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn mimic(&self) -> &MimicMap {
        &self.mimic
    }

    /// Changes the placement `ᵖX_J` of body `body`'s joint in its parent body (calibration),
    /// keeping the cached rotation class right. The rotation must be orthonormal
    /// (within 1e-9) and every entry finite.
    pub fn set_joint_placement(
        &mut self,
        body: usize,
        placement: Transform<S>,
    ) -> Result<(), ModelError> {
        self.check_body(body, 1)?;
        let owner = || Owner::Joint(self.joints[body].name().to_string());
        let finite = placement
            .rotation
            .iter()
            .chain(placement.translation.iter())
            .all(|x| x.is_finite());
        let r = placement.rotation.map(|x| x.re());
        if !finite {
            return Err(ModelError::NonFinite {
                owner: owner(),
                what: "placement",
            });
        }
        let defect = (r.transpose() * r - nalgebra::Matrix3::identity())
            .abs()
            .max();
        if defect > 1e-9 || r.determinant() < 0.0 {
            return Err(ModelError::NotARotation {
                owner: owner(),
                defect,
            });
        }
        self.joints[body].set_placement(placement);
        Ok(())
    }

    /// Changes the inertia of body `body` (body frame; the sum of the links welded to it).
    /// The mass must be finite and ≥ 0 and the inertia finite. The link frames keep the
    /// per-link inertias read from the URDF.
    pub fn set_body_inertia(
        &mut self,
        body: usize,
        inertia: SpatialInertia<S>,
    ) -> Result<(), ModelError> {
        self.check_body(body, 0)?;
        self.check_inertia(body, &inertia)?;
        self.inertias[body] = inertia;
        Ok(())
    }

    /// The checks of [`set_body_inertia`](Self::set_body_inertia) for body `body`.
    fn check_inertia(&self, body: usize, inertia: &SpatialInertia<S>) -> Result<(), ModelError> {
        let owner = Owner::Link(self.body_names[body].clone());
        let finite = inertia.mass.is_finite()
            && inertia.first_moment.iter().all(|x| x.is_finite())
            && inertia.rotational.iter().all(|x| x.is_finite());
        if !finite {
            return Err(ModelError::NonFinite {
                owner,
                what: "inertia",
            });
        }
        if inertia.mass.re() < 0.0 {
            return Err(ModelError::NegativeMass {
                link: self.body_names[body].clone(),
                mass: inertia.mass.re(),
            });
        }
        let c = inertia.first_moment.map(|x| x.re());
        let i = inertia.rotational.map(|x| x.re());
        crate::builder::subnormal_entry(
            &self.body_names[body],
            inertia.mass.re(),
            c.as_slice(),
            i.as_slice(),
        )
    }

    /// The inertial parameters of bodies `1 … nb−1`, ten per body (`10 (nb − 1)` in all):
    /// `[m, m cₓ, m c_y, m c_z, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]`, the first moment and the
    /// rotational inertia about the body frame's origin in body axes (Pinocchio's
    /// `model.inertias[i].toDynamicParameters()`). Body 0 (the world with what is welded to
    /// it) is not included: it takes part in no dynamics.
    pub fn dynamic_parameters(&self) -> Vec<S> {
        self.inertias[1..]
            .iter()
            .flat_map(|i| i.to_dynamic_parameters())
            .collect()
    }

    /// Sets the inertial parameters of bodies `1 … nb−1` from `10 (nb − 1)` numbers in the
    /// layout of [`dynamic_parameters`](Self::dynamic_parameters). Validates everything
    /// first (length, finiteness, mass ≥ 0, as [`set_body_inertia`](Self::set_body_inertia)
    /// per body) and changes nothing on an error.
    pub fn set_dynamic_parameters(&mut self, parameters: &[S]) -> Result<(), ModelError> {
        let n = 10 * (self.nbodies() - 1);
        if parameters.len() != n {
            return Err(ModelError::ParameterCount {
                expected: n,
                got: parameters.len(),
            });
        }
        let inertias: Vec<SpatialInertia<S>> = parameters
            .chunks_exact(10)
            .map(|p| SpatialInertia::from_dynamic_parameters(p.try_into().expect("chunks of 10")))
            .collect();
        for (k, inertia) in inertias.iter().enumerate() {
            self.check_inertia(k + 1, inertia)?;
        }
        for (k, inertia) in inertias.into_iter().enumerate() {
            self.inertias[k + 1] = inertia;
        }
        Ok(())
    }

    /// Changes gravity (world frame, m/s²); every entry must be finite.
    pub fn set_gravity(&mut self, gravity: Vector3<S>) -> Result<(), ModelError> {
        if !gravity.iter().all(|x| x.is_finite()) {
            return Err(ModelError::NonFinite {
                owner: Owner::Options,
                what: "gravity",
            });
        }
        self.gravity = gravity;
        Ok(())
    }

    fn check_body(&self, body: usize, first: usize) -> Result<(), ModelError> {
        if body < first || body >= self.nbodies() {
            return Err(ModelError::BodyIndex {
                body,
                first,
                count: self.nbodies(),
            });
        }
        Ok(())
    }

    /// The body whose joint is called `name`.
    pub fn joint_body(&self, name: &str) -> Option<usize> {
        (1..self.nbodies()).find(|&b| self.joints[b].name() == name)
    }

    /// The tree configuration `G q + q₀` of a model configuration (allocates; the algorithms
    /// use buffers of their `Data`).
    pub fn tree_configuration(&self, q: &[S]) -> Vec<S> {
        let mut out = vec![S::zero(); self.nq_tree];
        self.mimic.expand_configuration(q, &mut out);
        out
    }

    /// The tree velocity `G v` of a model velocity (allocates).
    pub fn tree_velocity(&self, v: &[S]) -> Vec<S> {
        let mut out = vec![S::zero(); self.nv_tree];
        self.mimic.expand_velocity(v, &mut out);
        out
    }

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
            .map(|&b| self.joints[b].name())
            .collect()
    }

    /// The joint (with its body index) that owns the coordinates named `name`.
    pub fn coordinate_joint(&self, name: &str) -> Option<(usize, &Joint<S>)> {
        self.coordinate_bodies
            .iter()
            .map(|&b| (b, &self.joints[b]))
            .find(|(_, j)| j.name() == name)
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
    pub fn link_frames(&self) -> impl Iterator<Item = (usize, &Frame<S>)> {
        self.frames
            .iter()
            .enumerate()
            .filter(|(_, f)| f.kind == FrameKind::Link)
    }

    /// Total mass of the moving bodies, kg: the bodies the centre of mass, the centroidal
    /// momentum and the energies count (as Pinocchio's `computeTotalMass`). The links welded to
    /// the world (a fixed base) are [`fixed_mass`](Self::fixed_mass).
    pub fn total_mass(&self) -> S {
        self.inertias[1..].iter().map(|i| i.mass).sum()
    }

    /// Mass of the links welded to the world (the fixed root and what is fixed to it), kg: in
    /// no dynamics quantity. 0 with a floating base (the root link then moves).
    pub fn fixed_mass(&self) -> S {
        self.inertias[0].mass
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
    pub fn check_configuration(&self, q: &[S]) -> Result<(), InputError> {
        check_vector("q", q, self.nq)?;
        for &(iq, body) in &self.quaternions {
            // |q| within 1e-3 of 1, tested on |q|² (no square root unless it fails), on
            // every lane.
            for lane in 0..S::LANES {
                let norm2 = q[iq..iq + 4]
                    .iter()
                    .map(|x| x.lane(lane) * x.lane(lane))
                    .sum::<f64>();
                if !((1.0 - 1e-3) * (1.0 - 1e-3)..=(1.0 + 1e-3) * (1.0 + 1e-3)).contains(&norm2) {
                    // The norm itself, scaled so that neither 1e-200 nor 1e200 rounds it to
                    // 0 or inf (its square would).
                    let scale = q[iq..iq + 4]
                        .iter()
                        .map(|x| x.lane(lane).abs())
                        .fold(0.0, f64::max);
                    let norm = if scale > 0.0 && scale.is_finite() {
                        scale
                            * q[iq..iq + 4]
                                .iter()
                                .map(|x| (x.lane(lane) / scale).powi(2))
                                .sum::<f64>()
                                .sqrt()
                    } else {
                        norm2.sqrt()
                    };
                    return Err(InputError::Quaternion {
                        joint: self.joints[body].name().to_string(),
                        norm,
                    });
                }
            }
        }
        Ok(())
    }

    /// Checks that a velocity-space vector (`qd`, `qdd`, `tau`) has length `nv` and is finite.
    pub fn check_velocity(&self, name: &'static str, v: &[S]) -> Result<(), InputError> {
        check_vector(name, v, self.nv)
    }
}

/// Checks a vector's length and finiteness.
pub fn check_vector<S: Real>(
    name: &'static str,
    v: &[S],
    expected: usize,
) -> Result<(), InputError> {
    if v.len() != expected {
        return Err(InputError::Length {
            name,
            expected,
            got: v.len(),
        });
    }
    // Branch-free pass first (`|x| ≤ MAX` is false exactly for ±∞ and NaN; LLVM vectorizes
    // the fold), the index is only searched for when something is wrong.
    if S::all_finite(v) {
        return Ok(());
    }
    match v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        Some((index, &value)) => Err(InputError::NonFinite {
            name,
            index,
            value: value.re(),
        }),
        None => Ok(()),
    }
}
