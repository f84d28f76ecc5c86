//! The urdyn kinematic tree.
//!
//! * [`Model`]: immutable description of a robot (bodies in topological order, joints,
//!   inertias, frames), built once by [`ModelBuilder`] (the URDF importer uses it).
//! * [`Data`]: every buffer the algorithms need, allocated once per model, so that the
//!   algorithms themselves never allocate.
//! * [`joint`]: joint models ([`JointKind`]) and their coordinates.
//!
//! Conventions: spatial vectors `[linear; angular]`; joint coordinates in depth-first order
//! (siblings by joint name); floating-base `q = [x, y, z, qx, qy, qz, qw]` with velocity in the
//! body frame; gravity default `(0, 0, −9.81)` m/s².

mod builder;
mod configuration;
pub use configuration::SplitMix64;
mod data;
mod error;
pub mod joint;
mod model;

pub use builder::{JointSpec, JointType, LinkSpec, MimicSpec, ModelBuilder};
pub use data::Data;
pub use error::{DynamicsError, InputError, ModelError};
pub use joint::{Axis, Coupling, Joint, JointKind, JointLimits, MimicOf, PlacementRotation};
pub use model::{BuildOptions, Frame, FrameKind, MimicMode, Model, check_vector};
