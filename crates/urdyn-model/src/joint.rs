//! Joint models: how a joint's coordinates move its child body relative to its parent.
//!
//! Every joint `i` connects parent body `λ(i)` to body `i`. With `ᵖX_J` the constant joint
//! placement (URDF `<origin>`) and `X_J(q)` the joint motion, the body frame is
//! `ᵖX_i = ᵖX_J · X_J(q)`. The motion subspace `S` (6 × nv, `[v; ω]` order) is expressed in the
//! **child body frame** and is constant there for every joint type below, so the joint bias
//! acceleration `c_J = Ṡ q̇` is zero and body velocities obey `v_i = ⁱX_λ v_λ + S q̇ᵢ`.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use urdyn_spatial::{
    Force, Motion, Transform, mul_axis_rotation, mul_principal_rotation, principal_rotation,
    rotation_about_axis, sin_cos,
};

/// A joint axis, kept specialised when it is a (signed) principal axis of the joint frame,
/// which is the case for most joints of real robots and costs less to evaluate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Axis {
    /// `sign · e_index` with `index` 0, 1, 2 for x, y, z and `sign` ±1.
    Principal {
        /// 0 = x, 1 = y, 2 = z.
        index: usize,
        /// +1 or −1.
        sign: f64,
    },
    /// Any other unit vector (in joint-frame coordinates).
    General(Vector3<f64>),
}

impl Axis {
    /// Classifies a **unit** vector: exact principal axes become [`Axis::Principal`].
    pub fn from_unit(a: Vector3<f64>) -> Axis {
        for index in 0..3 {
            let others_zero = (0..3).all(|k| k == index || a[k] == 0.0);
            if others_zero && a[index].abs() == 1.0 {
                return Axis::Principal {
                    index,
                    sign: a[index],
                };
            }
        }
        Axis::General(a)
    }

    /// The unit vector in joint-frame coordinates.
    #[inline]
    pub fn vector(&self) -> Vector3<f64> {
        match *self {
            // Built whole (not by an indexed store into a zero vector, which defeats
            // store-to-load forwarding when the vector is read back as a pair of lanes).
            Axis::Principal { index: 0, sign } => Vector3::new(sign, 0.0, 0.0),
            Axis::Principal { index: 1, sign } => Vector3::new(0.0, sign, 0.0),
            Axis::Principal { sign, .. } => Vector3::new(0.0, 0.0, sign),
            Axis::General(v) => v,
        }
    }

    /// Rotation by `angle` (rad) about this axis.
    #[inline]
    pub fn rotation(&self, angle: f64) -> Matrix3<f64> {
        match *self {
            Axis::Principal { index, sign } => {
                let (s, c) = sin_cos(sign * angle);
                principal_rotation(index, s, c)
            }
            Axis::General(a) => rotation_about_axis(&a, angle),
        }
    }

    /// `a · x` for a vector `x` in joint-frame coordinates.
    #[inline]
    pub fn dot(&self, x: &Vector3<f64>) -> f64 {
        match *self {
            Axis::Principal { index, sign } => sign * x[index],
            Axis::General(a) => a.dot(x),
        }
    }
}

/// Column `k` of `r`, read element by element for a constant `k` in each arm: an indexed
/// 16-byte load of a matrix just written to the stack misses store-to-load forwarding.
#[inline(always)]
fn principal_column(r: &Matrix3<f64>, k: usize) -> Vector3<f64> {
    match k {
        0 => Vector3::new(r[(0, 0)], r[(1, 0)], r[(2, 0)]),
        1 => Vector3::new(r[(0, 1)], r[(1, 1)], r[(2, 1)]),
        _ => Vector3::new(r[(0, 2)], r[(1, 2)], r[(2, 2)]),
    }
}

