//! The inertial-parameter regressors: inverse dynamics, kinetic and potential energy are
//! linear in the bodies' inertial parameters, `τ = Y(q, q̇, q̈) π`, `T = Y_T(q, q̇) π`,
//! `V = Y_V(q) π`.
//!
//! Parameters of body `i` (bodies `1 … nb−1`, ten each, Pinocchio's order and frame):
//! `πᵢ = [m, m cₓ, m c_y, m c_z, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]`, the mass, the first moment
//! `h = m c` and the rotational inertia `Ī` **about the body frame's origin** in body axes
//! (`Ī = I_c − m[c]²`), as [`Model::dynamic_parameters`] returns them. Column block
//! `10 (i − 1) .. 10 i` of each regressor belongs to body `i`.
//!
//! With `vᵢ = [v; ω]`, `aᵢ = [a; α]` (body frame, `a₀ = [−g; 0]` as in RNEA) and
//! `ã = a + ω × v`, the body force `fᵢ = Iᵢaᵢ + vᵢ ×* Iᵢvᵢ` is `Aᵢ πᵢ` with
//! `Aᵢ = [[ã, [α] + [ω]², 0], [0, −[ã], L(α) + [ω] L(ω)]]` (`L(w) p = Ī w` for the six
//! entries `p` of `Ī`); then row block `j` of column block `i` is `Sⱼᵀ ʲX*ᵢ Aᵢ` for every
//! joint `j` on the path from body `i` to the root (zero elsewhere).

use crate::Data;
use crate::crba::require_derivatives;
use crate::kinematics::{move_body, place_body_in_parent, place_body_in_world};
use nalgebra::{DMatrix, DVector, SMatrix, Vector3};
use urdyn_model::{InputError, JointKind, JointModel, Model};
use urdyn_spatial::{Motion, Real, Transform, dot6};

/// The 6 × 10 body regressor `A` with `I a + v ×* I v = A π`, column by column (see the
/// module documentation).
#[cfg_attr(not(debug_assertions), inline(always))]
fn body_regressor<S: Real>(v: &Motion<S>, a: &Motion<S>) -> SMatrix<S, 6, 10> {
    let (vl, w) = (&v.linear, &v.angular);
    let (al, alpha) = (&a.linear, &a.angular);
    let at = al + w.cross(vl);
    let o = S::zero();
    let mut out = SMatrix::<S, 6, 10>::zeros();
    let mut set = |c: usize, top: Vector3<S>, bottom: Vector3<S>| {
        let mut col = out.column_mut(c);
        col[0] = top.x;
        col[1] = top.y;
        col[2] = top.z;
        col[3] = bottom.x;
        col[4] = bottom.y;
        col[5] = bottom.z;
    };
    set(0, at, Vector3::zeros());
    // First moment: top ([α] + [ω]²) h = α × h + ω × (ω × h), bottom −[ã] h = h × ã.
    for (k, e) in [Vector3::x(), Vector3::y(), Vector3::z()]
        .iter()
        .enumerate()
    {
        let e: Vector3<S> = e.map(S::from_f64);
        set(1 + k, alpha.cross(&e) + w.cross(&w.cross(&e)), e.cross(&at));
    }
    // Rotational inertia, parameters (xx, xy, yy, xz, yz, zz): Ī α + ω × (Ī ω) is
    // L(α) + [ω] L(ω), with column k of L(u) the derivative of Ī u by parameter k.
    let l = |u: &Vector3<S>, k: usize| match k {
        0 => Vector3::new(u.x, o, o),
        1 => Vector3::new(u.y, u.x, o),
        2 => Vector3::new(o, u.y, o),
        3 => Vector3::new(u.z, o, u.x),
        4 => Vector3::new(o, u.z, u.y),
        _ => Vector3::new(o, o, u.z),
    };
    for k in 0..6 {
        set(4 + k, Vector3::zeros(), l(alpha, k) + w.cross(&l(w, k)));
    }
    out
}

