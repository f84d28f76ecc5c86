//! Prismatic joint: translation by `q` m along a unit axis `a` of the joint frame (URDF
//! `prismatic`). nq = nv = 1, `X_J(q) = (1, q a)`, `S = [a; 0]`.

use super::{
    ArticulatedStep, Axis, JointLimits, JointModel, MotionGeometry, Placement, PlacementRotation,
    RateMatrix, ToParent, backward_one, forward_one, pivot_scale, scalar,
};
use nalgebra::{Matrix3, Matrix6, Vector3};
use urdyn_spatial::{Force, Motion, Real, Transform, mul_axis_rotation};

/// Translation along `axis` (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prismatic {
    /// The translation axis in the joint frame.
    pub axis: Axis,
}

impl Prismatic {
    /// `(⁰X_i, d)`: [`JointModel::place_in_world`] and the offset `d = ⁰R_λ (t + q ᵖR_J a)`
    /// of the body's origin from its parent's, formed from the placement (not as a
    /// difference of world positions).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn place_in_world_with_offset<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Vector3<S>) {
        // ⁰X_λ · (ᵖR_J, t + q ᵖR_J a) = (⁰R_λ ᵖR_J, ⁰R_λ t + q ⁰R_λ ᵖR_J a + ⁰p_λ), with the
        // rotation product specialised on the placement's class.
        let p = placement.transform();
        let wr = &world_x_parent.rotation;
        let r = match placement.rotation_class() {
            PlacementRotation::Identity => *wr,
            PlacementRotation::AboutAxis(k) => mul_axis_rotation(wr, k, &p.rotation),
            PlacementRotation::General => wr * p.rotation,
        };
        let d = wr * p.translation + self.axis.rotated(&r) * q[0];
        (Transform::new(r, d + world_x_parent.translation), d)
    }
}

impl JointModel for Prismatic {
    super::axis_joint_members!("prismatic", "m", "m/s", 0);
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn geometry(&self) -> MotionGeometry {
        MotionGeometry::Translation(self.axis.vector())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn transform<S: Real>(&self, q: &[S]) -> Transform<S> {
        Transform::new(Matrix3::identity(), self.axis.vector_in() * q[0])
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_parent<S: Real>(&self, placement: &Placement<S>, q: &[S]) -> Transform<S> {
        // ᵖX_J · (1, q a) = (ᵖR_J, t + q ᵖR_J a): no rotation product at all.
        let p = placement.transform();
        Transform::new(
            p.rotation,
            p.translation + self.axis.rotated(&p.rotation) * q[0],
        )
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place_in_world<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> Transform<S> {
        // `place_in_world_with_offset` written out (delegating to it cost FK and the
        // Jacobians 1–3 % of their instructions): ⁰X_λ · (ᵖR_J, t + q ᵖR_J a) =
        // (⁰R_λ ᵖR_J, ⁰R_λ t + q ⁰R_λ ᵖR_J a + ⁰p_λ), the rotation product specialised on the
        // placement's class.
        let p = placement.transform();
        let wr = &world_x_parent.rotation;
        let r = match placement.rotation_class() {
            PlacementRotation::Identity => *wr,
            PlacementRotation::AboutAxis(k) => mul_axis_rotation(wr, k, &p.rotation),
            PlacementRotation::General => wr * p.rotation,
        };
        Transform::new(
            r,
            wr * p.translation + self.axis.rotated(&r) * q[0] + world_x_parent.translation,
        )
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn place<S: Real>(
        &self,
        placement: &Placement<S>,
        q: &[S],
        world_x_parent: &Transform<S>,
    ) -> (Transform<S>, Transform<S>) {
        (
            self.place_in_parent(placement, q),
            self.place_in_world(placement, q, world_x_parent),
        )
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn motion<S: Real>(&self, v: &[S]) -> Motion<S> {
        Motion::new(self.axis.vector_in() * v[0], Vector3::zeros())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column<S: Real>(&self, _k: usize) -> Motion<S> {
        Motion::new(self.axis.vector_in(), Vector3::zeros())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_in<S: Real>(&self, _k: usize, a_x_child: &Transform<S>) -> Motion<S> {
        Motion::new(self.axis.rotated(&a_x_child.rotation), Vector3::zeros())
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn project<S: Real>(&self, f: &Force<S>, _k: usize) -> S {
        self.axis.dot(&f.linear)
    }
    super::scalar_configuration!(1.0);
}