/// The type of a moving joint, with its number of configuration (`nq`) and velocity (`nv`)
/// coordinates. Fixed joints never appear here: they are merged when the model is built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// Rotation about `axis` by `q` rad (URDF `revolute` and `continuous`). nq = nv = 1.
    Revolute(Axis),
    /// Translation along `axis` by `q` m. nq = nv = 1.
    Prismatic(Axis),
    /// Motion in the joint frame's xy-plane: `q = [x, y, θ]` (m, m, rad) with
    /// `X_J = Trans(x, y, 0) · Rot_z(θ)`; velocity `v = [vx, vy, ω]` in the **child** frame,
    /// so `[ẋ, ẏ] = Rot(θ) [vx, vy]` and `θ̇ = ω`. nq = nv = 3.
    Planar,
    /// Free motion: `q = [x, y, z, qx, qy, qz, qw]` (position in the parent frame, m; unit
    /// quaternion, **scalar last**), velocity `v = [v; ω]` of the child body expressed in the
    /// **child** frame (Pinocchio's free-flyer convention). nq = 7, nv = 6.
    Floating,
}

impl JointKind {
    /// Number of configuration coordinates.
    #[inline]
    pub fn nq(&self) -> usize {
        match self {
            JointKind::Revolute(_) | JointKind::Prismatic(_) => 1,
            JointKind::Planar => 3,
            JointKind::Floating => 7,
        }
    }

    /// Number of velocity coordinates.
    #[inline]
    pub fn nv(&self) -> usize {
        match self {
            JointKind::Revolute(_) | JointKind::Prismatic(_) => 1,
            JointKind::Planar => 3,
            JointKind::Floating => 6,
        }
    }

