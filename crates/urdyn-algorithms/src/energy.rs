//! Kinetic energy `T = ½ Σ vᵢᵀ Iᵢ vᵢ = ½ q̇ᵀ M q̇` and potential energy `V = −Σ mᵢ gᵀ cᵢ`
//! (cᵢ the world centre of mass of body i; V = 0 at the world origin's height).

use crate::Data;
use crate::kinematics::{move_body, place_body_in_parent, place_body_in_world};
use urdyn_model::{InputError, Model};
use urdyn_spatial::{Motion, Real, Transform};

/// Kinetic energy (J) at `(q, q̇)`; also fills `data.parent_x_body()` and body velocities `data.v()`.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // T = ½ m L² q̇² = ½ · 2 · 1 · 3² = 9 J.
/// let t = urdyn_algorithms::kinetic_energy(&model, &mut data, &[0.0], &[3.0]).unwrap();
/// assert!((t - 9.0).abs() < 1e-12);
/// ```
pub fn kinetic_energy<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    qd: &[S],
) -> Result<S, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    let t = crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        data.world_x_body[0] = Transform::identity();
        data.v[0] = Motion::zero();
        let mut t = S::zero();
        for i in 1..model.nbodies() {
            let x = place_body_in_parent(model, data, i, q);
            let (v, _) = move_body(model, data, i, &x, qd);
            t += model.inertias()[i].kinetic_energy(&v);
        }
        t
    });
    data.kinetic_energy = t;
    Ok(t)
}

/// Potential energy (J) at `q` in the model's uniform gravity field; also fills the body
/// placements in the world (`data.world_x_body()`).
/// Only moving bodies count (the fixed root contributes a constant, taken as 0).
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // Rotating by −π/2 about +y lifts the mass to z = 1 m: V = m g z.
/// let v = urdyn_algorithms::potential_energy(&model, &mut data, &[-std::f64::consts::FRAC_PI_2]).unwrap();
/// assert!((v - 2.0 * 9.81).abs() < 1e-12);
/// ```
pub fn potential_energy<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
) -> Result<S, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    let v = crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        data.world_x_body[0] = Transform::identity();
        let mut v = S::zero();
        for i in 1..model.nbodies() {
            let x = place_body_in_world(model, data, i, q);
            let inertia = &model.inertias()[i];
            let first_moment_world =
                x.rotation * inertia.first_moment + x.translation * inertia.mass;
            v -= model.gravity().dot(&first_moment_world);
        }
        v
    });
    data.potential_energy = v;
    Ok(v)
}