/// The inverse-dynamics regressor `Y(q, q̇, q̈)` (nv × 10 (nb − 1), see the module
/// documentation), written to and returned as `data.torque_regressor()`: `Y π = RNEA(q, q̇, q̈)`
/// for `π` = [`Model::dynamic_parameters`]. Pinocchio's `computeJointTorqueRegressor`.
/// Needs a `Data::new` (the derivative level).
pub fn joint_torque_regressor<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
) -> Result<&'d DMatrix<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    require_derivatives(data)?;
    crate::tree::on_tree(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        regressor_core(model, data, q, qd, qdd)
    });
    if !model.mimic().is_identity() {
        let Data {
            regressor,
            tree_out,
            ..
        } = data;
        let (nt, cols) = (model.nv_tree(), regressor.ncols());
        for c in 0..cols {
            let src = &tree_out.regressor.as_slice()[c * nt..(c + 1) * nt];
            let dst = &mut regressor.as_mut_slice()[c * model.nv()..(c + 1) * model.nv()];
            model.mimic().reduce_force(src, dst);
        }
    }
    Ok(&data.regressor)
}

/// Tree coordinates: the forward pass of RNEA (body frames), each body's `A` turned to world
/// axes about its own origin, then carried to the root by the origin offsets only
/// (`n += d × f`, the body-centred scheme of the world-axis recursions) and projected on
/// each joint's `S` in the same axes.
fn regressor_core<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S], qd: &[S], qdd: &[S]) {
    let nb = model.nbodies();
    let joints = model.joints();
    data.v[0] = Motion::zero();
    data.a[0] = Motion::new(-model.gravity(), Vector3::zeros());
    if nb < 2 {
        return; // no moving body: Y is 0 × 0
    }
    data.regressor_ws.rotations[0] = nalgebra::Matrix3::identity();
    for i in 1..nb {
        let joint = &joints[i];
        let kind = joint.kind();
        let p = model.parents()[i];
        let x = place_body_in_parent(model, data, i, q);
        let (v, vj) = move_body(model, data, i, &x, qd);
        let mut a = x.inv_act_motion(&data.a[p]) + v.cross(&vj) + kind.motion(joint.v_of(qdd));
        if kind.has_bias() {
            a += kind.bias(joint.q_of(q), joint.v_of(qd));
        }
        data.a[i] = a;
        let ws = &mut data.regressor_ws;
        let parent_rotation = ws.rotations[p];
        let rotation = parent_rotation * x.rotation;
        ws.rotations[i] = rotation;
        ws.offsets[i] = parent_rotation * x.translation;
        let body = body_regressor(&v, &a);
        let world = &mut ws.blocks[i];
        for c in 0..10 {
            let col = body.column(c);
            let f = rotation * Vector3::new(col[0], col[1], col[2]);
            let n = rotation * Vector3::new(col[3], col[4], col[5]);
            let mut out = world.column_mut(c);
            out[0] = f.x;
            out[1] = f.y;
            out[2] = f.z;
            out[3] = n.x;
            out[4] = n.y;
            out[5] = n.z;
        }
        let c0 = joint.idx_v_tree();
        kind.columns_rotated(
            &rotation,
            &mut ws.axes.as_mut_slice()[6 * c0..6 * (c0 + joint.nv())],
        );
    }
    let identity = model.mimic().is_identity();
    let Data {
        regressor,
        tree_out,
        regressor_ws: ws,
        ..
    } = data;
    let y = if identity {
        regressor
    } else {
        &mut tree_out.regressor
    };
    // Entries (j, block i) with j not on body i's support path are structural zeros: zero
    // from allocation, never written (by this or any other algorithm).
    let axes = ws.axes.as_slice();
    for i in 1..nb {
        let mut block = ws.blocks[i];
        let mut j = i;
        loop {
            let joint = &joints[j];
            let c0 = joint.idx_v_tree();
            if matches!(joint.kind(), JointKind::Floating(_)) {
                // A free-flyer's S in world axes is blockdiag(R, R): each column is exactly
                // zero on one half, so each row is a 3-term product (summed as dot6 would).
                for (k, half) in [(0, 0), (1, 0), (2, 0), (3, 3), (4, 3), (5, 3)] {
                    let s = &axes[6 * (c0 + k) + half..6 * (c0 + k) + half + 3];
                    for c in 0..10 {
                        let f = &block.as_slice()[6 * c + half..6 * c + half + 3];
                        y[(c0 + k, 10 * (i - 1) + c)] = if half == 0 {
                            (s[0] * f[0] + s[1] * f[1]) + s[2] * f[2]
                        } else {
                            s[0] * f[0] + (s[1] * f[1] + s[2] * f[2])
                        };
                    }
                }
            } else {
                for k in 0..joint.nv() {
                    let row = c0 + k;
                    let s = &axes[6 * row..6 * row + 6];
                    for c in 0..10 {
                        y[(row, 10 * (i - 1) + c)] = dot6(s, block.column(c).as_slice());
                    }
                }
            }
            let p = model.parents()[j];
            if p == 0 {
                break;
            }
            let d = ws.offsets[j];
            for c in 0..10 {
                let mut col = block.column_mut(c);
                let n = d.cross(&Vector3::new(col[0], col[1], col[2]));
                col[3] += n.x;
                col[4] += n.y;
                col[5] += n.z;
            }
            j = p;
        }
    }
}