    /// Short type name (`revolute`, `prismatic`, `planar`, `floating`).
    pub fn type_name(&self) -> &'static str {
        match self {
            JointKind::Revolute(_) => "revolute",
            JointKind::Prismatic(_) => "prismatic",
            JointKind::Planar => "planar",
            JointKind::Floating => "floating",
        }
    }

    /// Joint motion `X_J(q)` for the joint's own coordinates `q` (length `nq`).
    #[inline]
    pub fn transform(&self, q: &[f64]) -> Transform {
        match self {
            JointKind::Revolute(axis) => Transform::new(axis.rotation(q[0]), Vector3::zeros()),
            JointKind::Prismatic(axis) => Transform::new(Matrix3::identity(), axis.vector() * q[0]),
            JointKind::Planar => {
                let (s, c) = sin_cos(q[2]);
                Transform::new(
                    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
                    Vector3::new(q[0], q[1], 0.0),
                )
            }
            JointKind::Floating => {
                let quat = nalgebra::Quaternion::new(q[6], q[3], q[4], q[5]);
                let rot = UnitQuaternion::from_quaternion(quat);
                Transform::new(
                    rot.to_rotation_matrix().into_inner(),
                    Vector3::new(q[0], q[1], q[2]),
                )
            }
        }
    }

    /// `placement · X_J(q)`: the body frame in the parent body frame, with the product
    /// specialised for principal axes (a rotation about a frame axis mixes two columns only).
    #[inline(always)]
    pub fn placed_transform(&self, placement: &Transform, q: &[f64]) -> Transform {
        match self {
            JointKind::Revolute(Axis::Principal { index, sign }) => {
                let (s, c) = sin_cos(sign * q[0]);
                Transform::new(
                    mul_principal_rotation(&placement.rotation, *index, s, c),
                    placement.translation,
                )
            }
            JointKind::Prismatic(Axis::Principal { index, sign }) => Transform::new(
                placement.rotation,
                placement.translation + placement.rotation.column(*index) * (sign * q[0]),
            ),
            _ => *placement * self.transform(q),
        }
    }

    /// `S · v` for the joint's own velocity coordinates `v` (length `nv`), in the child frame.
    #[inline(always)]
    pub fn motion(&self, v: &[f64]) -> Motion {
        match self {
            JointKind::Revolute(axis) => Motion::new(Vector3::zeros(), axis.vector() * v[0]),
            JointKind::Prismatic(axis) => Motion::new(axis.vector() * v[0], Vector3::zeros()),
            JointKind::Planar => {
                Motion::new(Vector3::new(v[0], v[1], 0.0), Vector3::new(0.0, 0.0, v[2]))
            }
            JointKind::Floating => Motion::new(
                Vector3::new(v[0], v[1], v[2]),
                Vector3::new(v[3], v[4], v[5]),
            ),
        }
    }

    /// Column `k` of `S` expressed in frame `A` through `a_x_child` (`ᴬX_i`), i.e.
    /// `ᴬX_i Sₖ`; for a principal axis `k` this is a signed column of `ᴬR_i` (and its moment
    /// `p × ω`), without a matrix product.
    #[inline(always)]
    pub fn column_in(&self, k: usize, a_x_child: &Transform) -> Motion {
        match self {
            JointKind::Revolute(Axis::Principal { index, sign }) => {
                let w = principal_column(&a_x_child.rotation, *index) * *sign;
                Motion::new(a_x_child.translation.cross(&w), w)
            }
            JointKind::Prismatic(Axis::Principal { index, sign }) => Motion::new(
                principal_column(&a_x_child.rotation, *index) * *sign,
                Vector3::zeros(),
            ),
            // Columns of S = 1₆: the child's axes as translations, then as rotations.
            JointKind::Floating if k < 3 => {
                Motion::new(principal_column(&a_x_child.rotation, k), Vector3::zeros())
            }
            JointKind::Floating => {
                let w = principal_column(&a_x_child.rotation, k - 3);
                Motion::new(a_x_child.translation.cross(&w), w)
            }
            _ => a_x_child.act_motion(&self.column(k)),
        }
    }

    /// Column `k` of `S` (child frame).
    #[inline]
    pub fn column(&self, k: usize) -> Motion {
        match self {
            JointKind::Revolute(axis) => Motion::new(Vector3::zeros(), axis.vector()),
            JointKind::Prismatic(axis) => Motion::new(axis.vector(), Vector3::zeros()),
            JointKind::Planar => {
                let mut m = Motion::zero();
                match k {
                    0 => m.linear.x = 1.0,
                    1 => m.linear.y = 1.0,
                    _ => m.angular.z = 1.0,
                }
                m
            }
            JointKind::Floating => {
                let mut m = Motion::zero();
                if k < 3 {
                    m.linear[k] = 1.0;
                } else {
                    m.angular[k - 3] = 1.0;
                }
                m
            }
        }
    }

    /// `(Sᵀ f)_k`: the generalized force along column `k` of a spatial force in the child frame.
    #[inline]
    pub fn project(&self, f: &Force, k: usize) -> f64 {
        match self {
            JointKind::Revolute(axis) => axis.dot(&f.angular),
            JointKind::Prismatic(axis) => axis.dot(&f.linear),
            JointKind::Planar => match k {
                0 => f.linear.x,
                1 => f.linear.y,
                _ => f.angular.z,
            },
            JointKind::Floating => {
                if k < 3 {
                    f.linear[k]
                } else {
                    f.angular[k - 3]
                }
            }
        }
    }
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

/// The structure of a joint placement's rotation `ᵖR_J`, decided from its exact entries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlacementRotation {
    /// Exactly the identity (most joints of real robots).
    Identity,
    /// A rotation about principal axis `k` (0 = x, 1 = y, 2 = z): row and column `k` are
    /// exactly `e_k`, as for an URDF `rpy` with a single non-zero angle.
    AboutAxis(usize),
    /// Anything else.
    General,
}

impl PlacementRotation {
    /// Classifies a rotation matrix by its exact entries.
    pub fn classify(r: &Matrix3<f64>) -> PlacementRotation {
        if *r == Matrix3::identity() {
            return PlacementRotation::Identity;
        }
        for k in 0..3 {
            if (0..3).all(|m| r[(k, m)] == f64::from(m == k) && r[(m, k)] == f64::from(m == k)) {
                return PlacementRotation::AboutAxis(k);
            }
        }
        PlacementRotation::General
    }
}

