//! Generalized gravity `g(q) = ∂V/∂q = ID(q, 0, 0)` with `V = −Σ mᵢ gᵀ cᵢ`.
//!
//! One RNEA pass without velocities: `aᵢ = ⁱX_λ a_λ` from `a₀ = [−g; 0]`, `fᵢ = Iᵢ aᵢ`,
//! `gᵢ = Sᵢᵀ fᵢ` with forces accumulated towards the root.

use crate::kinematics::place_body;
use crate::rnea::project_forces;
use nalgebra::DVector;
use urdyn_model::{Data, InputError, Model};
use urdyn_spatial::{Motion, Transform};

/// The generalized gravity vector `g(q)` (N·m or N, length nv), written to and returned as
/// `data.gravity`. With it, the torque that holds the robot still at `q` is `τ = g(q)`.
pub fn gravity_torques<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d DVector<f64>, InputError> {
    model.check_configuration(q)?;
    data.world_x_body[0] = Transform::identity();
    data.a[0] = Motion::new(-model.gravity, nalgebra::Vector3::zeros());
    for i in 1..model.nbodies() {
        place_body(model, data, i, q);
        let a = data.parent_x_body[i].inv_act_motion(&data.a[model.parents[i]]);
        data.a[i] = a;
        data.f[i] = model.inertias[i].apply(&a);
    }
    project_forces(model, data);
    data.gravity.copy_from(&data.tau);
    Ok(&data.gravity)
}
