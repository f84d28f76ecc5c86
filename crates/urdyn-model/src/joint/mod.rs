//! Joint models: how a joint's coordinates move its child body relative to its parent.
//!
//! Every joint `i` connects parent body `λ(i)` to body `i`. With `ᵖX_J` the constant joint
//! placement (URDF `<origin>`) and `X_J(q)` the joint motion, the body frame is
//! `ᵖX_i = ᵖX_J · X_J(q)`. The motion subspace `S` (6 × nv, `[v; ω]` order) is expressed in the
//! **child body frame**; body velocities obey `vᵢ = ⁱX_λ v_λ + S q̇ᵢ` and accelerations
//! `aᵢ = ⁱX_λ a_λ + S q̈ᵢ + cⱼ + vᵢ ×ₘ S q̇ᵢ` with the joint bias `cⱼ = Ṡ q̇` (zero for every kind
//! here: their `S` is constant in the child frame).
//!
//! # Where things are
//! * [`JointModel`]: the interface every kind implements — placement, `S` and its products,
//!   the bias, configuration operations (neutral, random, integrate, difference and their
//!   Jacobians), the articulated-body step and the inspection text.
//! * One file per kind: [`revolute`], [`prismatic`], [`helical`], [`planar`], [`floating`].
//! * [`JointKind`] (this file) is the registry: the enum over the kinds, dispatching
//!   statically. Adding a kind = its file + one variant and one line in `dispatch!`.
//! * [`Joint`]: a joint of a built model (kind, placement, coordinate indices, limits).

pub(crate) mod articulated;
mod axis;
pub mod floating;
pub mod helical;
pub mod lie;
mod placement;
pub mod planar;
pub mod prismatic;
pub mod revolute;

pub use articulated::{ArticulatedStep, PIVOT_TOLERANCE, ToParent};
use articulated::{
    backward_general, backward_one, forward_general, forward_one, ldlt_solve_tested, pivot_scale,
};
pub use axis::Axis;
pub use floating::Floating;
pub use helical::Helical;
pub use placement::{Placement, PlacementRotation};
pub use planar::Planar;
pub use prismatic::Prismatic;
pub use revolute::Revolute;

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3};
use urdyn_spatial::{Force, Motion, Real, Transform};

/// `q̇ = R(q) v`: the map from a joint's velocity coordinates to the rates of its
/// configuration coordinates (top-left `nq × nv` used).
pub type RateMatrix<S = f64> = SMatrix<S, 7, 6>;

/// What motion a joint allows, in its joint frame: the geometric facts planarity analysis,
/// closed forms and drawings need, without knowing the joint's type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionGeometry {
    /// Rotation about a unit axis (one coordinate, rad).
    Rotation(Vector3<f64>),
    /// Translation along a unit axis (one coordinate, m).
    Translation(Vector3<f64>),
    /// Rotation about a unit axis with translation `pitch · θ` along it (one coordinate, rad).
    Screw {
        /// Unit axis.
        axis: Vector3<f64>,
        /// m/rad.
        pitch: f64,
    },
    /// Translation in the plane with unit normal `normal` and rotation about it: the first
    /// two coordinates translate along `axes` (orthonormal, `axes[0] × axes[1] = normal`),
    /// the third turns about `normal`.
    Plane {
        /// Unit normal.
        normal: Vector3<f64>,
        /// The in-plane directions of the two translation coordinates.
        axes: [Vector3<f64>; 2],
    },
    /// Any rigid motion.
    Free,
}

