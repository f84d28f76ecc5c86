//! Recursive rigid-body algorithms over a [`Model`]'s topologically ordered parent array.
//!
//! Every algorithm has the form `algo(&model, &mut data, q, …) -> Result<&Output, _>`: it
//! checks its inputs (the `Data` made for this model, lengths, finiteness; a typed
//! [`InputError`] otherwise), writes its results into the preallocated [`Data`] and allocates
//! nothing. The recursions run on tree coordinates; mimic joints enter only through the map
//! of `tree.rs` (`q_tree = G q + q₀` in, `Gᵀ` out). No algorithm matches on joint kinds: each
//! kind's placement, `S`, bias and ABA step come from its `JointModel` implementation.
//!
//! | file | quantity |
//! |---|---|
//! | [`kinematics`] | placements of every body and frame |
//! | [`jacobian`] | geometric Jacobians (world / local / world-aligned) and the planar task Jacobian |
//! | [`rnea`](mod@rnea) | inverse dynamics `τ = M q̈ + C q̇ + g` and nonlinear effects `h` |
//! | [`gravity`] | generalized gravity `g(q) = ∂V/∂q` |
//! | [`crba`] | joint-space mass matrix `M(q)` |
//! | [`coriolis`] | Christoffel-consistent Coriolis matrix `C(q, q̇)` |
//! | [`aba`](mod@aba) | forward dynamics `q̈ = M⁻¹(τ − h)` |
//! | [`energy`] | kinetic and potential energy |
//! | [`rnea_derivatives`](mod@rnea_derivatives) | `∂τ/∂q`, `∂τ/∂q̇`, `∂g/∂q` |
//! | [`aba_derivatives`](mod@aba_derivatives) | `∂q̈/∂q`, `∂q̈/∂q̇`, `∂q̈/∂τ = M⁻¹` |
//! | [`autodiff`] | the Jacobian of any algorithm's output by dual numbers |
//! | [`second_order`] | `∂²τ/∂q²`, `∂²τ/∂q̇²`, `∂²τ/∂q∂q̇`, `∂M/∂q` |
//! | [`minverse`] | `M⁻¹(q)` by the recursive three-pass algorithm |
//! | [`center_of_mass`](mod@center_of_mass) | centre of mass, its velocity and Jacobian |
//! | [`centroidal`] | centroidal momentum matrix `A_g` and momentum `h_g` |
//! | [`frame_motion`] | frame velocity, acceleration, `J̇` |
//! | [`plane`] | whether a model is planar, its plane and plane frame |
//! | [`constraint`] | point, frame and loop constraints: `J_c`, drift `γ`, Baumgarte target |
//! | [`constrained_dynamics`] | `q̈`, `λ` of `M q̈ + h = τ + J_cᵀλ`, `J_c q̈ + γ = a*` |
//! | [`constrained_dynamics_derivatives`] | `∂q̈/∂(q, q̇, τ)`, `∂λ/∂(q, q̇, τ)` of constrained dynamics |
//! | [`impulse_dynamics`] | `q̇⁺`, impulses of `M Δq̇ = J_cᵀΛ`, `J_c q̇⁺ = −e J_c q̇⁻` |
//! | [`contact_inverse_dynamics`] | `τ`, `λ` from `q̈` under compliant frictional point contacts |
//! | [`contact_stepping`] | time stepping with frictional ground contacts (projected Gauss–Seidel) |
//! | [`regressor`] | `τ = Y π`, `T = Y_T π`, `V = Y_V π`, linear in the inertial parameters |
//!
//! Sign convention of the equation of motion: `M(q) q̈ + C(q, q̇) q̇ + g(q) = τ`.

pub mod aba;
pub mod aba_derivatives;
pub mod autodiff;
pub mod batch;
pub mod center_of_mass;
pub mod centroidal;
pub mod constrained_dynamics;
pub mod constrained_dynamics_derivatives;
pub mod constraint;
pub mod contact_inverse_dynamics;
pub mod contact_stepping;
pub mod coriolis;
pub mod crba;
mod data;
mod dense;
pub mod energy;
pub mod frame_motion;
pub mod gravity;
pub mod impulse_dynamics;
mod inlining;
pub mod jacobian;
pub mod kinematics;
pub mod minverse;
pub mod plane;
pub mod regressor;
pub mod rnea;
pub mod rnea_derivatives;
pub mod rnea_vjp;
pub mod second_order;
mod tree;

pub use aba::{aba, forward_dynamics};
pub use aba_derivatives::{AbaDerivatives, aba_derivatives};
pub use center_of_mass::{center_of_mass, center_of_mass_velocity, jacobian_center_of_mass};
pub use centroidal::ccrba;
pub use constrained_dynamics::{ConstrainedDynamics, ProximalSettings, REDUNDANCY_TOLERANCE};
pub use constrained_dynamics_derivatives::ConstrainedDynamicsDerivatives;
pub use constraint::{
    Constraint, ConstraintError, ConstraintKind, ConstraintKinematics, ConstraintSet,
    ConstraintSpec,
};
pub use contact_inverse_dynamics::{CompliantContact, ContactInverseDynamics};
pub use contact_stepping::{
    ContactPoint, ContactStepper, Ground, PointState, StepReport, SteppingSettings,
};
pub use coriolis::coriolis_matrix;
pub use crba::mass_matrix;
pub use data::{DERIVATIVES_NV_LIMIT, Data};
pub use energy::{kinetic_energy, potential_energy};
pub use frame_motion::{
    frame_acceleration, frame_classical_acceleration, frame_jacobian_time_variation, frame_velocity,
};
pub use gravity::gravity_torques;
pub use jacobian::{
    JacobianConvention, compute_joint_jacobians, frame_jacobian,
    frame_jacobian_from_joint_jacobians, planar_jacobian,
};
pub use kinematics::{
    body_placements, forward_kinematics, frame_placement, update_frame_placements,
};
pub use minverse::mass_matrix_inverse;
pub use plane::{MotionPlane, NotPlanarError, PLANARITY_TOLERANCE};
pub use regressor::{joint_torque_regressor, kinetic_energy_regressor, potential_energy_regressor};
pub use rnea::{nonlinear_effects, rnea};
pub use rnea_derivatives::{gravity_derivatives, rnea_derivatives};
pub use rnea_vjp::rnea_vjp;
pub use second_order::{RneaSecondOrder, SECOND_ORDER_NV_LIMIT};
pub use urdyn_model::{DynamicsError, InputError, Model};
