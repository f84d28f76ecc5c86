//! Composite-rigid-body algorithm: the joint-space mass matrix `M(q)`.
//!
//! In the world frame, where composite inertias are plain sums (Pinocchio's scheme):
//! `Iᶜᵢ = Iᵢ + Σ_{children c} Iᶜ_c`, and for every joint `i` and every joint `j` on the path
//! from `i` to the root (`j = i` included), `M_ji = Sⱼᵀ Iᶜᵢ Sᵢ`, `S` the world motion subspaces.
//! Only those blocks are visited (the others are structurally zero); the lower triangle is
//! mirrored so the result is the full symmetric matrix. Mimic joints are scattered with their
//! multipliers (`M = Gᵀ M_tree G`). Units: kg·m² (revolute–revolute), kg·m, kg.

use crate::kinematics::{centre_on_base, place_body_in_world, restore_world_origin};
use nalgebra::{DMatrix, Vector3};
use urdyn_model::{Data, InputError, Model};
use urdyn_spatial::{Motion, Transform};

/// The full symmetric mass matrix `M(q)` (nv × nv), written to and returned as
/// `data.mass_matrix`. Also fills the world body placements (`data.world_x_body`),
/// `data.joint_axes_world` and `data.composite`, the last two with world axes; for a
/// floating-base model their origin is the base's position, which leaves M unchanged but exact
/// however far the robot is from the world origin.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_model::Data::new(&model);
/// let m = urdyn_algorithms::mass_matrix(&model, &mut data, &[0.3]).unwrap();
/// assert!((m[(0, 0)] - 2.0).abs() < 1e-12); // m L²
/// ```
pub fn mass_matrix<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d DMatrix<f64>, InputError> {
    model.check_configuration(q)?;
    require_dense(model, data)?;
    crba_core(model, data, q);
    Ok(&data.mass_matrix)
}

/// Fails unless `data` holds the dense `nv × nv` matrices (see `Data::kinematic`).
pub(crate) fn require_dense(model: &Model, data: &Data) -> Result<(), urdyn_model::InputError> {
    if data.has_dense(model) {
        Ok(())
    } else {
        Err(urdyn_model::InputError::Data(format!(
            "this Data has no nv × nv matrices (made by Data::kinematic, or for a model with nv = {}); use Data::new",
            data.tau.len()
        )))
    }
}

pub(crate) fn crba_core(model: &Model, data: &mut Data, q: &[f64]) {
    data.world_x_body[0] = Transform::identity();
    let mut origin = Vector3::zeros();
    for i in 1..model.nbodies() {
        let mut oxi = place_body_in_world(model, data, i, q);
        centre_on_base(model, data, i, &mut oxi, &mut origin);
        // Same as `jacobian::set_joint_axes_world`, kept inline here: sharing `oxi` with the
        // composite transform below measurably speeds CRBA up (~12% on talos).
        let joint = &model.joints[i];
        for k in 0..joint.kind.nv() {
            let s = joint.kind.column_in(k, &oxi);
            data.joint_axes_world
                .set_column(joint.idx_tree_v + k, &s.to_vector());
        }
        data.composite[i] = model.inertias[i].transformed(&oxi);
    }
    restore_world_origin(model, data, &origin);
    if !model.has_mimic() {
        crba_backward_independent(model, data);
        return;
    }
    let m = &mut data.mass_matrix;
    m.as_mut_slice().fill(0.0);
    for i in (1..model.nbodies()).rev() {
        let ji = &model.joints[i];
        let ki = ji.coupling().multiplier;
        for k in 0..ji.kind.nv() {
            let col = ji.idx_v + k;
            let s = Motion::from_vector(
                &data
                    .joint_axes_world
                    .fixed_view::<6, 1>(0, ji.idx_tree_v + k)
                    .into_owned(),
            );
            let f = data.composite[i].apply(&s).to_vector();
            let mut b = i;
            while b != 0 {
                let jb = &model.joints[b];
                let kb = jb.coupling().multiplier;
                for kk in 0..jb.kind.nv() {
                    if b == i && kk > k {
                        continue; // the diagonal block is filled from its lower triangle
                    }
                    let row = jb.idx_v + kk;
                    let val = ki
                        * kb
                        * data
                            .joint_axes_world
                            .fixed_view::<6, 1>(0, jb.idx_tree_v + kk)
                            .dot(&f);
                    m[(row, col)] += val;
                    if b != i || kk != k {
                        m[(col, row)] += val;
                    }
                }
                b = model.parents[b];
            }
        }
        let p = model.parents[i];
        if p != 0 {
            let ci = data.composite[i];
            data.composite[p] += ci;
        }
    }
}