/// The interface of a joint kind. All frames are the joint's: `q` and `v` are the joint's own
/// coordinates (lengths `nq`, `nv`), `S` and spatial vectors are in the child body frame.
pub trait JointModel {
    /// Number of configuration coordinates.
    fn nq(&self) -> usize;
    /// Number of velocity coordinates (degrees of freedom).
    fn nv(&self) -> usize;
    /// Short type name (`revolute`, `prismatic`, `helical`, `planar`, `floating`).
    fn type_name(&self) -> &'static str;
    /// Inspection text: axis, plane or pitch (`axis [0 0 1]`, `plane z=0`, …), numbers
    /// formatted by `num`.
    fn describe(&self, num: &dyn Fn(f64) -> String) -> String;
    /// The geometry of the motion (see [`MotionGeometry`]).
    fn geometry(&self) -> MotionGeometry;
    /// Names of the configuration coordinates of a multi-coordinate joint (`x`, `y`, …);
    /// empty for one coordinate (labelled by the joint's name alone).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn coordinate_labels(&self) -> &'static [&'static str] {
        &[]
    }
    /// Names of the velocity coordinates of a multi-DoF joint; empty for one DoF.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn velocity_labels(&self) -> &'static [&'static str] {
        &[]
    }
    /// SI unit of each configuration coordinate (`rad`, `m`, `1` for a quaternion component),
    /// `nq` entries.
    fn coordinate_units(&self) -> &'static [&'static str];
    /// SI unit of each velocity coordinate (`rad/s`, `m/s`), `nv` entries.
    fn velocity_units(&self) -> &'static [&'static str];
    /// Whether a `<mimic>` coupling `q = k q_master + b` can drive it (one coordinate that
    /// is its velocity's integral).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn is_scalar(&self) -> bool {
        self.nq() == 1 && self.nv() == 1
    }

    /// Joint motion `X_J(q)` (child frame in the joint frame).
    fn transform<S: Real>(&self, q: &[S]) -> Transform<S>;

    /// `ᵖX_i = ᵖX_J · X_J(q)`; the default skips the rotation product for an identity
    /// placement rotation.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_parent<S: Real>(&self, placement: &Placement<S>, q: &[S]) -> Transform<S> {
        general_place_in_parent(self, placement, q)
    }

    /// `⁰X_i = ⁰X_λ · ᵖX_J · X_J(q)` from the parent's world placement.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_world<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> Transform<S> {
        world_x_parent * &self.place_in_parent(placement, q)
    }

    /// `(ᵖX_i, ⁰X_i)` together.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Transform<S>) {
        let x = self.place_in_parent(placement, q);
        (x, world_x_parent * &x)
    }

    /// `S v` for the joint velocity `v`.
    fn motion<S: Real>(&self, v: &[S]) -> Motion<S>;
    /// Whether the bias `cⱼ = Ṡ q̇` can be non-zero (false for every kind with constant `S`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn has_bias(&self) -> bool {
        false
    }
    /// The joint bias acceleration `cⱼ = Ṡ q̇` (child frame).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn bias<S: Real>(&self, _q: &[S], _v: &[S]) -> Motion<S> {
        Motion::zero()
    }
    /// Column `k` of `S`.
    fn column<S: Real>(&self, k: usize) -> Motion<S>;
    /// `ᴬX_i Sₖ`: column `k` of `S` expressed in frame `A` through `a_x_child` (`ᴬX_i`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_in<S: Real>(&self, k: usize, a_x_child: &Transform<S>) -> Motion<S> {
        a_x_child.act_motion(&self.column(k))
    }
    /// `ᴬX_i S`, all columns: column `k` as `[linear; angular]` at `out[6k .. 6k + 6]`
    /// (`out` holds `6 nv` numbers).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn columns_in<S: Real>(&self, a_x_child: &Transform<S>, out: &mut [S]) {
        for (k, o) in out.chunks_exact_mut(6).take(self.nv()).enumerate() {
            o.copy_from_slice(self.column_in(k, a_x_child).to_vector().as_slice());
        }
    }
    /// `ᴬX_i Sₖ` for a pure change of axes `ᴬR_i` (`A` at the child's origin): the value of
    /// [`column_in`](Self::column_in) with a zero translation, without its products by zero
    /// (IEEE arithmetic does not fold `0 · x`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_rotated<S: Real>(&self, k: usize, a_r_child: &Matrix3<S>) -> Motion<S> {
        self.column_in(k, &Transform::new(*a_r_child, Vector3::zeros()))
    }
    /// [`columns_in`](Self::columns_in) for a pure change of axes `ᴬR_i` (see
    /// [`column_rotated`](Self::column_rotated)).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn columns_rotated<S: Real>(&self, a_r_child: &Matrix3<S>, out: &mut [S]) {
        for (k, o) in out.chunks_exact_mut(6).take(self.nv()).enumerate() {
            o.copy_from_slice(self.column_rotated(k, a_r_child).to_vector().as_slice());
        }
    }
    /// `(Sᵀ f)ₖ` for a force in the child frame.
    fn project<S: Real>(&self, f: &Force<S>, k: usize) -> S;

    /// Writes the neutral configuration (zero motion) to `q`.
    fn neutral<S: Real>(&self, q: &mut [S]);
    /// Writes a random configuration drawn from `sample() ∈ [0, 1)`, within `limits` where
    /// they are finite (1-coordinate joints).
    fn random(&self, limits: &JointLimits, sample: &mut dyn FnMut() -> f64, q: &mut [f64]);
    /// `q ⊕ v`: moves `q` along the tangent vector `v` (a velocity times a duration) on the
    /// joint's manifold, `X_J(q ⊕ v) = X_J(q) exp(v)` (child-frame twist). Writes `out`.
    fn integrate<S: Real>(&self, q: &[S], v: &[S], out: &mut [S]);
    /// `q₁ ⊖ q₀`: the tangent vector `v` with `q₀ ⊕ v = q₁` (the shortest one). Writes `out`.
    fn difference<S: Real>(&self, q0: &[S], q1: &[S], out: &mut [S]);
    /// `(∂(q ⊕ v)/∂q, ∂(q ⊕ v)/∂v)` in tangent coordinates (`q ⊕ δ` perturbs `q`), each
    /// `nv × nv` in the top-left block.
    fn integrate_jacobians<S: Real>(&self, q: &[S], v: &[S]) -> (Matrix6<S>, Matrix6<S>);
    /// `(∂(q₁ ⊖ q₀)/∂q₀, ∂(q₁ ⊖ q₀)/∂q₁)` in tangent coordinates, each `nv × nv`.
    fn difference_jacobians<S: Real>(&self, q0: &[S], q1: &[S]) -> (Matrix6<S>, Matrix6<S>);
    /// Offset in `q` of a unit quaternion `[qx, qy, qz, qw]` the configuration must keep.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn unit_quaternion(&self) -> Option<usize> {
        None
    }
    /// `q̇ = R(q) v` (top-left `nq × nv`).
    fn rate_matrix<S: Real>(&self, q: &[S]) -> RateMatrix<S>;
    /// `Ṙ = d R(q(t))/dt` along `q̇ = R(q) v`.
    fn rate_matrix_dot<S: Real>(&self, q: &[S], v: &[S]) -> RateMatrix<S>;

    /// The articulated-body backward step (see [`ArticulatedStep`]): `ia`, `pa`, `c` of the
    /// joint's body (child frame), `tau` the joint's generalized force. `Err(pivot)` when the
    /// joint sees no inertia ([`PIVOT_TOLERANCE`]).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn aba_backward<S: Real>(
        &self,
        ia: &Matrix6<S>,
        pa: &Force<S>,
        c: &Motion<S>,
        tau: &[S],
        step: &mut ArticulatedStep<S>,
        to_parent: bool,
    ) -> Result<ToParent<S>, f64> {
        backward_general(self, ia, pa, c, tau, step, to_parent)
    }
    /// The articulated-body forward step: `q̈` into `qdd`, returns `a′ + S q̈`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn aba_forward<S: Real>(
        &self,
        step: &ArticulatedStep<S>,
        a: &Motion<S>,
        qdd: &mut [S],
    ) -> Motion<S> {
        forward_general(self, step, a, qdd)
    }
}

