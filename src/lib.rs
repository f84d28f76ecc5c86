//! # urdyn — URDF-driven rigid-body dynamics
//!
//! ```
//! use urdyn::{Data, BuildOptions};
//! let import = urdyn::model_from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/planar_2r.urdf"), &BuildOptions::default()).unwrap();
//! let model = import.model;
//! let mut data = Data::new(&model);
//! let q = [0.3, -0.5];
//! let m = urdyn::mass_matrix(&model, &mut data, &q).unwrap().clone();
//! let g = urdyn::gravity_torques(&model, &mut data, &q).unwrap().clone();
//! assert!((m.clone() - m.transpose()).norm() < 1e-14);
//! assert_eq!(g.len(), 2);
//! ```
//!
//! The facade re-exports the public API of the workspace crates:
//! [`urdyn_spatial`] (6-D algebra), [`urdyn_model`] (Model, joints), [`urdyn_algorithms`] (Data and the algorithms), [`urdyn_urdf`] (import) and
//! the algorithms (FK, Jacobians, RNEA, CRBA, g, C, h, ABA, energies, the motion plane)
//! and, as [`closed_form`], [`urdyn_reference`] (closed forms of planar models).
//! See the README's conventions table for frames, orders and signs.

pub use urdyn_algorithms::*;
pub use urdyn_model::{
    Axis, BuildOptions, Coupling, DynamicsError, Frame, FrameKind, InputError, Joint, JointKind,
    JointLimits, JointModel, JointSpec, JointType, LinkSpec, MimicMap, MimicMode, MimicSpec, Model,
    ModelBuilder, ModelError, MotionGeometry, Owner, PlacementRotation, SplitMix64, joint,
};
/// Closed-form models of planar URDFs: [`PlanarSystem`](closed_form::PlanarSystem),
/// [`derive`](closed_form::derive), [`compare`](closed_form::compare) and rendering.
pub use urdyn_reference as closed_form;
pub use urdyn_spatial as spatial;
pub use urdyn_urdf::{
    Finding, Import, ImportReport, Level, Position, UrdfError, lint, model_from_file,
    model_from_str, read_urdf_text,
};

/// The README's code blocks, compiled and run as doctests (`cargo test --doc`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