/// A moving joint of the model (one per body except the world).
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Joint name (URDF `<joint name>`; `root_joint` for an added floating base).
    pub name: String,
    /// Type and axis.
    pub kind: JointKind,
    /// `ᵖX_J`: joint frame in the parent **body** frame (fixed joints above already folded in).
    /// Change it through [`Joint::set_placement`], which keeps
    /// [`Joint::placement_rotation`] in step.
    pub placement: Transform,
    /// Derived from `placement`: the structure of its rotation, which lets [`Joint::place`]
    /// skip most of a 3×3 product.
    pub placement_rotation: PlacementRotation,
    /// Index of the first configuration coordinate in `q` (of the master, for a mimic joint).
    pub idx_q: usize,
    /// Index of the first velocity coordinate in `v` (of the master, for a mimic joint).
    pub idx_v: usize,
    /// Index of this joint's first column in the tree (unreduced) velocity space; equals
    /// `idx_v` unless the model has mimic joints.
    pub idx_tree_v: usize,
    /// `Some` when this joint mimics another and has no coordinate of its own.
    pub mimic: Option<MimicOf>,
    /// Limits of a 1-DoF joint (unbounded for continuous, planar and floating joints).
    pub limits: JointLimits,
    /// The URDF type this joint came from (`revolute`, `continuous`, `prismatic`, …).
    pub source_type: &'static str,
}

/// What a mimic joint follows.
#[derive(Clone, Debug, PartialEq)]
pub struct MimicOf {
    /// Name of the (independent) master joint, after resolving mimic chains.
    pub master: String,
    /// The coupling to the master.
    pub coupling: Coupling,
}

impl Joint {
    /// Coupling of this joint to the coordinate at `idx_q`/`idx_v` (identity unless mimic).
    #[inline]
    pub fn coupling(&self) -> Coupling {
        self.mimic
            .as_ref()
            .map_or(Coupling::IDENTITY, |m| m.coupling)
    }

    /// An independent joint with the classification of `placement` derived; its coordinate
    /// indices are 0 until the model builder numbers the coordinates.
    pub fn new(
        name: &str,
        kind: JointKind,
        placement: Transform,
        limits: JointLimits,
        source_type: &'static str,
    ) -> Joint {
        Joint {
            name: name.to_string(),
            kind,
            placement,
            placement_rotation: PlacementRotation::classify(&placement.rotation),
            idx_q: 0,
            idx_v: 0,
            idx_tree_v: 0,
            mimic: None,
            limits,
            source_type,
        }
    }

    /// Sets `placement` and the classification derived from it.
    pub fn set_placement(&mut self, placement: Transform) {
        self.placement = placement;
        self.placement_rotation = PlacementRotation::classify(&placement.rotation);
    }

    /// This joint's own configuration (length nq) within the generalized `q`: a sub-slice of
    /// `q`, or for a mimic joint `multiplier · q_master + offset` written to `out`.
    #[inline]
    pub fn joint_q<'a>(&self, q: &'a [f64], out: &'a mut [f64; 7]) -> &'a [f64] {
        match &self.mimic {
            Some(m) => {
                out[0] = m.coupling.multiplier * q[self.idx_q] + m.coupling.offset;
                &out[..1]
            }
            None => &q[self.idx_q..self.idx_q + self.kind.nq()],
        }
    }