/// `(⁰X_λ ᵖX_i, ⁰R_λ ᵖpᵢ)`: a world placement and its offset from the parent's origin.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn offset_placement<S: Real>(
    world_x_parent: &Transform<S>,
    local: &Transform<S>,
) -> (Transform<S>, Vector3<S>) {
    let d = world_x_parent.rotation * local.translation;
    (
        Transform::new(
            world_x_parent.rotation * local.rotation,
            d + world_x_parent.translation,
        ),
        d,
    )
}

/// `ᵖX_J · X_J(q)` from the joint motion alone, skipping the rotation product for an identity
/// placement rotation (the default of [`JointModel::place_in_parent`]).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn general_place_in_parent<S: Real, J: JointModel + ?Sized>(
    joint: &J,
    placement: &Placement<S>,
    q: &[S],
) -> Transform<S> {
    let p = placement.transform();
    match placement.rotation_class() {
        PlacementRotation::Identity => {
            let x = joint.transform(q);
            Transform::new(x.rotation, p.translation + x.translation)
        }
        _ => *p * joint.transform(q),
    }
}

/// `ᵖX_J · x` for a joint motion `x` already computed (the inlined free joint), without the
/// rotation product for an identity placement rotation. [`general_place_in_parent`] spells
/// the same match out with the out-of-line `X_J(q)` called inside its arms: routing that
/// through this helper measured 5 % slower on a free-flyer's FK.
#[cfg_attr(not(debug_assertions), inline(always))]
fn compose_placement<S: Real>(placement: &Placement<S>, x: Transform<S>) -> Transform<S> {
    let p = placement.transform();
    match placement.rotation_class() {
        PlacementRotation::Identity => Transform::new(x.rotation, p.translation + x.translation),
        _ => *p * x,
    }
}

