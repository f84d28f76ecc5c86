//! Spatial force vectors (wrenches, momenta).

use nalgebra::{Vector3, Vector6};

/// A spatial force `[f; n]` (force N first, moment N·m about the frame origin second),
/// expressed in a frame chosen by the caller. Momenta use the same type (kg·m/s, kg·m²/s).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Force {
    /// Linear part `f`, N.
    pub linear: Vector3<f64>,
    /// Angular part `n` (moment about the frame origin), N·m.
    pub angular: Vector3<f64>,
}

crate::spatial_vector!(Force, "force", "[f; n]");