    /// `ᵖX_i = ᵖX_J · X_J(q)`: the child body's placement in its parent body frame from the
    /// joint's own configuration `q` (length nq, see [`Joint::joint_q`]).
    ///
    /// Specialised for the common case of a revolute joint about a principal axis whose
    /// placement is a pure translation: then `ᵖR_i = Rot_k(q)` is written down directly.
    #[inline(always)]
    pub fn place_in_parent(&self, q: &[f64]) -> Transform {
        match (self.kind, self.placement_rotation) {
            (JointKind::Revolute(Axis::Principal { index, sign }), PlacementRotation::Identity) => {
                let (s, c) = sin_cos(sign * q[0]);
                Transform::new(principal_rotation(index, s, c), self.placement.translation)
            }
            (kind, PlacementRotation::Identity) => {
                // ᵖX_J = (1, t): ᵖX_i = (R_J, t + t_J), no rotation product.
                let x = kind.transform(q);
                Transform::new(x.rotation, self.placement.translation + x.translation)
            }
            (kind, _) => kind.placed_transform(&self.placement, q),
        }
    }

    /// `⁰X_i = ⁰X_λ · ᵖX_J · X_J(q)`: the child body's placement in the world from the joint's
    /// own configuration `q` (length nq, see [`Joint::joint_q`]) and the parent's world
    /// placement `world_x_parent`.
    ///
    /// For a revolute joint about a principal axis `k` the rotation is
    /// `⁰R_λ · ᵖR_J · Rot_k(q)` evaluated as column mixes: 12 multiplications when `ᵖR_J = 1`,
    /// 24 when `ᵖR_J` is a rotation about one principal axis, 39 in general.
    #[inline(always)]
    pub fn place_in_world(&self, q: &[f64], world_x_parent: &Transform) -> Transform {
        match self.kind {
            JointKind::Revolute(Axis::Principal { index, sign }) => {
                let (s, c) = sin_cos(sign * q[0]);
                self.revolute_in_world(index, s, c, world_x_parent)
            }
            _ => world_x_parent * &self.place_in_parent(q),
        }
    }

    /// [`Joint::place_in_world`] of a revolute joint about principal axis `index` turned by
    /// an angle with sine `s` and cosine `c`.
    #[inline(always)]
    fn revolute_in_world(
        &self,
        index: usize,
        s: f64,
        c: f64,
        world_x_parent: &Transform,
    ) -> Transform {
        let wr = &world_x_parent.rotation;
        let r = match self.placement_rotation {
            PlacementRotation::Identity => *wr,
            PlacementRotation::AboutAxis(k) => mul_axis_rotation(wr, k, &self.placement.rotation),
            PlacementRotation::General => wr * self.placement.rotation,
        };
        Transform::new(
            mul_principal_rotation(&r, index, s, c),
            wr * self.placement.translation + world_x_parent.translation,
        )
    }

    /// `(ᵖX_i, ⁰X_i)`: [`Joint::place_in_parent`] and [`Joint::place_in_world`] together.
    #[inline(always)]
    pub fn place(&self, q: &[f64], world_x_parent: &Transform) -> (Transform, Transform) {
        match self.kind {
            JointKind::Revolute(Axis::Principal { index, sign }) => {
                let (s, c) = sin_cos(sign * q[0]);
                let local = match self.placement_rotation {
                    PlacementRotation::Identity => principal_rotation(index, s, c),
                    _ => mul_principal_rotation(&self.placement.rotation, index, s, c),
                };
                (
                    Transform::new(local, self.placement.translation),
                    self.revolute_in_world(index, s, c, world_x_parent),
                )
            }
            _ => {
                let x = self.place_in_parent(q);
                (x, world_x_parent * &x)
            }
        }
    }