/// The joint kinds (the registry): static dispatch to each kind's [`JointModel`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// Rotation about an axis (URDF `revolute`, `continuous`).
    Revolute(Revolute),
    /// Translation along an axis (URDF `prismatic`).
    Prismatic(Prismatic),
    /// Screw motion (SDF `screw`, MJCF has none; from `ModelBuilder`).
    Helical(Helical),
    /// Planar motion (URDF `planar`).
    Planar(Planar),
    /// Free motion (URDF `floating`, or an added floating base).
    Floating(Floating),
}

macro_rules! dispatch {
    ($self:expr, $j:ident => $e:expr) => {
        match $self {
            JointKind::Revolute($j) => $e,
            JointKind::Prismatic($j) => $e,
            JointKind::Helical($j) => $e,
            JointKind::Planar($j) => $e,
            JointKind::Floating($j) => $e,
        }
    };
}

impl JointKind {
    /// A revolute joint about `axis`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn revolute(axis: Axis) -> JointKind {
        JointKind::Revolute(Revolute { axis })
    }
    /// A prismatic joint along `axis`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn prismatic(axis: Axis) -> JointKind {
        JointKind::Prismatic(Prismatic { axis })
    }
    /// A helical joint about `axis` with `pitch` m/rad.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn helical(axis: Axis, pitch: f64) -> JointKind {
        JointKind::Helical(Helical { axis, pitch })
    }
    /// A planar joint in the joint frame's xy-plane.
    pub const PLANAR: JointKind = JointKind::Planar(Planar);
    /// A free-flyer.
    pub const FLOATING: JointKind = JointKind::Floating(Floating);
}

