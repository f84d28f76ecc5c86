//! The Coriolis matrix `C(q, q̇)` built from the Christoffel symbols of the first kind,
//! `C_ij = Σ_k Γ_ijk q̇_k`, `Γ_ijk = ½(∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i)`, computed by a
//! recursive O(n·depth) algorithm (Echeandia & Wensing 2021; Pinocchio's
//! `computeCoriolisMatrix`), never by finite differences.
//!
//! All quantities are in the **world frame**: `Sⱼ` the world motion subspace of joint j,
//! `Ṡⱼ = vⱼ ×ₘ Sⱼ` with `vⱼ` the world spatial velocity of body j, `Iᵢ` the world spatial
//! inertia and `Bᵢ = ½[(vᵢ×*) Iᵢ − Iᵢ (vᵢ×ₘ) + (Iᵢ vᵢ)×̄*]` the body Coriolis matrix
//! (`(f×̄*) v := v ×* f`), which satisfies `Bᵢ vᵢ = vᵢ ×* Iᵢ vᵢ` and `Bᵢ + Bᵢᵀ = İᵢ`.
//! With composites `Iᶜ`, `Bᶜ` (sums over subtrees), for `j ⪯ i` (j on the path from i to the
//! root): `C_ji = Sⱼᵀ (Iᶜᵢ Ṡᵢ + Bᶜᵢ Sᵢ)` and `C_ij = Sᵢᵀ (Iᶜᵢ Ṡⱼ + Bᶜᵢ Sⱼ)` (j ≠ i).
//!
//! Properties: `Ṁ = C + Cᵀ` (so `Ṁ − 2C` is skew-symmetric), `C q̇ + g = h`, and for
//! joints whose velocity is `q̇` (all but planar/floating), `C = ½ ∂h/∂q̇`.
//! The recursion runs on tree coordinates; mimic joints enter through the map
//! `C = Gᵀ C_tree G` (`crate::tree`). A joint kind with a non-zero bias `cⱼ` would need its
//! `∂S/∂q` here; every kind today has constant `S` in its child frame.

use crate::Data;
use crate::kinematics::{centre_on_base, move_body, place_body, restore_world_origin};
use nalgebra::{DMatrix, Matrix6, Vector6};
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Motion, SpatialInertia, Transform, skew};

/// The body Coriolis matrix `B = ½[(v×*) I − I (v×ₘ) + (I v)×̄*]` of inertia `I` (world
/// frame) moving with `v`, assembled by 3×3 blocks. With `I = [[m 1, −[h]], [[h], Ī]]`,
/// `W = [ω]`, `V = [v]`, `H = [h]` and `I v = [f; n]`:
/// `B₁₁ = 0`, `B₁₂ = ½(HW − WH − mV − [f])`, `B₂₁ = ½(mV + WH − HW − [f])`,
/// `B₂₂ = ½(WĪ − ĪW − VH − HV − [n])`.
pub(crate) fn body_coriolis_matrix(inertia: &SpatialInertia, v: &Motion) -> Matrix6<f64> {
    let w = skew(&v.angular);
    let vl = skew(&v.linear);
    let h = skew(&inertia.first_moment);
    let f = inertia.apply(v);
    let (wh, hw) = (w * h, h * w);
    let mv = vl * inertia.mass;
    let fl = skew(&f.linear);
    let b12 = (hw - wh - mv - fl) * 0.5;
    let b21 = (mv + wh - hw - fl) * 0.5;
    let ib = &inertia.rotational;
    let b22 = (w * ib - ib * w - vl * h - h * vl - skew(&f.angular)) * 0.5;
    let mut b = Matrix6::zeros();
    b.fixed_view_mut::<3, 3>(0, 3).copy_from(&b12);
    b.fixed_view_mut::<3, 3>(3, 0).copy_from(&b21);
    b.fixed_view_mut::<3, 3>(3, 3).copy_from(&b22);
    b
}

