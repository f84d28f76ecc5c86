//! # urdyn — URDF-driven rigid-body dynamics
//!
//! ```
//! use urdyn::{BuildOptions, Data};
//! // The paper's 2R arm: point masses m = (1.5, 1) kg at the ends of links L = (1, 0.8) m,
//! // moving in the vertical plane (q = 0 horizontal), gravity 9.81 m/s².
//! let model = urdyn::model_from_str(urdyn::robots::PLANAR_2R, &BuildOptions::default())?.model;
//! let mut data = Data::new(&model);
//! let (q1, q2) = (0.3, -0.5);
//! let m = urdyn::mass_matrix(&model, &mut data, &[q1, q2])?.clone();
//! let g = urdyn::gravity_torques(&model, &mut data, &[q1, q2])?.clone();
//! // M against the paper's eq. 13 (docs/paper.md); g = ∂V/∂q with the arm horizontal at q = 0,
//! // V = g₀ (m₁ l₁ sin q₁ + m₂ (l₁ sin q₁ + l₂ sin(q₁ + q₂))) (erratum 4 on eq. 15).
//! let (m1, m2, l1, l2, g0) = (1.5, 1.0, 1.0, 0.8, 9.81);
//! let m12 = m2 * l2 * l2 + m2 * l1 * l2 * q2.cos();
//! assert!((m[(0, 0)] - ((m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2.0 * m2 * l1 * l2 * q2.cos())).abs() < 1e-12);
//! assert!((m[(0, 1)] - m12).abs() < 1e-12 && (m[(1, 0)] - m12).abs() < 1e-12);
//! assert!((m[(1, 1)] - m2 * l2 * l2).abs() < 1e-12);
//! assert!((g[0] - ((m1 + m2) * g0 * l1 * q1.cos() + m2 * g0 * l2 * (q1 + q2).cos())).abs() < 1e-12);
//! assert!((g[1] - m2 * g0 * l2 * (q1 + q2).cos()).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The facade is the public API: the algorithms and their [`Data`], the [`Model`] and its
//! builder, the URDF import, and, as modules, [`spatial`] (6-D algebra), [`joint`] (the joint
//! models), [`algorithms`] (one module per algorithm, with the equations and frames of each
//! quantity), [`batch`] (many states on all cores) and [`closed_form`] (closed forms of planar
//! models), [`robots`] (the shipped URDFs as text). [`nalgebra`] is re-exported, with the matrix types the algorithms return, so a user
//! crate needs no version of its own. See the README's conventions table for frames, orders
//! and signs.

pub use nalgebra;
pub use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Matrix6xX, Vector3, Vector6};

/// One module per algorithm: the equation, the frame of every quantity, the cost.
pub use urdyn_algorithms as algorithms;
pub use urdyn_algorithms::{
    AbaDerivatives, DERIVATIVES_NV_LIMIT, Data, JacobianConvention, MotionPlane, NotPlanarError,
    PLANARITY_TOLERANCE, aba, aba_derivatives, body_placements, ccrba, center_of_mass,
    center_of_mass_velocity, compute_joint_jacobians, coriolis_matrix, forward_dynamics,
    forward_kinematics, frame_acceleration, frame_classical_acceleration, frame_jacobian,
    frame_jacobian_from_joint_jacobians, frame_jacobian_time_variation, frame_placement,
    frame_velocity, gravity_derivatives, gravity_torques, jacobian_center_of_mass,
    joint_torque_regressor, kinetic_energy, kinetic_energy_regressor, mass_matrix,
    mass_matrix_inverse, nonlinear_effects, planar_jacobian, potential_energy,
    potential_energy_regressor, rnea, rnea_derivatives, rnea_vjp, update_frame_placements,
};
/// Constraints (contacts, loop closures) and constrained, impulse and contact dynamics.
pub use urdyn_algorithms::{
    CompliantContact, ConstrainedDynamics, ConstrainedDynamicsDerivatives, Constraint,
    ConstraintError, ConstraintKind, ConstraintKinematics, ConstraintSet, ConstraintSpec,
    ContactInverseDynamics, ContactPoint, ContactStepper, Ground, PointState, ProximalSettings,
    StepReport, SteppingSettings, constrained_dynamics, constrained_dynamics_derivatives,
    constraint, contact_inverse_dynamics, contact_stepping, impulse_dynamics,
};
/// Many states at once, split over the cores (rayon), one [`Data`] per worker.
pub use urdyn_algorithms::{
    RneaSecondOrder, SECOND_ORDER_NV_LIMIT, autodiff, batch, regressor, second_order,
};
/// Closed-form models of planar URDFs: [`PlanarSystem`](closed_form::PlanarSystem),
/// [`derive`](fn@closed_form::derive), [`compare`](fn@closed_form::compare) and rendering.
pub use urdyn_codegen as codegen;
pub use urdyn_model::{
    Axis, BuildOptions, Coupling, DynamicsError, Frame, FrameKind, InputError, Joint, JointKind,
    JointLimits, JointModel, JointSpec, JointType, LinkSpec, MimicMap, MimicMode, MimicSpec, Model,
    ModelBuilder, ModelError, MotionGeometry, Owner, PlacementRotation, SplitMix64, joint,
};
pub use urdyn_reference as closed_form;
pub mod robots;
pub use urdyn_spatial as spatial;
pub use urdyn_spatial::{Dual, Force, Motion, Real, SpatialInertia, Transform};
/// The shapes of a URDF's links (`<visual>`, `<collision>`, materials), for drawing.
pub use urdyn_urdf::geometry;
pub use urdyn_urdf::{
    Finding, Import, ImportReport, Level, Position, UrdfError, lint, model_from_file,
    model_from_str, read_urdf_text,
};

/// The README's code blocks, compiled and run as doctests (`cargo test --doc`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

/// docs/constraints.md's Rust code blocks, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../docs/constraints.md")]
pub struct ConstraintsDoctests;

/// docs/scalars.md's code blocks, compiled as doctests.
#[cfg(doctest)]
#[doc = include_str!("../docs/codegen.md")]
pub struct CodegenDoctests;

#[cfg(doctest)]
#[doc = include_str!("../docs/scalars.md")]
pub struct ScalarsDoctests;