impl JointModel for JointKind {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn nq(&self) -> usize {
        dispatch!(self, j => j.nq())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn nv(&self) -> usize {
        dispatch!(self, j => j.nv())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn type_name(&self) -> &'static str {
        dispatch!(self, j => j.type_name())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn describe(&self, num: &dyn Fn(f64) -> String) -> String {
        dispatch!(self, j => j.describe(num))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn geometry(&self) -> MotionGeometry {
        dispatch!(self, j => j.geometry())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn coordinate_labels(&self) -> &'static [&'static str] {
        dispatch!(self, j => j.coordinate_labels())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn velocity_labels(&self) -> &'static [&'static str] {
        dispatch!(self, j => j.velocity_labels())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn coordinate_units(&self) -> &'static [&'static str] {
        dispatch!(self, j => j.coordinate_units())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn velocity_units(&self) -> &'static [&'static str] {
        dispatch!(self, j => j.velocity_units())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn is_scalar(&self) -> bool {
        dispatch!(self, j => j.is_scalar())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn transform<S: Real>(&self, q: &[S]) -> Transform<S> {
        dispatch!(self, j => j.transform(q))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_parent<S: Real>(&self, placement: &Placement<S>, q: &[S]) -> Transform<S> {
        dispatch!(self, j => j.place_in_parent(placement, q))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_world<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> Transform<S> {
        dispatch!(self, j => j.place_in_world(placement, q, world_x_parent))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Transform<S>) {
        dispatch!(self, j => j.place(placement, q, world_x_parent))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn motion<S: Real>(&self, v: &[S]) -> Motion<S> {
        dispatch!(self, j => j.motion(v))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn has_bias(&self) -> bool {
        dispatch!(self, j => j.has_bias())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn bias<S: Real>(&self, q: &[S], v: &[S]) -> Motion<S> {
        dispatch!(self, j => j.bias(q, v))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column<S: Real>(&self, k: usize) -> Motion<S> {
        dispatch!(self, j => j.column(k))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_in<S: Real>(&self, k: usize, a_x_child: &Transform<S>) -> Motion<S> {
        dispatch!(self, j => j.column_in(k, a_x_child))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn columns_in<S: Real>(&self, a_x_child: &Transform<S>, out: &mut [S]) {
        dispatch!(self, j => j.columns_in(a_x_child, out))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_rotated<S: Real>(&self, k: usize, a_r_child: &Matrix3<S>) -> Motion<S> {
        dispatch!(self, j => j.column_rotated(k, a_r_child))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn columns_rotated<S: Real>(&self, a_r_child: &Matrix3<S>, out: &mut [S]) {
        dispatch!(self, j => j.columns_rotated(a_r_child, out))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn project<S: Real>(&self, f: &Force<S>, k: usize) -> S {
        dispatch!(self, j => j.project(f, k))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn neutral<S: Real>(&self, q: &mut [S]) {
        dispatch!(self, j => j.neutral(q))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn random(&self, limits: &JointLimits, sample: &mut dyn FnMut() -> f64, q: &mut [f64]) {
        dispatch!(self, j => j.random(limits, sample, q))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn integrate<S: Real>(&self, q: &[S], v: &[S], out: &mut [S]) {
        dispatch!(self, j => j.integrate(q, v, out))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn difference<S: Real>(&self, q0: &[S], q1: &[S], out: &mut [S]) {
        dispatch!(self, j => j.difference(q0, q1, out))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn integrate_jacobians<S: Real>(&self, q: &[S], v: &[S]) -> (Matrix6<S>, Matrix6<S>) {
        dispatch!(self, j => j.integrate_jacobians(q, v))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn difference_jacobians<S: Real>(&self, q0: &[S], q1: &[S]) -> (Matrix6<S>, Matrix6<S>) {
        dispatch!(self, j => j.difference_jacobians(q0, q1))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn unit_quaternion(&self) -> Option<usize> {
        dispatch!(self, j => j.unit_quaternion())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn rate_matrix<S: Real>(&self, q: &[S]) -> RateMatrix<S> {
        dispatch!(self, j => j.rate_matrix(q))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn rate_matrix_dot<S: Real>(&self, q: &[S], v: &[S]) -> RateMatrix<S> {
        dispatch!(self, j => j.rate_matrix_dot(q, v))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn aba_backward<S: Real>(
        &self,
        ia: &Matrix6<S>,
        pa: &Force<S>,
        c: &Motion<S>,
        tau: &[S],
        step: &mut ArticulatedStep<S>,
        to_parent: bool,
    ) -> Result<ToParent<S>, f64> {
        dispatch!(self, j => j.aba_backward(ia, pa, c, tau, step, to_parent))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn aba_forward<S: Real>(
        &self,
        step: &ArticulatedStep<S>,
        a: &Motion<S>,
        qdd: &mut [S],
    ) -> Motion<S> {
        dispatch!(self, j => j.aba_forward(step, a, qdd))
    }
}

/// The members the one-coordinate joints along or about a unit `axis` (prismatic, revolute)
/// share, for their `JointModel` impl: sizes, name, inspection text, units and the
/// articulated-body steps. `$offset` is where the axis sits in `S = [linear; angular]` (0 for a
/// translation, 3 for a rotation): for a principal axis `U = Iᴬ S` is then a signed column of
/// `Iᴬ` and its pivot scale the matching diagonal entry, with no product.
macro_rules! axis_joint_members {
    ($name:literal, $unit:literal, $rate:literal, $offset:expr) => {
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn nq(&self) -> usize {
            1
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn nv(&self) -> usize {
            1
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn type_name(&self) -> &'static str {
            $name
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn describe(&self, num: &dyn Fn(f64) -> String) -> String {
            format!("axis {}", self.axis.describe(num))
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn coordinate_units(&self) -> &'static [&'static str] {
            &[$unit]
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn velocity_units(&self) -> &'static [&'static str] {
            &[$rate]
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn aba_backward<S: Real>(
            &self,
            ia: &Matrix6<S>,
            pa: &Force<S>,
            c: &Motion<S>,
            tau: &[S],
            step: &mut ArticulatedStep<S>,
            to_parent: bool,
        ) -> Result<ToParent<S>, f64> {
            let s = self.column(0).to_vector();
            let (u, scale) = match self.axis {
                Axis::Principal { index, sign } => (
                    ia.column(index + $offset) * S::from_f64(sign),
                    ia[(index + $offset, index + $offset)],
                ),
                Axis::General(_) => (ia * s, pivot_scale(ia, &s)),
            };
            backward_one(
                &s,
                u,
                scale,
                self.project(pa, 0),
                ia,
                pa,
                c,
                tau[0],
                step,
                to_parent,
            )
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn aba_forward<S: Real>(
            &self,
            step: &ArticulatedStep<S>,
            a: &Motion<S>,
            qdd: &mut [S],
        ) -> Motion<S> {
            forward_one(self.column(0), step, a, qdd)
        }
    };
}
pub(crate) use axis_joint_members;

/// The configuration operations of a one-coordinate joint on ℝ, for its `JointModel` impl:
/// unlimited coordinates are drawn in `[-half, half)`.
macro_rules! scalar_configuration {
    ($half:expr) => {
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn neutral<S: Real>(&self, q: &mut [S]) {
            q[0] = S::zero();
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn random(&self, limits: &JointLimits, sample: &mut dyn FnMut() -> f64, q: &mut [f64]) {
            q[0] = scalar::random(limits, $half, sample);
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn integrate<S: Real>(&self, q: &[S], v: &[S], out: &mut [S]) {
            scalar::integrate(q, v, out)
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn difference<S: Real>(&self, q0: &[S], q1: &[S], out: &mut [S]) {
            scalar::difference(q0, q1, out)
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn integrate_jacobians<S: Real>(&self, _q: &[S], _v: &[S]) -> (Matrix6<S>, Matrix6<S>) {
            scalar::unit_jacobians()
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn difference_jacobians<S: Real>(&self, _q0: &[S], _q1: &[S]) -> (Matrix6<S>, Matrix6<S>) {
            scalar::difference_jacobians()
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn rate_matrix<S: Real>(&self, _q: &[S]) -> RateMatrix<S> {
            scalar::rate()
        }
        #[cfg_attr(not(debug_assertions), inline(always))]
        fn rate_matrix_dot<S: Real>(&self, _q: &[S], _v: &[S]) -> RateMatrix<S> {
            RateMatrix::zeros()
        }
    };
}
pub(crate) use scalar_configuration;

/// Shared configuration operations of the one-coordinate joints on ℝ (revolute angles are
/// not wrapped: urdyn keeps one coordinate per continuous joint).
pub(crate) mod scalar {
    use super::{JointLimits, RateMatrix};
    use nalgebra::Matrix6;
    use urdyn_spatial::Real;

    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn integrate<S: Real>(q: &[S], v: &[S], out: &mut [S]) {
        out[0] = q[0] + v[0];
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn difference<S: Real>(q0: &[S], q1: &[S], out: &mut [S]) {
        out[0] = q1[0] - q0[0];
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn unit_jacobians<S: Real>() -> (Matrix6<S>, Matrix6<S>) {
        let mut a = Matrix6::zeros();
        a[(0, 0)] = S::one();
        (a, a)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn difference_jacobians<S: Real>() -> (Matrix6<S>, Matrix6<S>) {
        let (mut a, b) = unit_jacobians();
        a[(0, 0)] = -S::one();
        (a, b)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn rate<S: Real>() -> RateMatrix<S> {
        let mut r = RateMatrix::zeros();
        r[(0, 0)] = S::one();
        r
    }
    /// Uniform within the limits when they are finite and at most [`MAX_RANDOM_SPAN`] apart;
    /// otherwise (unbounded, or limits such as ±1.7e308) uniform in a window of width
    /// `2·half` inside the limits, around 0 where they allow: always a finite, moderate value.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn random(limits: &JointLimits, half: f64, sample: &mut dyn FnMut() -> f64) -> f64 {
        let (lo, hi) = (limits.lower, limits.upper);
        if lo.is_finite() && hi.is_finite() && hi > lo && hi - lo <= super::MAX_RANDOM_SPAN {
            return lo + (hi - lo) * sample();
        }
        if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
            return half * (2.0 * sample() - 1.0);
        }
        let b = (lo.max(-half) + 2.0 * half).min(hi);
        let a = (b - 2.0 * half).max(lo);
        a + (b - a) * sample()
    }
}

/// Widest span of joint limits that random configurations are drawn across (m or rad): wider
/// limits are sampled in a window inside them (`bench`, `compare` and the tests draw states
/// of moderate size, never 1e308).
pub const MAX_RANDOM_SPAN: f64 = 1e3;

/// Position, velocity and effort limits of a 1-DoF joint (SI units; ±∞ when unbounded).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lower position limit (rad or m).
    pub lower: f64,
    /// Upper position limit (rad or m).
    pub upper: f64,
    /// Maximum effort (N·m or N).
    pub effort: f64,
    /// Maximum speed (rad/s or m/s).
    pub velocity: f64,
}

impl JointLimits {
    /// No limits at all.
    pub const UNBOUNDED: JointLimits = JointLimits {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        effort: f64::INFINITY,
        velocity: f64::INFINITY,
    };
}

/// Linear coupling of a mimic joint to its master: `q = multiplier · q_master + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coupling {
    /// Multiplier (dimensionless, or m/rad for mixed types).
    pub multiplier: f64,
    /// Offset (rad or m).
    pub offset: f64,
}

impl Coupling {
    /// The identity coupling of an independent joint.
    pub const IDENTITY: Coupling = Coupling {
        multiplier: 1.0,
        offset: 0.0,
    };
}

/// What a mimic joint follows.
#[derive(Clone, Debug, PartialEq)]
pub struct MimicOf {
    /// Name of the (independent) master joint, after resolving mimic chains.
    pub master: String,
    /// The coupling to the master.
    pub coupling: Coupling,
}

/// A moving joint of a built model (one per body except the world). Read-only: a model's
/// joints change only through [`Model::set_joint_placement`](crate::Model::set_joint_placement).
///
/// Two index spaces: the model's coordinates `q`, `v` (independent joints only;
/// [`Joint::idx_q`], [`Joint::idx_v`]) and the **tree** coordinates, where every joint,
/// mimic joints included, has its own (`idx_q_tree`, `idx_v_tree`; the algorithms' space,
/// mapped to the model's by [`MimicMap`](crate::MimicMap)). Without mimic joints they agree.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint<S: Real = f64> {
    name: String,
    kind: JointKind,
    /// `kind.nq()`, `kind.nv()` cached: read in every step of every recursion.
    nq: usize,
    nv: usize,
    placement: Placement<S>,
    idx_q: usize,
    idx_v: usize,
    idx_q_tree: usize,
    idx_v_tree: usize,
    mimic: Option<MimicOf>,
    limits: JointLimits,
    source_type: &'static str,
}

impl Joint<f64> {
    /// This joint with its placement in the scalar `T`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn cast<T: Real>(&self) -> Joint<T> {
        Joint {
            name: self.name.clone(),
            kind: self.kind,
            nq: self.nq,
            nv: self.nv,
            placement: self.placement.cast(),
            idx_q: self.idx_q,
            idx_v: self.idx_v,
            idx_q_tree: self.idx_q_tree,
            idx_v_tree: self.idx_v_tree,
            mimic: self.mimic.clone(),
            limits: self.limits,
            source_type: self.source_type,
        }
    }
}

impl<S: Real> Joint<S> {
    /// An independent joint; indices are set by the builder.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(crate) fn new(
        name: &str,
        kind: JointKind,
        placement: Transform<S>,
        limits: JointLimits,
        source_type: &'static str,
    ) -> Joint<S> {
        Joint {
            name: name.to_string(),
            kind,
            nq: kind.nq(),
            nv: kind.nv(),
            placement: Placement::new(placement),
            idx_q: 0,
            idx_v: 0,
            idx_q_tree: 0,
            idx_v_tree: 0,
            mimic: None,
            limits,
            source_type,
        }
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(crate) fn set_indices(&mut self, idx_q: usize, idx_v: usize) {
        self.idx_q = idx_q;
        self.idx_v = idx_v;
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(crate) fn set_tree_indices(&mut self, idx_q: usize, idx_v: usize) {
        self.idx_q_tree = idx_q;
        self.idx_v_tree = idx_v;
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(crate) fn set_mimic(&mut self, mimic: MimicOf) {
        self.mimic = Some(mimic);
    }

    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(crate) fn set_placement(&mut self, placement: Transform<S>) {
        self.placement = Placement::new(placement);
    }

    /// Joint name (URDF `<joint name>`; `root_joint` for an added floating base).
    #[inline]
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Kind and axis.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn kind(&self) -> &JointKind {
        &self.kind
    }
    /// `ᵖX_J`: joint frame in the parent **body** frame (fixed joints above already folded in).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn placement(&self) -> &Transform<S> {
        self.placement.transform()
    }
    /// `ᵖX_J` with the class of its rotation.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn placement_with_class(&self) -> &Placement<S> {
        &self.placement
    }
    /// Index of the first configuration coordinate in the model's `q` (the master's, for a
    /// mimic joint).
    #[inline]
    pub fn idx_q(&self) -> usize {
        self.idx_q
    }
    /// Index of the first velocity coordinate in the model's `v` (the master's, for a mimic
    /// joint).
    #[inline]
    pub fn idx_v(&self) -> usize {
        self.idx_v
    }
    /// Index of the first configuration coordinate in the tree configuration.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn idx_q_tree(&self) -> usize {
        self.idx_q_tree
    }
    /// Index of the first velocity coordinate in the tree velocity.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn idx_v_tree(&self) -> usize {
        self.idx_v_tree
    }
    /// Number of configuration coordinates of the kind.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn nq(&self) -> usize {
        self.nq
    }
    /// Number of velocity coordinates of the kind.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// `Some` when this joint mimics another and has no coordinate of its own.
    #[inline]
    pub fn mimic(&self) -> Option<&MimicOf> {
        self.mimic.as_ref()
    }
    /// Coupling of this joint to the coordinate at `idx_q`/`idx_v` (identity unless mimic).
    #[inline]
    pub fn coupling(&self) -> Coupling {
        self.mimic
            .as_ref()
            .map_or(Coupling::IDENTITY, |m| m.coupling)
    }
    /// Limits (unbounded for continuous, planar and floating joints).
    #[inline]
    pub fn limits(&self) -> &JointLimits {
        &self.limits
    }
    /// The source type this joint came from (`revolute`, `continuous`, `prismatic`, …).
    #[inline]
    pub fn source_type(&self) -> &'static str {
        self.source_type
    }

    /// This joint's own configuration within a **tree** configuration.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn q_of<'a, T>(&self, q_tree: &'a [T]) -> &'a [T] {
        &q_tree[self.idx_q_tree..self.idx_q_tree + self.nq]
    }
    /// This joint's own velocity-space slice within a **tree** velocity-space vector.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn v_of<'a, T>(&self, v_tree: &'a [T]) -> &'a [T] {
        &v_tree[self.idx_v_tree..self.idx_v_tree + self.nv]
    }

    // The placements take the 1-DoF kinds' specialised paths and compose the others from
    // their joint motion `X_J(q)` (computed out of line): every arm then yields its transform
    // in registers. A plain five-way dispatch, or out-of-line placements of the rare kinds,
    // merge results through memory and measured up to 40 % slower on FK.

    /// `ᵖX_i = ᵖX_J · X_J(q)` from the joint's own configuration.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn place_in_parent(&self, q: &[S]) -> Transform<S> {
        match &self.kind {
            JointKind::Revolute(r) => r.place_in_parent(&self.placement, q),
            JointKind::Prismatic(p) => p.place_in_parent(&self.placement, q),
            kind => general_place_in_parent(kind, &self.placement, q),
        }
    }
    /// [`Joint::place_in_parent`] for a joint whose parent is the world, where the free
    /// joint of a floating base sits: that kind is inlined here too (the world-frame passes
    /// use this; inlining it in `place_in_parent` measured 3–7 % slower on RNEA).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn place_in_world_root(&self, q: &[S]) -> Transform<S> {
        match &self.kind {
            JointKind::Floating(_) => {
                compose_placement(&self.placement, Floating::motion_transform(q))
            }
            _ => self.place_in_parent(q),
        }
    }
    /// `⁰X_i` from the joint's own configuration and the parent's world placement.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn place_in_world(&self, q: &[S], world_x_parent: &Transform<S>) -> Transform<S> {
        match &self.kind {
            JointKind::Revolute(r) => r.place_in_world(&self.placement, q, world_x_parent),
            JointKind::Prismatic(p) => p.place_in_world(&self.placement, q, world_x_parent),
            kind => world_x_parent * &general_place_in_parent(kind, &self.placement, q),
        }
    }
    /// `(⁰X_i, dᵢ)`: [`Joint::place_in_world`] and the offset `dᵢ = ⁰R_λ ᵖpᵢ` of the body's
    /// origin from its parent's (`⁰pᵢ = ⁰p_λ + dᵢ`), formed from the joint's own placement
    /// rather than as a difference of world positions (so it does not lose `ε|p|` far out).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn place_in_world_with_offset(
        &self,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Vector3<S>) {
        match &self.kind {
            JointKind::Revolute(r) => {
                r.place_in_world_with_offset(&self.placement, q, world_x_parent)
            }
            JointKind::Prismatic(p) => {
                p.place_in_world_with_offset(&self.placement, q, world_x_parent)
            }
            kind => offset_placement(
                world_x_parent,
                &general_place_in_parent(kind, &self.placement, q),
            ),
        }
    }
    /// `(ᵖX_i, ⁰X_i)` together.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn place(&self, q: &[S], world_x_parent: &Transform<S>) -> (Transform<S>, Transform<S>) {
        match &self.kind {
            JointKind::Revolute(r) => r.place(&self.placement, q, world_x_parent),
            JointKind::Prismatic(p) => p.place(&self.placement, q, world_x_parent),
            kind => {
                let x = general_place_in_parent(kind, &self.placement, q);
                (x, world_x_parent * &x)
            }
        }
    }
}

#[cfg(test)]
mod tests;