/// The Coriolis matrix `C(q, q̇)` (nv × nv, N·m·s per rad for revolute joints), written to and
/// returned as `data.coriolis()`. Also fills the placements (`data.parent_x_body()`,
/// `data.world_x_body()`) and body velocities `data.v()`.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let c = urdyn_algorithms::coriolis_matrix(&model, &mut data, &[0.3], &[2.0]).unwrap();
/// assert!(c[(0, 0)].abs() < 1e-12); // a single joint has no velocity-product torque
/// ```
pub fn coriolis_matrix<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    qd: &[f64],
) -> Result<&'d DMatrix<f64>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    crate::crba::require_dense(data)?;
    crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        coriolis_forward(model, data, q, qd)
    });
    let Data {
        coriolis,
        tree_out,
        coriolis_ws,
        ..
    } = data;
    if model.mimic().is_identity() {
        coriolis_backward(model, coriolis_ws, coriolis);
    } else {
        coriolis_backward(model, coriolis_ws, &mut tree_out.coriolis);
        model
            .mimic()
            .reduce_matrix(tree_out.coriolis.as_slice(), coriolis.as_mut_slice());
    }
    Ok(&data.coriolis)
}

/// Placements, velocities, centred subspaces, their rates, inertias and body Coriolis
/// matrices (tree coordinates).
fn coriolis_forward(model: &Model, data: &mut Data, q: &[f64], qd: &[f64]) {
    data.world_x_body[0] = Transform::identity();
    data.v[0] = Motion::zero();
    let mut origin = nalgebra::Vector3::zeros();
    for i in 1..model.nbodies() {
        let (x, mut oxi) = place_body(model, data, i, q);
        centre_on_base(model, data, i, &mut oxi, &mut origin);
        let (v, _) = move_body(model, data, i, &x, qd);
        let joint = &model.joints()[i];
        let vw = oxi.act_motion(&v);
        let ws = &mut data.coriolis_ws;
        for k in 0..joint.nv() {
            let s = joint.kind().column_in(k, &oxi);
            ws.axes.set_column(joint.idx_v_tree() + k, &s.to_vector());
            ws.axes_dot
                .set_column(joint.idx_v_tree() + k, &vw.cross(&s).to_vector());
        }
        let ow = model.inertias()[i].transformed(&oxi);
        ws.composite[i] = ow;
        ws.body_matrices[i] = body_coriolis_matrix(&ow, &vw);
    }
    restore_world_origin(model, data, &origin);
}

/// The backward pass into the `nv_tree × nv_tree` matrix `c`.
fn coriolis_backward(model: &Model, ws: &mut crate::data::CoriolisWorkspace, c: &mut DMatrix<f64>) {
    c.as_mut_slice().fill(0.0);
    let joints = model.joints();
    for i in (1..model.nbodies()).rev() {
        let ji = &joints[i];
        let ic = ws.composite[i];
        let bc = ws.body_matrices[i];
        for k in 0..ji.nv() {
            let col = ji.idx_v_tree() + k;
            let s: Vector6<f64> = ws.axes.column(col).into_owned();
            let sd: Vector6<f64> = ws.axes_dot.column(col).into_owned();
            let f1 = ic.apply(&Motion::from_vector(&sd)).to_vector() + bc * s;
            let f2 = ic.apply(&Motion::from_vector(&s)).to_vector();
            let f3 = bc.transpose() * s;
            let mut b = i;
            while b != 0 {
                let jb = &joints[b];
                for kk in 0..jb.nv() {
                    let row = jb.idx_v_tree() + kk;
                    let sb = ws.axes.column(row);
                    c[(row, col)] += sb.dot(&f1);
                    if b != i {
                        let sdb = ws.axes_dot.column(row);
                        c[(col, row)] += f2.dot(&sdb) + f3.dot(&sb);
                    }
                }
                b = model.parents()[b];
            }
        }
        let p = model.parents()[i];
        if p != 0 {
            let ci = ws.composite[i];
            ws.composite[p] += ci;
            let bi = ws.body_matrices[i];
            ws.body_matrices[p] += bi;
        }
    }
}
