//! Generalized gravity `g(q) = ∂V/∂q = ID(q, 0, 0)` with `V = −Σ mᵢ gᵀ cᵢ`.
//!
//! One RNEA pass without velocities: `aᵢ = ⁱX_λ a_λ` from `a₀ = [−g; 0]`, `fᵢ = Iᵢ aᵢ`,
//! `gᵢ = Sᵢᵀ fᵢ` with forces accumulated towards the root.

use crate::Data;
use crate::kinematics::place_body_in_parent;
use crate::rnea::{Generalized, project_forces};
use nalgebra::DVector;
use urdyn_model::{InputError, Model};
use urdyn_spatial::{Motion, Real, Transform};

/// The generalized gravity vector `g(q)` (N·m or N, length nv), written to and returned as
/// `data.gravity()`. With it, the torque that holds the robot still at `q` is `τ = g(q)`.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // A 2 kg point mass 1 m along x, gravity −z, joint about +y: g = −m g L.
/// let g = urdyn_algorithms::gravity_torques(&model, &mut data, &[0.0]).unwrap();
/// assert!((g[0] + 2.0 * 9.81).abs() < 1e-12);
/// ```
pub fn gravity_torques<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        gravity_core(model, data, q)
    });
    Ok(&data.gravity)
}

/// [`gravity_torques`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn gravity_torques_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    crate::tree::on_tree_inlined!(model, data, q, None, None, |data, q, _, _| {
        gravity_core(model, data, q)
    });
    Ok(&data.gravity)
}

/// [`gravity_torques`] on tree coordinates.
#[cfg_attr(not(debug_assertions), inline(always))]
fn gravity_core<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S]) {
    data.world_x_body[0] = Transform::identity();
    data.a[0] = Motion::new(-model.gravity(), nalgebra::Vector3::zeros());
    for i in 1..model.nbodies() {
        let x = place_body_in_parent(model, data, i, q);
        // At rest every body's acceleration is the gravity offset alone, a pure
        // translation `[Rᵀ a_λ; 0]` (the products of its zero angular half, which IEEE
        // arithmetic does not fold, are skipped), and `fᵢ = Iᵢ aᵢ = [m a; h × a]`.
        let a = x.rotation.transpose() * data.a[model.parents()[i]].linear;
        data.a[i] = Motion::new(a, nalgebra::Vector3::zeros());
        data.f[i] = model.inertias()[i].apply_linear(&a);
    }
    project_forces(model, data, Generalized::Gravity);
}
