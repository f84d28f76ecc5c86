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
//! Mimic joints: `C = Gᵀ C_tree G`.

use crate::kinematics::{centre_on_base, move_body, place_body, restore_world_origin};
use nalgebra::{DMatrix, Matrix6, Vector6};
use urdyn_model::{Data, InputError, Model};
use urdyn_spatial::{Motion, SpatialInertia, Transform, skew};

/// The body Coriolis matrix `B = ½[(v×*) I − I (v×ₘ) + (I v)×̄*]` of inertia `I` (world
/// frame) moving with `v`, assembled by 3×3 blocks. With `I = [[m 1, −[h]], [[h], Ī]]`,
/// `W = [ω]`, `V = [v]`, `H = [h]` and `I v = [f; n]`:
/// `B₁₁ = 0`, `B₁₂ = ½(HW − WH − mV − [f])`, `B₂₁ = ½(mV + WH − HW − [f])`,
/// `B₂₂ = ½(WĪ − ĪW − VH − HV − [n])`.
fn body_coriolis_matrix(inertia: &SpatialInertia, v: &Motion) -> Matrix6<f64> {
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
/// returned as `data.coriolis`. Also fills placements, `data.joint_axes_world` (world
/// Jacobian columns) and `data.joint_axes_world_dot`; uses `data.composite` (world frame),
/// `data.articulated_inertia` and `data.u_matrix` as scratch.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_model::Data::new(&model);
/// let c = urdyn_algorithms::coriolis_matrix(&model, &mut data, &[0.3], &[2.0]).unwrap();
/// assert!(c[(0, 0)].abs() < 1e-12); // a single joint has no velocity-product torque
/// ```
pub fn coriolis_matrix<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    qd: &[f64],
) -> Result<&'d DMatrix<f64>, InputError> {
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    crate::crba::require_dense(model, data)?;
    data.world_x_body[0] = Transform::identity();
    data.v[0] = Motion::zero();
    let mut origin = nalgebra::Vector3::zeros();
    for i in 1..model.nbodies() {
        let (x, mut oxi) = place_body(model, data, i, q);
        centre_on_base(model, data, i, &mut oxi, &mut origin);
        let (v, _) = move_body(model, data, i, &x, qd);
        let joint = &model.joints[i];
        let vw = oxi.act_motion(&v);
        for k in 0..joint.kind.nv() {
            let s = joint.kind.column_in(k, &oxi);
            data.joint_axes_world
                .set_column(joint.idx_tree_v + k, &s.to_vector());
            data.joint_axes_world_dot
                .set_column(joint.idx_tree_v + k, &vw.cross(&s).to_vector());
        }
        let ow = model.inertias[i].transformed(&oxi);
        data.composite[i] = ow;
        data.u_matrix[i] = body_coriolis_matrix(&ow, &vw);
    }
    restore_world_origin(model, data, &origin);
    let c = &mut data.coriolis;
    c.as_mut_slice().fill(0.0);
    for i in (1..model.nbodies()).rev() {
        let ji = &model.joints[i];
        let ki = ji.coupling().multiplier;
        let ic = data.composite[i];
        let bc = data.u_matrix[i];
        for k in 0..ji.kind.nv() {
            let t = ji.idx_tree_v + k;
            let s: Vector6<f64> = data.joint_axes_world.column(t).into_owned();
            let sd: Vector6<f64> = data.joint_axes_world_dot.column(t).into_owned();
            let f1 = ic.apply(&Motion::from_vector(&sd)).to_vector() + bc * s;
            let f2 = ic.apply(&Motion::from_vector(&s)).to_vector();
            let f3 = bc.transpose() * s;
            let col = ji.idx_v + k;
            let mut b = i;
            while b != 0 {
                let jb = &model.joints[b];
                let kb = jb.coupling().multiplier;
                for kk in 0..jb.kind.nv() {
                    let tb = jb.idx_tree_v + kk;
                    let sb = data.joint_axes_world.column(tb);
                    let row = jb.idx_v + kk;
                    c[(row, col)] += ki * kb * sb.dot(&f1);
                    if b != i {
                        let sdb = data.joint_axes_world_dot.column(tb);
                        c[(col, row)] += ki * kb * (f2.dot(&sdb) + f3.dot(&sb));
                    }
                }
                b = model.parents[b];
            }
        }
        let p = model.parents[i];
        if p != 0 {
            let ci = data.composite[i];
            data.composite[p] += ci;
            let bi = data.u_matrix[i];
            data.u_matrix[p] += bi;
        }
    }
    Ok(&data.coriolis)
}