/// The backward pass without mimic joints: every entry on a support path is assigned exactly
/// once (no multipliers, no accumulation). Row block `i` is `Sᵢᵀ [Iᶜ_j S_j]` over the joints
/// `j` of `i`'s subtree, whose columns are contiguous (depth-first order): `F_j = Iᶜ_j S_j` is
/// kept per column, so each row is a run of 6-vector dot products over consecutive memory
/// (Pinocchio's row-wise scheme) rather than a walk up the support path.
fn crba_backward_independent(model: &Model, data: &mut Data) {
    let nv = model.nv;
    let Data {
        mass_matrix,
        joint_axes_world,
        composite_axis_forces,
        composite,
        ..
    } = data;
    // Entries off every support path are structurally zero: they are never written here and
    // stay 0 from `Data::new` (as in Pinocchio), so M is not cleared on every call.
    let ms = mass_matrix.as_mut_slice(); // column-major nv × nv
    let s_all = joint_axes_world.as_slice(); // column c of S at 6c .. 6c + 6
    let f_all = composite_axis_forces.as_mut_slice();
    for i in (1..model.nbodies()).rev() {
        let ji = &model.joints[i];
        let c0 = ji.idx_v;
        let end = c0 + model.nv_subtree[i];
        for col in c0..c0 + ji.kind.nv() {
            let s = &s_all[6 * col..6 * col + 6];
            let f = composite[i].apply(&Motion::new(
                Vector3::new(s[0], s[1], s[2]),
                Vector3::new(s[3], s[4], s[5]),
            ));
            f_all[6 * col..6 * col + 6].copy_from_slice(&[
                f.linear.x,
                f.linear.y,
                f.linear.z,
                f.angular.x,
                f.angular.y,
                f.angular.z,
            ]);
        }
        for row in c0..c0 + ji.kind.nv() {
            let s = &s_all[6 * row..6 * row + 6];
            // A half of S that is exactly zero (a prismatic axis; a free-flyer's columns, since
            // the base is the frame origin here) contributes nothing: 3-term dot products.
            let half = if s[3] == 0.0 && s[4] == 0.0 && s[5] == 0.0 {
                Some(0)
            } else if s[0] == 0.0 && s[1] == 0.0 && s[2] == 0.0 {
                Some(3)
            } else {
                None
            };
            match half {
                Some(o) => {
                    let s = &s[o..o + 3];
                    for j in row..end {
                        let f = &f_all[6 * j + o..6 * j + o + 3];
                        let val = s[0] * f[0] + s[1] * f[1] + s[2] * f[2];
                        ms[j * nv + row] = val;
                        ms[row * nv + j] = val;
                    }
                }
                None => {
                    for j in row..end {
                        let f = &f_all[6 * j..6 * j + 6];
                        let val = (s[0] * f[0] + s[1] * f[1])
                            + (s[2] * f[2] + s[3] * f[3])
                            + (s[4] * f[4] + s[5] * f[5]);
                        ms[j * nv + row] = val;
                        ms[row * nv + j] = val;
                    }
                }
            }
        }
        let p = model.parents[i];
        if p != 0 {
            let ci = composite[i];
            composite[p] += ci;
        }
    }
}
