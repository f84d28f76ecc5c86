//! Revolute joint: rotation by `q` rad about a unit axis `a` of the joint frame (URDF
//! `revolute` and `continuous`). nq = nv = 1, `X_J(q) = (Rot(a, q), 0)`, `S = [0; a]`.

use super::{
    ArticulatedStep, Axis, JointLimits, JointModel, MotionGeometry, Placement, PlacementRotation,
    RateMatrix, ToParent, backward_one, forward_one, pivot_scale, scalar,
};
use nalgebra::{Matrix3, Matrix6, Vector3};
use urdyn_spatial::{
    Force, Motion, Real, Transform, mul_axis_rotation, mul_principal_rotation, principal_rotation,
    sin_cos,
};

/// Rotation about `axis` (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Revolute {
    /// The rotation axis in the joint frame.
    pub axis: Axis,
}

impl Revolute {
    /// `⁰X_i` for a principal axis `index` turned by an angle with sine `s`, cosine `c`:
    /// `⁰R_λ · ᵖR_J · Rot_k(q)` as column mixes — 12 multiplications when `ᵖR_J = 1`, 24 when
    /// it is a rotation about one principal axis, 39 in general.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn principal_in_world<S: Real>(
        placement: &Placement<S>,
        index: usize,
        s: S,
        c: S,
        world_x_parent: &Transform<S>,
    ) -> Transform<S> {
        // The arithmetic of `principal_in_world_with_offset`, written out: delegating to it
        // (and dropping the offset) cost FK and the Jacobians 1–3 % of their instructions.
        let wr = &world_x_parent.rotation;
        let p = placement.transform();
        let r = match placement.rotation_class() {
            PlacementRotation::Identity => *wr,
            PlacementRotation::AboutAxis(k) => mul_axis_rotation(wr, k, &p.rotation),
            PlacementRotation::General => wr * p.rotation,
        };
        Transform::new(
            mul_principal_rotation(&r, index, s, c),
            wr * p.translation + world_x_parent.translation,
        )
    }

    /// [`principal_in_world`](Self::principal_in_world) and the offset `d = ⁰R_λ t` of the
    /// body's origin from its parent's (`⁰p_i = ⁰p_λ + d`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn principal_in_world_with_offset<S: Real>(
        placement: &Placement<S>,
        index: usize,
        s: S,
        c: S,
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Vector3<S>) {
        let wr = &world_x_parent.rotation;
        let p = placement.transform();
        let r = match placement.rotation_class() {
            PlacementRotation::Identity => *wr,
            PlacementRotation::AboutAxis(k) => mul_axis_rotation(wr, k, &p.rotation),
            PlacementRotation::General => wr * p.rotation,
        };
        let d = wr * p.translation;
        (
            Transform::new(
                mul_principal_rotation(&r, index, s, c),
                d + world_x_parent.translation,
            ),
            d,
        )
    }

    /// `(⁰X_i, d)`: [`JointModel::place_in_world`] and the offset `d = ⁰R_λ ᵖp_i` of the
    /// body's origin from its parent's, formed from the placement (not as a difference of
    /// world positions).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn place_in_world_with_offset<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Vector3<S>) {
        match self.axis {
            Axis::Principal { index, sign } => {
                let (s, c) = sin_cos(S::from_f64(sign) * q[0]);
                Self::principal_in_world_with_offset(placement, index, s, c, world_x_parent)
            }
            Axis::General(_) => {
                super::offset_placement(world_x_parent, &self.place_in_parent(placement, q))
            }
        }
    }
}

impl JointModel for Revolute {
    super::axis_joint_members!("revolute", "rad", "rad/s", 3);
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn geometry(&self) -> MotionGeometry {
        MotionGeometry::Rotation(self.axis.vector())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn transform<S: Real>(&self, q: &[S]) -> Transform<S> {
        Transform::new(self.axis.rotation(q[0]), Vector3::zeros())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_parent<S: Real>(&self, placement: &Placement<S>, q: &[S]) -> Transform<S> {
        let p = placement.transform();
        match (self.axis, placement.rotation_class()) {
            (Axis::Principal { index, sign }, PlacementRotation::Identity) => {
                let (s, c) = sin_cos(S::from_f64(sign) * q[0]);
                Transform::new(principal_rotation(index, s, c), p.translation)
            }
            (Axis::Principal { index, sign }, _) => {
                let (s, c) = sin_cos(S::from_f64(sign) * q[0]);
                Transform::new(
                    mul_principal_rotation(&p.rotation, index, s, c),
                    p.translation,
                )
            }
            (Axis::General(_), PlacementRotation::Identity) => {
                Transform::new(self.axis.rotation(q[0]), p.translation)
            }
            (Axis::General(_), _) => *p * self.transform(q),
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_world<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> Transform<S> {
        match self.axis {
            Axis::Principal { index, sign } => {
                let (s, c) = sin_cos(S::from_f64(sign) * q[0]);
                Self::principal_in_world(placement, index, s, c, world_x_parent)
            }
            Axis::General(_) => world_x_parent * &self.place_in_parent(placement, q),
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Transform<S>) {
        match self.axis {
            Axis::Principal { index, sign } => {
                let (s, c) = sin_cos(S::from_f64(sign) * q[0]);
                let p = placement.transform();
                let local = match placement.rotation_class() {
                    PlacementRotation::Identity => principal_rotation(index, s, c),
                    _ => mul_principal_rotation(&p.rotation, index, s, c),
                };
                (
                    Transform::new(local, p.translation),
                    Self::principal_in_world(placement, index, s, c, world_x_parent),
                )
            }
            Axis::General(_) => {
                let x = self.place_in_parent(placement, q);
                (x, world_x_parent * &x)
            }
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn motion<S: Real>(&self, v: &[S]) -> Motion<S> {
        Motion::new(Vector3::zeros(), self.axis.vector_in() * v[0])
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column<S: Real>(&self, _k: usize) -> Motion<S> {
        Motion::new(Vector3::zeros(), self.axis.vector_in())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_in<S: Real>(&self, _k: usize, a_x_child: &Transform<S>) -> Motion<S> {
        let w = self.axis.rotated(&a_x_child.rotation);
        Motion::new(a_x_child.translation.cross(&w), w)
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_rotated<S: Real>(&self, _k: usize, a_r_child: &Matrix3<S>) -> Motion<S> {
        Motion::new(Vector3::zeros(), self.axis.rotated(a_r_child))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn project<S: Real>(&self, f: &Force<S>, _k: usize) -> S {
        self.axis.dot(&f.angular)
    }
    super::scalar_configuration!(std::f64::consts::PI);
}
