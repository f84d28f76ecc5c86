//! Centre of mass of the moving bodies, its velocity and its Jacobian (world frame, m).
//!
//! `c = Σᵢ mᵢcᵢ / m` over the bodies moved by joints (a fixed base's root link, welded to the
//! world, is left out, as in Pinocchio); `ċ = J_c q̇` with
//! `J_c[:, k] = (m_sub(k) v_k + ω_k × Σ_{i ⪰ k} mᵢcᵢ) / m` for joint column `k` (world
//! `S_k = [v_k; ω_k]`, `m_sub(k)` the mass of its subtree) — O(n).

use crate::Data;
use crate::kinematics::{move_body, place_body};
use nalgebra::{Matrix3xX, Vector3};
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Motion, Real, Transform};

fn total_moving_mass<S: Real>(model: &Model<S>) -> Result<S, InputError> {
    let m: S = model.inertias()[1..].iter().map(|i| i.mass).sum();
    if m.re() > 0.0 {
        Ok(m)
    } else {
        Err(InputError::Massless)
    }
}

/// The centre of mass `c(q)` (world frame, m) of the moving bodies, written to and returned as
/// `data.com()`; also fills the world body placements.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let c = urdyn_algorithms::center_of_mass(&model, &mut data, &[std::f64::consts::FRAC_PI_2]).unwrap();
/// assert!((c.y - 1.0).abs() < 1e-15 && c.x.abs() < 1e-15);
/// ```
pub fn center_of_mass<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d Vector3<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    let m = total_moving_mass(model)?;
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        crate::kinematics::placements_core(model, data, q)
    });
    let mut h = Vector3::zeros();
    for i in 1..model.nbodies() {
        let x = &data.world_x_body[i];
        let inertia = &model.inertias()[i];
        h += x.rotation * inertia.first_moment + x.translation * inertia.mass;
    }
    data.com = h / m;
    Ok(&data.com)
}

/// `(c, ċ)`: the centre of mass and its velocity (world frame, m and m/s), written to and
/// returned as `data.com()`, `data.com_velocity()`.
pub fn center_of_mass_velocity<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
) -> Result<(&'d Vector3<S>, &'d Vector3<S>), InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    let m = total_moving_mass(model)?;
    let (h, p) = crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        data.world_x_body[0] = Transform::identity();
        data.v[0] = Motion::zero();
        let (mut h, mut p) = (Vector3::zeros(), Vector3::zeros());
        for i in 1..model.nbodies() {
            let (x, oxi) = place_body(model, data, i, q);
            let (v, _) = move_body(model, data, i, &x, qd);
            let inertia = &model.inertias()[i];
            h += oxi.rotation * inertia.first_moment + oxi.translation * inertia.mass;
            // Linear momentum m (v + ω × c) of the body, body frame, then world axes.
            let momentum = v.linear * inertia.mass + v.angular.cross(&inertia.first_moment);
            p += oxi.rotation * momentum;
        }
        (h, p)
    });
    data.com = h / m;
    data.com_velocity = p / m;
    Ok((&data.com, &data.com_velocity))
}

/// The Jacobian of the centre of mass `J_c(q)` (3 × nv, world frame, `ċ = J_c q̇`), written to
/// and returned as `data.jacobian_com()`; also writes `data.com()`.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let j = urdyn_algorithms::jacobian_center_of_mass(&model, &mut data, &[0.0]).unwrap();
/// assert_eq!((j[(0, 0)], j[(1, 0)]), (0.0, 1.0)); // the COM at (1, 0, 0) moves along +y
/// ```
pub fn jacobian_center_of_mass<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d Matrix3xX<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    let m = total_moving_mass(model)?;
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        com_jacobian_core(model, data, q, m)
    });
    if !model.mimic().is_identity() {
        model.mimic().reduce_columns(
            3,
            data.tree_out.jacobian_com.as_slice(),
            data.jacobian_com.as_mut_slice(),
        );
    }
    Ok(&data.jacobian_com)
}

/// Tree coordinates: subtree masses and first moments (centred frame), then the columns.
fn com_jacobian_core<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S], m: S) {
    // World axes about each body's own origin, moved between bodies by the offsets of their
    // origins (see `place_body_with_offset`): the columns do not depend on where the robot is.
    data.world_x_body[0] = Transform::identity();
    let nb = model.nbodies();
    for i in 1..nb {
        let (axes_only, d) = crate::kinematics::place_body_with_offset(model, data, i, q);
        let inertia = &model.inertias()[i];
        data.com_ws.mass[i] = inertia.mass;
        data.com_ws.moment[i] = axes_only.rotation * inertia.first_moment;
        data.com_ws.placement[i] = axes_only;
        data.com_ws.offsets[i] = d;
    }
    let mut total = Vector3::zeros();
    let identity = model.mimic().is_identity();
    let Data {
        com_ws,
        jacobian_com,
        tree_out,
        ..
    } = data;
    let out = if identity {
        jacobian_com
    } else {
        &mut tree_out.jacobian_com
    };
    let origin = data.world_x_body[1].translation;
    for i in (1..nb).rev() {
        let joint = &model.joints()[i];
        let (ms, hs) = (com_ws.mass[i], com_ws.moment[i]);
        let d = com_ws.offsets[i];
        for k in 0..joint.nv() {
            let s = joint.kind().column_in(k, &com_ws.placement[i]);
            let c = (s.linear * ms + s.angular.cross(&hs)) / m;
            out.set_column(joint.idx_v_tree() + k, &c);
        }
        let p = model.parents()[i];
        if p != 0 {
            // The first moment about the parent's origin: h + m d.
            com_ws.mass[p] += ms;
            com_ws.moment[p] += hs + d * ms;
        } else {
            // About body 1's origin.
            total += hs + (data.world_x_body[i].translation - origin) * ms;
        }
    }
    data.com = total / m + origin;
}
