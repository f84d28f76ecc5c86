//! Kinetic energy `T = ½ Σ vᵢᵀ Iᵢ vᵢ = ½ q̇ᵀ M q̇` and potential energy `V = −Σ mᵢ gᵀ cᵢ`
//! (cᵢ the world centre of mass of body i; V = 0 at the world origin's height).

use crate::kinematics::place_body;
use urdyn_model::{Data, InputError, Model};
use urdyn_spatial::{Motion, Transform};

/// Kinetic energy (J) at `(q, q̇)`; also fills placements and body velocities `data.v`.
pub fn kinetic_energy(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    qd: &[f64],
) -> Result<f64, InputError> {
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    data.world_x_body[0] = Transform::identity();
    data.v[0] = Motion::zero();
    let mut vb = [0.0; 6];
    let mut t = 0.0;
    for i in 1..model.nbodies() {
        place_body(model, data, i, q);
        let joint = &model.joints[i];
        let v = data.parent_x_body[i].inv_act_motion(&data.v[model.parents[i]])
            + joint.kind.motion(joint.joint_v(qd, &mut vb));
        data.v[i] = v;
        t += model.inertias[i].kinetic_energy(&v);
    }
    data.kinetic_energy = t;
    Ok(t)
}

/// Potential energy (J) at `q` in the model's uniform gravity field; also fills placements.
/// Only moving bodies count (the fixed root contributes a constant, taken as 0).
pub fn potential_energy(model: &Model, data: &mut Data, q: &[f64]) -> Result<f64, InputError> {
    model.check_configuration(q)?;
    data.world_x_body[0] = Transform::identity();
    let mut v = 0.0;
    for i in 1..model.nbodies() {
        place_body(model, data, i, q);
        let x = &data.world_x_body[i];
        let inertia = &model.inertias[i];
        let first_moment_world = x.rotation * inertia.first_moment + x.translation * inertia.mass;
        v -= model.gravity.dot(&first_moment_world);
    }
    data.potential_energy = v;
    Ok(v)
}
