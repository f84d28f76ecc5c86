//! The urdyn kinematic tree.
//!
//! * [`Model`]: immutable description of a robot (bodies in topological order, joints,
//!   inertias, frames), built once by [`ModelBuilder`] (the URDF importer uses it) and changed
//!   only through its validating setters.
//! * [`joint`]: the joint interface ([`JointModel`]) and one file per joint kind.
//! * [`MimicMap`]: the one map `q_tree = G q + q₀` between the model's coordinates and the
//!   tree's.
//!
//! The buffers the algorithms write (`Data`) live with the algorithms (`urdyn-algorithms`).
//!
//! Conventions: spatial vectors `[linear; angular]`; joint coordinates in depth-first order
//! (siblings by joint name); floating-base `q = [x, y, z, qx, qy, qz, qw]` with velocity in the
//! body frame; gravity default `(0, 0, −9.81)` m/s².

mod builder;
mod configuration;
pub use configuration::SplitMix64;
mod display;
pub use display::one_line;
mod error;
pub mod joint;
mod mimic;
mod model;

pub use builder::{JointSpec, JointType, LinkSpec, MimicSpec, ModelBuilder, planar_joint_frame};
pub use error::{DynamicsError, InputError, ModelError, Owner};
pub use joint::{
    Axis, Coupling, Joint, JointKind, JointLimits, JointModel, MimicOf, MotionGeometry,
    PlacementRotation,
};
pub use mimic::MimicMap;
pub use model::{BuildOptions, Frame, FrameKind, MimicMode, Model, NO_COLUMN};

/// Building blocks the algorithm crate shares with the joint models (the articulated-body
/// pivots and factorisations, input checks). Not part of the public API: no stability promise,
/// not re-exported by the `urdyn` facade.
#[doc(hidden)]
pub mod internals {
    pub use crate::joint::articulated::{
        backward_factor, backward_general, backward_one, cholesky_tested, columns_times,
        forward_general, forward_one, ldlt_solve_tested, pivot_scale, regular,
        spd_inverse_from_factor,
    };
    pub use crate::model::check_vector;
}
