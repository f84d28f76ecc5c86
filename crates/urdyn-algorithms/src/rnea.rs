//! Recursive Newton–Euler algorithm: inverse dynamics `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`.
//!
//! Forward pass (body frames): `vᵢ = ⁱX_λ v_λ + Sᵢ q̇ᵢ`,
//! `aᵢ = ⁱX_λ a_λ + Sᵢ q̈ᵢ + cⱼ + vᵢ ×ₘ Sᵢ q̇ᵢ` with `a₀ = [−g; 0]` (gravity enters as a
//! fictitious upward acceleration of the world) and `cⱼ` the joint bias,
//! `fᵢ = Iᵢ aᵢ + vᵢ ×* Iᵢ vᵢ`. Backward pass: `τᵢ = Sᵢᵀ fᵢ`, `f_λ += ᵖX*ᵢ fᵢ`. The recursion runs
//! on tree coordinates; mimic joints enter through the map `τ = Gᵀ τ_tree` (`crate::tree`).
//! Units: τ in N·m (revolute) or N (prismatic); q̇ in rad/s or m/s; q̈ in rad/s² or m/s².

use crate::Data;
use crate::kinematics::place_body_in_parent;
use nalgebra::DVector;
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Motion, Real, Transform};

/// Which result a generalized-force pass writes.
#[derive(Clone, Copy)]
pub(crate) enum Generalized {
    /// `data.tau` (RNEA).
    Tau,
    /// `data.gravity` (g).
    Gravity,
    /// `data.nle` (h).
    Nle,
}

/// Shared RNEA core on tree coordinates; an empty `qdd` means q̈ = 0.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn rnea_core<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    out: Generalized,
) {
    data.world_x_body[0] = Transform::identity();
    data.v[0] = Motion::zero();
    data.a[0] = Motion::new(-model.gravity(), nalgebra::Vector3::zeros());
    let joints = model.joints();
    let parents = model.parents();
    for i in 1..model.nbodies() {
        let x = place_body_in_parent(model, data, i, q);
        let joint = &joints[i];
        let kind = joint.kind();
        let p = parents[i];
        let qdi = joint.v_of(qd);
        let vj = kind.motion(qdi);
        let v = x.inv_act_motion(&data.v[p]) + vj;
        let mut a = x.inv_act_motion(&data.a[p]) + v.cross(&vj);
        if !qdd.is_empty() {
            a += kind.motion(joint.v_of(qdd));
        }
        if kind.has_bias() {
            a += kind.bias(joint.q_of(q), qdi);
        }
        let inertia = &model.inertias()[i];
        data.f[i] = inertia.apply(&a) + v.cross_force(&inertia.apply(&v));
        data.v[i] = v;
        data.a[i] = a;
    }
    project_forces(model, data, out);
}

/// Backward pass: `τ = Sᵀ f` (tree coordinates, then `Gᵀ`) into `out`, accumulating forces
/// towards the root.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn project_forces<S: Real>(model: &Model<S>, data: &mut Data<S>, out: Generalized) {
    let Data {
        f,
        parent_x_body,
        tau,
        gravity,
        nle,
        tree_out,
        ..
    } = data;
    let target = match out {
        Generalized::Tau => tau,
        Generalized::Gravity => gravity,
        Generalized::Nle => nle,
    };
    let identity = model.mimic().is_identity();
    // Every tree coordinate belongs to exactly one joint: each entry is assigned once.
    let buf: &mut [S] = if identity {
        target.as_mut_slice()
    } else {
        &mut tree_out.tau
    };
    let joints = model.joints();
    for i in (1..model.nbodies()).rev() {
        let joint = &joints[i];
        let fi = f[i];
        for k in 0..joint.nv() {
            buf[joint.idx_v_tree() + k] = joint.kind().project(&fi, k);
        }
        let p = model.parents()[i];
        if p != 0 {
            let fp = parent_x_body[i].act_force(&fi);
            f[p] += fp;
        }
    }
    if !identity {
        model
            .mimic()
            .reduce_force(&tree_out.tau, target.as_mut_slice());
    }
}

/// Inverse dynamics `τ = ID(q, q̇, q̈)`, written to and returned as `data.tau()` (length nv).
/// Also fills the body placements in their parents (`data.parent_x_body()`; the world
/// placements are not computed: see [`crate::forward_kinematics`]), velocities `data.v()`,
/// accelerations `data.a()` (with the gravity offset) and joint forces `data.f()`, all in
/// body frames.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // A 2 kg point mass 1 m out along x, gravity −z: holding it needs τ = −m g L about +y.
/// let tau = urdyn_algorithms::rnea(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap();
/// assert!((tau[0] + 2.0 * 9.81).abs() < 1e-12);
/// ```
pub fn rnea<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    crate::tree::on_tree(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        rnea_core(model, data, q, qd, qdd, Generalized::Tau)
    });
    Ok(&data.tau)
}

/// [`rnea`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn rnea_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    crate::tree::on_tree_inlined!(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        rnea_core(model, data, q, qd, qdd, Generalized::Tau)
    });
    Ok(&data.tau)
}

/// Nonlinear effects `h(q, q̇) = C(q, q̇) q̇ + g(q) = ID(q, q̇, 0)`, written to and returned as
/// `data.nle()` (length nv; N·m or N).
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // One revolute joint: no Coriolis term, so h = g whatever the velocity.
/// let h = urdyn_algorithms::nonlinear_effects(&model, &mut data, &[0.3], &[2.0]).unwrap();
/// assert!((h[0] + 2.0 * 9.81 * 0.3f64.cos()).abs() < 1e-12);
/// ```
pub fn nonlinear_effects<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        rnea_core(model, data, q, qd, &[], Generalized::Nle)
    });
    Ok(&data.nle)
}

/// [`nonlinear_effects`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn nonlinear_effects_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    crate::tree::on_tree_inlined!(model, data, q, Some(qd), None, |data, q, qd, _| {
        rnea_core(model, data, q, qd, &[], Generalized::Nle)
    });
    Ok(&data.nle)
}
