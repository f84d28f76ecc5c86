//! URDF import for urdyn.
//!
//! [`model_from_file`] / [`model_from_str`] turn a URDF into a [`urdyn_model::Model`] plus an
//! [`ImportReport`]. Values are read by urdf-rs after a strict validation pass (roxmltree)
//! that reports malformed numbers and structural errors with line and column, keeps
//! geometry out of the way, and tells a missing `<inertial>` from an explicit zero.

mod error;
pub mod geometry;
mod import;
pub mod lint;
mod report;
mod scan;

pub use error::{Position, UrdfError};
pub use import::{Import, model_from_file, model_from_str, read_urdf_text};
pub use lint::{Finding, Level, lint};
pub use report::ImportReport;
pub use scan::{MAX_URDF_BYTES, MAX_XML_ATTRIBUTES, MAX_XML_DEPTH, MAX_XML_NODES};
pub use urdyn_model::one_line;