/// The kinetic-energy regressor `Y_T(q, q̇)` (length 10 (nb − 1)): `T = Y_T · π`. Row of
/// body `i` with `vᵢ = [v; ω]` (body frame): `[½ v·v, v × ω, ½ωₓ², ωₓω_y, ½ω_y², ωₓω_z,
/// ω_yω_z, ½ω_z²]`. Pinocchio's `computeKineticEnergyRegressor`.
pub fn kinetic_energy_regressor<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        data.v[0] = Motion::zero();
        let half = S::from_f64(0.5);
        for i in 1..model.nbodies() {
            let x = place_body_in_parent(model, data, i, q);
            let (v, _) = crate::kinematics::move_body(model, data, i, &x, qd);
            let (vl, w) = (v.linear, v.angular);
            let vw = vl.cross(&w);
            let row = &mut data.kinetic_regressor.as_mut_slice()[10 * (i - 1)..10 * i];
            row.copy_from_slice(&[
                half * vl.dot(&vl),
                vw.x,
                vw.y,
                vw.z,
                half * w.x * w.x,
                w.x * w.y,
                half * w.y * w.y,
                w.x * w.z,
                w.y * w.z,
                half * w.z * w.z,
            ]);
        }
    });
    Ok(&data.kinetic_regressor)
}

/// The potential-energy regressor `Y_V(q)` (length 10 (nb − 1)): `V = Y_V · π` with
/// `V = −Σᵢ g · (mᵢ pᵢ + Rᵢ hᵢ)` (world frame, the convention of
/// [`potential_energy`](crate::potential_energy)); row of body `i`: `[−g·pᵢ, −Rᵢᵀg, 0₆]`.
/// Pinocchio's `computePotentialEnergyRegressor`.
pub fn potential_energy_regressor<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DVector<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        data.world_x_body[0] = Transform::identity();
        let g = *model.gravity();
        for i in 1..model.nbodies() {
            let x = place_body_in_world(model, data, i, q);
            let rg: Vector3<S> = x.rotation.transpose() * g;
            let row = &mut data.potential_regressor.as_mut_slice()[10 * (i - 1)..10 * i];
            row.fill(S::zero());
            row[0] = -g.dot(&x.translation);
            row[1] = -rg.x;
            row[2] = -rg.y;
            row[3] = -rg.z;
        }
    });
    Ok(&data.potential_regressor)
}
