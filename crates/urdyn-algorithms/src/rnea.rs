//! Recursive Newton–Euler algorithm: inverse dynamics `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`.
//!
//! Forward pass (body frames): `vᵢ = ⁱX_λ v_λ + Sᵢ q̇ᵢ`,
//! `aᵢ = ⁱX_λ a_λ + Sᵢ q̈ᵢ + vᵢ ×ₘ Sᵢ q̇ᵢ` with `a₀ = [−g; 0]` (gravity enters as a fictitious
//! upward acceleration of the world), `fᵢ = Iᵢ aᵢ + vᵢ ×* Iᵢ vᵢ`.
//! Backward pass: `τᵢ = Sᵢᵀ fᵢ`, `f_λ += ᵖX*ᵢ fᵢ`. A mimic joint adds `multiplier · Sᵀ f` to
//! its master's torque (the reduced-coordinate projection `τ = Gᵀ τ_tree`).
//! Units: τ in N·m (revolute) or N (prismatic); q̇ in rad/s or m/s; q̈ in rad/s² or m/s².

use crate::kinematics::place_body_in_parent;
use nalgebra::DVector;
use urdyn_model::{Data, InputError, Model};
use urdyn_spatial::{Motion, Transform};

/// Shared RNEA core; `qdd = None` means q̈ = 0 and `with_gravity = false` sets g = 0.
pub(crate) fn rnea_core(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: Option<&[f64]>,
    with_gravity: bool,
) {
    data.world_x_body[0] = Transform::identity();
    data.v[0] = Motion::zero();
    data.a[0] = if with_gravity {
        Motion::new(-model.gravity, nalgebra::Vector3::zeros())
    } else {
        Motion::zero()
    };
    let (mut vb, mut ab) = ([0.0; 6], [0.0; 6]);
    for i in 1..model.nbodies() {
        let x = place_body_in_parent(model, data, i, q);
        let joint = &model.joints[i];
        let p = model.parents[i];
        let vj = joint.kind.motion(joint.joint_v(qd, &mut vb));
        let v = x.inv_act_motion(&data.v[p]) + vj;
        let mut a = x.inv_act_motion(&data.a[p]) + v.cross(&vj);
        if let Some(qdd) = qdd {
            a += joint.kind.motion(joint.joint_v(qdd, &mut ab));
        }
        let inertia = &model.inertias[i];
        data.f[i] = inertia.apply(&a) + v.cross_force(&inertia.apply(&v));
        data.v[i] = v;
        data.a[i] = a;
    }
    project_forces(model, data);
}

/// Backward pass: `τ = Sᵀ f` into `data.tau`, accumulating forces towards the root.
pub(crate) fn project_forces(model: &Model, data: &mut Data) {
    data.tau.as_mut_slice().fill(0.0);
    for i in (1..model.nbodies()).rev() {
        let joint = &model.joints[i];
        let m = joint.coupling().multiplier;
        let f = data.f[i];
        for k in 0..joint.kind.nv() {
            data.tau[joint.idx_v + k] += m * joint.kind.project(&f, k);
        }
        let p = model.parents[i];
        if p != 0 {
            let fp = data.parent_x_body[i].act_force(&f);
            data.f[p] += fp;
        }
    }
}

/// Inverse dynamics `τ = ID(q, q̇, q̈)`, written to and returned as `data.tau` (length nv).
/// Also fills the body placements in their parents (`data.parent_x_body`; the world
/// placements are not computed: see [`crate::forward_kinematics`]), velocities `data.v`,
/// accelerations `data.a` (with the gravity offset) and joint forces `data.f`, all in body
/// frames.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_model::Data::new(&model);
/// // A 2 kg point mass 1 m out along x, gravity −z: holding it needs τ = −m g L about +y.
/// let tau = urdyn_algorithms::rnea(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap();
/// assert!((tau[0] + 2.0 * 9.81).abs() < 1e-12);
/// ```
pub fn rnea<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Result<&'d DVector<f64>, InputError> {
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    rnea_core(model, data, q, qd, Some(qdd), true);
    Ok(&data.tau)
}

/// Nonlinear effects `h(q, q̇) = C(q, q̇) q̇ + g(q) = ID(q, q̇, 0)`, written to and returned as
/// `data.nle` (length nv; N·m or N).
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_model::Data::new(&model);
/// // One revolute joint: no Coriolis term, so h = g whatever the velocity.
/// let h = urdyn_algorithms::nonlinear_effects(&model, &mut data, &[0.3], &[2.0]).unwrap();
/// assert!((h[0] + 2.0 * 9.81 * 0.3f64.cos()).abs() < 1e-12);
/// ```
pub fn nonlinear_effects<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    qd: &[f64],
) -> Result<&'d DVector<f64>, InputError> {
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    rnea_core(model, data, q, qd, None, true);
    data.nle.copy_from(&data.tau);
    Ok(&data.nle)
}
