//! Spatial motion vectors (twists, spatial accelerations).

use crate::Force;
use crate::Real;
use crate::products::{add3, cross};
use nalgebra::{Matrix6, Vector3};

/// A spatial motion vector `[v; ω]` (linear m/s first, angular rad/s second), expressed in a
/// frame chosen by the caller (see the crate conventions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion<S: Real = f64> {
    /// Linear part `v` (velocity of the point at the frame origin), m/s or m/s².
    pub linear: Vector3<S>,
    /// Angular part `ω`, rad/s or rad/s².
    pub angular: Vector3<S>,
}

impl<S: Real> Motion<S> {
    /// Motion cross product `self ×ₘ m = [ω×v₂ + v×ω₂; ω×ω₂]` (the spatial Lie bracket).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn cross(&self, m: &Motion<S>) -> Motion<S> {
        Motion {
            linear: add3(
                &cross(&self.angular, &m.linear),
                &cross(&self.linear, &m.angular),
            ),
            angular: cross(&self.angular, &m.angular),
        }
    }

    /// Force cross product `self ×* f = [ω×f; ω×n + v×f]`, the dual of [`Motion::cross`].
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn cross_force(&self, f: &Force<S>) -> Force<S> {
        Force {
            linear: cross(&self.angular, &f.linear),
            angular: add3(
                &cross(&self.angular, &f.angular),
                &cross(&self.linear, &f.linear),
            ),
        }
    }

    /// Power pairing `⟨m, f⟩ = v·f + ω·n` (W when `m` is a velocity and `f` a force).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn dot(&self, f: &Force<S>) -> S {
        self.linear.dot(&f.linear) + self.angular.dot(&f.angular)
    }

    /// The 6×6 matrix of `self ×ₘ ·` acting on `[v; ω]` motion vectors.
    pub fn cross_matrix(&self) -> Matrix6<S> {
        let w = crate::skew(&self.angular);
        let v = crate::skew(&self.linear);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&v);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
        m
    }

    /// The 6×6 matrix of `self ×* ·` acting on `[f; n]` force vectors; equals `-cross_matrix()ᵀ`.
    pub fn cross_force_matrix(&self) -> Matrix6<S> {
        let w = crate::skew(&self.angular);
        let v = crate::skew(&self.linear);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&v);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
        m
    }
}

crate::spatial_vector!(Motion, "motion", "[v; ω]");

/// The power pairing [`Motion::dot`] of a motion and a force stored as `[linear; angular]`
/// 6-slices (the column storage of the algorithms' workspaces), summed in pairs. Reads the
/// first six entries of each.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn dot6<S: Real>(a: &[S], b: &[S]) -> S {
    let (a, b) = (&a[..6], &b[..6]);
    (a[0] * b[0] + a[1] * b[1]) + (a[2] * b[2] + a[3] * b[3]) + (a[4] * b[4] + a[5] * b[5])
}
