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
use crate::kinematics::{place_body_in_parent, place_body_in_world};
use nalgebra::{DMatrix, DVector, SMatrix, Vector3};
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Force, Motion, Real, Transform, skew};

/// The 6 × 10 body regressor `A` with `I a + v ×* I v = A π`.
fn body_regressor<S: Real>(v: &Motion<S>, a: &Motion<S>) -> SMatrix<S, 6, 10> {
    let (vl, w) = (&v.linear, &v.angular);
    let (al, alpha) = (&a.linear, &a.angular);
    let at = al + w.cross(vl);
    let sw = skew(w);
    let top_h = skew(alpha) + sw * sw;
    let bottom_h = -skew(&at);
    // L(u): the 3 × 6 map of (xx, xy, yy, xz, yz, zz) to Ī u.
    let l = |u: &Vector3<S>| {
        let o = S::zero();
        SMatrix::<S, 3, 6>::from_row_slice(&[
            u.x, u.y, o, u.z, o, o, //
            o, u.x, u.y, o, u.z, o, //
            o, o, o, u.x, u.y, u.z,
        ])
    };
    let inertial = l(alpha) + sw * l(w);
    let mut out = SMatrix::<S, 6, 10>::zeros();
    out.fixed_view_mut::<3, 1>(0, 0).copy_from(&at);
    out.fixed_view_mut::<3, 3>(0, 1).copy_from(&top_h);
    out.fixed_view_mut::<3, 3>(3, 1).copy_from(&bottom_h);
    out.fixed_view_mut::<3, 6>(3, 4).copy_from(&inertial);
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

/// Tree coordinates: the forward pass of RNEA, then each body's `A` carried to the root.
fn regressor_core<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S], qd: &[S], qdd: &[S]) {
    let nb = model.nbodies();
    let joints = model.joints();
    data.v[0] = Motion::zero();
    data.a[0] = Motion::new(-model.gravity(), Vector3::zeros());
    for i in 1..nb {
        let x = place_body_in_parent(model, data, i, q);
        let joint = &joints[i];
        let kind = joint.kind();
        let p = model.parents()[i];
        let vj = kind.motion(joint.v_of(qd));
        let v = x.inv_act_motion(&data.v[p]) + vj;
        let mut a = x.inv_act_motion(&data.a[p]) + v.cross(&vj) + kind.motion(joint.v_of(qdd));
        if kind.has_bias() {
            a += kind.bias(joint.q_of(q), joint.v_of(qd));
        }
        data.v[i] = v;
        data.a[i] = a;
    }
    let identity = model.mimic().is_identity();
    let Data {
        v,
        a,
        parent_x_body,
        regressor,
        tree_out,
        ..
    } = data;
    let y = if identity {
        regressor
    } else {
        &mut tree_out.regressor
    };
    y.fill(S::zero());
    for i in 1..nb {
        let mut block = body_regressor(&v[i], &a[i]);
        let mut j = i;
        loop {
            let joint = &joints[j];
            for c in 0..10 {
                let f = Force::from_vector(&block.column(c).into_owned());
                for k in 0..joint.nv() {
                    y[(joint.idx_v_tree() + k, 10 * (i - 1) + c)] = joint.kind().project(&f, k);
                }
            }
            let p = model.parents()[j];
            if p == 0 {
                break;
            }
            let x = &parent_x_body[j];
            for c in 0..10 {
                let f = x.act_force(&Force::from_vector(&block.column(c).into_owned()));
                block.set_column(c, &f.to_vector());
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
