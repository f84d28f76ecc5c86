//! Spatial force vectors (wrenches, momenta).

use crate::Real;
use nalgebra::Vector3;

/// A spatial force `[f; n]` (force N first, moment N·m about the frame origin second),
/// expressed in a frame chosen by the caller. Momenta use the same type (kg·m/s, kg·m²/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Force<S: Real = f64> {
    /// Linear part `f`, N.
    pub linear: Vector3<S>,
    /// Angular part `n` (moment about the frame origin), N·m.
    pub angular: Vector3<S>,
}

crate::spatial_vector!(Force, "force", "[f; n]");
