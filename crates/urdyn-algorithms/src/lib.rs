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
//! | [`plane`] | whether a model is planar, its plane and plane frame |
//!
//! Sign convention of the equation of motion: `M(q) q̈ + C(q, q̇) q̇ + g(q) = τ`.

pub mod aba;
pub mod batch;
pub mod coriolis;
pub mod crba;
mod data;
pub mod energy;
pub mod gravity;
pub mod jacobian;
pub mod kinematics;
pub mod plane;
pub mod rnea;
mod tree;

pub use aba::{aba, forward_dynamics};
pub use coriolis::coriolis_matrix;
pub use crba::mass_matrix;
pub use data::Data;
pub use energy::{kinetic_energy, potential_energy};
pub use gravity::gravity_torques;
pub use jacobian::{
    JacobianConvention, compute_joint_jacobians, frame_jacobian,
    frame_jacobian_from_joint_jacobians, planar_jacobian,
};
pub use kinematics::{
    body_placements, forward_kinematics, frame_placement, update_frame_placements,
};
pub use plane::{MotionPlane, NotPlanarError, PLANARITY_TOLERANCE};
pub use rnea::{nonlinear_effects, rnea};
pub use urdyn_model::{DynamicsError, InputError, Model};
