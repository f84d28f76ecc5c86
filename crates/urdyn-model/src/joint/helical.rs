//! Helical (screw) joint: rotation by `q` rad about a unit axis `a` of the joint frame and
//! translation `p q` m along it (pitch `p`, m/rad; SDF `screw` with thread pitch `2π p`).
//! nq = nv = 1, `X_J(q) = (Rot(a, q), p q a)`, `S = [p a; a]` — constant in the child frame,
//! since the rotation leaves `a` fixed. Available from [`ModelBuilder`](crate::ModelBuilder)
//! (URDF has no such type). Uses the trait's general placement and ABA step.

use super::{Axis, JointLimits, JointModel, MotionGeometry, RateMatrix, scalar};
use nalgebra::Matrix6;
use urdyn_spatial::{Force, Motion, Real, Transform};

/// Screw motion about `axis` with `pitch` m/rad (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Helical {
    /// The screw axis in the joint frame.
    pub axis: Axis,
    /// Translation per radian along the axis, m/rad (any sign; 0 is a revolute joint).
    pub pitch: f64,
}

impl JointModel for Helical {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn nq(&self) -> usize {
        1
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn nv(&self) -> usize {
        1
    }
    fn type_name(&self) -> &'static str {
        "helical"
    }
    fn describe(&self, num: &dyn Fn(f64) -> String) -> String {
        format!(
            "axis {}, pitch {} m/rad",
            self.axis.describe(num),
            num(self.pitch)
        )
    }
    fn coordinate_units(&self) -> &'static [&'static str] {
        &["rad"]
    }
    fn velocity_units(&self) -> &'static [&'static str] {
        &["rad/s"]
    }
    fn geometry(&self) -> MotionGeometry {
        MotionGeometry::Screw {
            axis: self.axis.vector(),
            pitch: self.pitch,
        }
    }
    // Out of line: the placements compose it (see `Joint::place_in_world`).
    #[inline(never)]
    fn transform<S: Real>(&self, q: &[S]) -> Transform<S> {
        let a = self.axis.vector_in::<S>();
        Transform::new(
            self.axis.rotation(q[0]),
            a * (S::from_f64(self.pitch) * q[0]),
        )
    }
    #[inline]
    fn motion<S: Real>(&self, v: &[S]) -> Motion<S> {
        let a = self.axis.vector_in::<S>();
        Motion::new(a * (S::from_f64(self.pitch) * v[0]), a * v[0])
    }
    #[inline]
    fn column<S: Real>(&self, _k: usize) -> Motion<S> {
        let a = self.axis.vector_in::<S>();
        Motion::new(a * S::from_f64(self.pitch), a)
    }
    #[inline]
    fn project<S: Real>(&self, f: &Force<S>, _k: usize) -> S {
        S::from_f64(self.pitch) * self.axis.dot(&f.linear) + self.axis.dot(&f.angular)
    }
    super::scalar_configuration!(std::f64::consts::PI);
}