    /// This joint's own velocity-like coordinates (q̇, q̈; length nv) within a generalized
    /// velocity-space vector: a sub-slice of `v`, or for a mimic joint `multiplier · v_master`
    /// written to `out` (offsets do not apply).
    #[inline]
    pub fn joint_v<'a>(&self, v: &'a [f64], out: &'a mut [f64; 6]) -> &'a [f64] {
        match &self.mimic {
            Some(m) => {
                out[0] = m.coupling.multiplier * v[self.idx_v];
                &out[..1]
            }
            None => &v[self.idx_v..self.idx_v + self.kind.nv()],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placed_transform_matches_the_product() {
        let placement = Transform::new(
            urdyn_spatial::rpy_to_matrix(0.3, -0.2, 1.1),
            Vector3::new(0.1, 0.2, -0.3),
        );
        for index in 0..3 {
            for sign in [1.0, -1.0] {
                for kind in [
                    JointKind::Revolute(Axis::Principal { index, sign }),
                    JointKind::Prismatic(Axis::Principal { index, sign }),
                ] {
                    let fast = kind.placed_transform(&placement, &[0.7]);
                    let slow = placement * kind.transform(&[0.7]);
                    assert!(
                        (fast.rotation - slow.rotation).norm() < 1e-15
                            && (fast.translation - slow.translation).norm() < 1e-15
                    );
                }
            }
        }
    }

    #[test]
    fn specialised_placements_match_the_products() {
        let parent = Transform::new(
            urdyn_spatial::rpy_to_matrix(-0.4, 0.9, 2.1),
            Vector3::new(-0.3, 0.5, 0.2),
        );
        let rotations = [
            (Matrix3::identity(), PlacementRotation::Identity),
            (
                urdyn_spatial::rpy_to_matrix(std::f64::consts::FRAC_PI_2, 0.0, 0.0),
                PlacementRotation::AboutAxis(0),
            ),
            (
                urdyn_spatial::rpy_to_matrix(0.0, -0.7, 0.0),
                PlacementRotation::AboutAxis(1),
            ),
            (
                urdyn_spatial::rpy_to_matrix(0.0, 0.0, 2.5),
                PlacementRotation::AboutAxis(2),
            ),
            (
                urdyn_spatial::rpy_to_matrix(0.3, -0.2, 1.1),
                PlacementRotation::General,
            ),
        ];
        for (rotation, class) in rotations {
            assert_eq!(PlacementRotation::classify(&rotation), class);
            let mut joint = Joint::new(
                "j",
                JointKind::Planar,
                Transform::identity(),
                JointLimits::UNBOUNDED,
                "revolute",
            );
            assert_eq!(joint.placement_rotation, PlacementRotation::Identity);
            joint.set_placement(Transform::new(rotation, Vector3::new(0.1, 0.2, -0.3)));
            assert_eq!(joint.placement_rotation, class);
            for index in 0..3 {
                for sign in [1.0, -1.0] {
                    for kind in [
                        JointKind::Revolute(Axis::Principal { index, sign }),
                        JointKind::Prismatic(Axis::Principal { index, sign }),
                        JointKind::Revolute(Axis::General(Vector3::new(0.6, 0.0, 0.8))),
                    ] {
                        joint.kind = kind;
                        let q = [0.7];
                        let local = joint.placement * kind.transform(&q);
                        let world = parent * local;
                        let close = |a: &Transform, b: &Transform| {
                            (a.rotation - b.rotation).norm() < 1e-15
                                && (a.translation - b.translation).norm() < 1e-15
                        };
                        let (l, w) = joint.place(&q, &parent);
                        assert!(close(&l, &local) && close(&w, &world), "{kind:?} {class:?}");
                        assert!(close(&joint.place_in_parent(&q), &local));
                        assert!(close(&joint.place_in_world(&q, &parent), &world));
                    }
                }
            }
        }
    }

    #[test]
    fn principal_axes_match_general_rotations() {
        for index in 0..3 {
            for sign in [1.0, -1.0] {
                let p = Axis::Principal { index, sign };
                let g = Axis::General(p.vector());
                assert!((p.rotation(0.83) - g.rotation(0.83)).norm() < 1e-15);
            }
        }
        assert!(matches!(
            Axis::from_unit(Vector3::new(0.0, -1.0, 0.0)),
            Axis::Principal { index: 1, .. }
        ));
        assert!(matches!(
            Axis::from_unit(Vector3::new(0.6, 0.8, 0.0)),
            Axis::General(_)
        ));
    }
}
