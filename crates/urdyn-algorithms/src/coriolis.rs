//! The Coriolis matrix `C(q, q̇)` built from the Christoffel symbols of the first kind,
//! `C_ij = Σ_k Γ_ijk q̇_k`, `Γ_ijk = ½(∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i)`, computed by a
//! recursive O(n·depth) algorithm (Echeandia & Wensing 2021; Pinocchio's
//! `computeCoriolisMatrix`), never by finite differences.
//!
//! All quantities have **world axes**, each body's about its own origin (translation-invariant,
//! and no lever arm longer than the robot's own; they move between bodies by the offsets of
//! their origins, `n += d × f` for forces, `T(d)` for inertias and body Coriolis matrices):
//! `Sⱼ` the motion subspace of joint j, `Ṡⱼ = vⱼ ×ₘ Sⱼ` with `vⱼ` the spatial velocity of
//! body j, `Iᵢ` the spatial inertia and `Bᵢ = ½[(vᵢ×*) Iᵢ − Iᵢ (vᵢ×ₘ) + (Iᵢ vᵢ)×̄*]` the body Coriolis matrix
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
use crate::kinematics::{move_forces, place_body_with_offset, shifted};
use nalgebra::{DMatrix, Vector3};
use urdyn_model::{InputError, JointModel, Model, NO_COLUMN};
use urdyn_spatial::{BodyCoriolis, Motion, Real, Transform, dot6};

/// The Coriolis matrix `C(q, q̇)` (nv × nv, N·m·s per rad for revolute joints), written to and
/// returned as `data.coriolis()`. Also fills the world placements (`data.world_x_body()`).
///
/// Cost: one pass over the bodies plus 18 multiply-adds for every pair of columns `(j, i)`
/// with `j` on `i`'s support path — O(n·depth), like CRBA.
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
pub fn coriolis_matrix<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
) -> Result<&'d DMatrix<S>, InputError> {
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
        coriolis_backward(model, coriolis_ws, coriolis.as_mut_slice());
    } else {
        coriolis_backward(model, coriolis_ws, tree_out.coriolis.as_mut_slice());
        model
            .mimic()
            .reduce_matrix(tree_out.coriolis.as_slice(), coriolis.as_mut_slice());
    }
    Ok(&data.coriolis)
}

/// Placements, velocities `vᵢ = T(dᵢ) v_λ + Σₖ Sₖ q̇ₖ` (world axes about each body's origin:
/// `T(d)` adds `ω × d` to the linear part), subspaces and their rates `[Sₖ; Ṡₖ]`, inertias and
/// body Coriolis matrices (tree coordinates).
fn coriolis_forward<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S], qd: &[S]) {
    data.world_x_body[0] = Transform::identity();
    let joints = model.joints();
    data.coriolis_ws.velocities[0] = Motion::zero();
    for i in 1..model.nbodies() {
        let (axes_only, d) = place_body_with_offset(model, data, i, q);
        let joint = &joints[i];
        let ws = &mut data.coriolis_ws;
        let mut ov = shifted(&ws.velocities[model.parents()[i]], &d);
        let (c0, nv) = (joint.idx_v_tree(), joint.nv());
        let qdi = joint.v_of(qd);
        for k in 0..nv {
            let s = joint.kind().column_rotated(k, &axes_only.rotation);
            ws.columns[c0 + k][..6].copy_from_slice(s.to_vector().as_slice());
            ov += s * qdi[k];
        }
        ws.velocities[i] = ov;
        ws.offsets[i] = d;
        for k in 0..nv {
            let col = &mut ws.columns[c0 + k];
            let s = Motion::new(
                Vector3::new(col[0], col[1], col[2]),
                Vector3::new(col[3], col[4], col[5]),
            );
            col[6..].copy_from_slice(ov.cross(&s).to_vector().as_slice());
        }
        let ow = model.inertias()[i].rotated(&axes_only.rotation);
        ws.composite[i] = ow;
        ws.body_matrices[i] = BodyCoriolis::new(&ow, &ov);
    }
}

/// The backward pass into the column-major `nv_tree × nv_tree` matrix `c`. For column `i`
/// (joint body `b`, composites `Iᶜ`, `Bᶜ` of `b`'s subtree) and every column `j` on its support
/// path: `C_ji = Sⱼ · f₁` with `f₁ = Iᶜ Ṡᵢ + Bᶜ Sᵢ`, and `C_ij = Ṡⱼ · (Iᶜ Sᵢ) + Sⱼ · (Bᶜᵀ Sᵢ)`
/// (which for two columns of one joint is the same `Sᵢ · (Iᶜ Ṡⱼ + Bᶜ Sⱼ)`). Every entry on a
/// support path is assigned exactly once; the others are structural zeros, zero since
/// `Data::new` and never written (the matrix is private to `Data`).
fn coriolis_backward<S: Real>(
    model: &Model<S>,
    ws: &mut crate::data::CoriolisWorkspace<S>,
    c: &mut [S],
) {
    let n = model.nv_tree();
    let joints = model.joints();
    let parent_columns = model.parent_columns();
    let crate::data::CoriolisWorkspace {
        composite,
        body_matrices,
        columns,
        offsets,
        ..
    } = ws;
    for i in (1..model.nbodies()).rev() {
        let ji = &joints[i];
        let ic = composite[i];
        let bc = body_matrices[i];
        for col in ji.idx_v_tree()..ji.idx_v_tree() + ji.nv() {
            let sc = &columns[col];
            let s = Motion::new(
                Vector3::new(sc[0], sc[1], sc[2]),
                Vector3::new(sc[3], sc[4], sc[5]),
            );
            let sd = Motion::new(
                Vector3::new(sc[6], sc[7], sc[8]),
                Vector3::new(sc[9], sc[10], sc[11]),
            );
            let mut f1: [S; 6] = (ic.apply(&sd) + bc.apply(&s)).to_vector().into();
            let mut f2: [S; 6] = ic.apply(&s).to_vector().into();
            let mut f3: [S; 6] = bc.apply_transpose(&s).to_vector().into();
            c[col * n + col] = dot6(&sc[..6], &f1);
            // Up the support path; the forces move to each ancestor body's origin as the walk
            // leaves a body.
            let mut body = i;
            let mut r = parent_columns[col];
            while r != NO_COLUMN {
                while r < joints[body].idx_v_tree() {
                    let d = &offsets[body];
                    move_forces(&mut f1, d);
                    move_forces(&mut f2, d);
                    move_forces(&mut f3, d);
                    body = model.parents()[body];
                }
                let sr = &columns[r];
                c[col * n + r] = dot6(&sr[..6], &f1);
                // Bᶜᵀ Sᵢ against Sⱼ, Iᶜ Sᵢ against Ṡⱼ.
                c[r * n + col] = dot6(&sr[..6], &f3) + dot6(&sr[6..], &f2);
                r = parent_columns[r];
            }
        }
        let p = model.parents()[i];
        if p != 0 {
            let d = offsets[i];
            composite[p] += ic.translated(&d);
            body_matrices[p] += bc.translated(&d);
        }
    }
}
