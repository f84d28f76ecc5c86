//! Analytical derivatives of inverse dynamics: `∂τ/∂q`, `∂τ/∂q̇` (and `∂τ/∂q̈ = M`) by the
//! recursive method of Carpentier & Mansard (RSS 2018, Pinocchio's
//! `computeRNEADerivatives`), O(n·depth), and the static-torque derivative `∂g/∂q`.
//!
//! In a frame with world axes (origin at body 1, as CRBA): per body `vᵢ`, `aᵢ` (with the
//! gravity offset), `Iᵢ`, `fᵢ = Iᵢaᵢ + vᵢ ×* Iᵢvᵢ`, `Ḃᵢ = (vᵢ×*)Iᵢ − Iᵢ(vᵢ×) + (Iᵢvᵢ)×̄*`; per
//! joint column `Sⱼ`, `∂v/∂qⱼ = v_λ × Sⱼ`, `∂a/∂qⱼ = a_λ × Sⱼ + v_λ × ∂v/∂qⱼ`,
//! `∂a/∂q̇ⱼ = vⱼ × Sⱼ + ∂v/∂qⱼ`. Backward, with composites `Iᶜ`, `Ḃᶜ`, `fᶜ`:
//! `∂τᵢ/∂qⱼ = Sᵢᵀ(Ḃᶜⱼ ∂v/∂qⱼ + Iᶜⱼ ∂a/∂qⱼ [+ Sⱼ ×* fᶜⱼ for j below i])` for j in i's subtree, and
//! for j above i `∂τᵢ/∂qⱼ = (IᶜᵢSᵢ)ᵀ ∂a/∂qⱼ + (ḂᶜᵢᵀSᵢ)ᵀ ∂v/∂qⱼ`; likewise for q̇.
//!
//! Conventions: `q` perturbations live in the tangent space, `q ⊕ δq` with the floating base's
//! `δq` in the base frame (Pinocchio's); mimic joints in follow mode give derivatives in
//! reduced coordinates, `Gᵀ (∂τ_tree/∂q_tree) G`.

use crate::Data;
use crate::crba::require_derivatives;
use crate::kinematics::{move_body, move_forces, place_body, shifted, shifted_force};
use nalgebra::{DMatrix, Vector6};
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::products::mul3;
use urdyn_spatial::{BodyCoriolis, Force, Motion, Real, Transform, dot6};

/// `(∂τ/∂q, ∂τ/∂q̇)` of `τ = ID(q, q̇, q̈)` (each nv × nv, row = torque, column = coordinate),
/// written to and returned as `data.dtau_dq()`, `data.dtau_dqd()`.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // τ = m L² q̈ − m g L cos q: ∂τ/∂q = m g L sin q.
/// let (dq, _) = urdyn_algorithms::rnea_derivatives(&model, &mut data, &[0.5], &[0.0], &[0.0]).unwrap();
/// assert!((dq[(0, 0)] - 2.0 * 9.81 * 0.5f64.sin()).abs() < 1e-12);
/// ```
pub fn rnea_derivatives<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
) -> Result<(&'d DMatrix<S>, &'d DMatrix<S>), InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    require_derivatives(data)?;
    crate::tree::on_tree(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        derivatives_forward(model, data, q, qd, qdd)
    });
    derivatives_backward(model, data, true);
    Ok((&data.dtau_dq, &data.dtau_dv))
}

/// [`rnea_derivatives`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn rnea_derivatives_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
) -> Result<(&'d DMatrix<S>, &'d DMatrix<S>), InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    require_derivatives(data)?;
    crate::tree::on_tree_inlined!(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        derivatives_forward_inline(model, data, q, qd, qdd)
    });
    derivatives_backward_inline(model, data, true);
    Ok((&data.dtau_dq, &data.dtau_dv))
}

/// `∂g/∂q` of the generalized gravity `g(q)` (nv × nv), written to and returned as
/// `data.dg_dq()` — the static-torque derivative (RNEA derivatives at q̇ = q̈ = 0).
pub fn gravity_derivatives<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DMatrix<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    require_derivatives(data)?;
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        derivatives_forward(model, data, q, &[], &[])
    });
    derivatives_backward(model, data, false);
    Ok(&data.dg_dq)
}

crate::inlining::with_inlined_twin! {
    /// The forward pass on tree coordinates (empty `qd`/`qdd` mean zero).
    pub(crate) fn derivatives_forward / derivatives_forward_inline<S: Real>(
        model: &Model<S>,
        data: &mut Data<S>,
        q: &[S],
        qd: &[S],
        qdd: &[S],
    ) {
        data.world_x_body[0] = Transform::identity();
        data.v[0] = Motion::zero();
        let minus_g = Motion::new(-model.gravity(), nalgebra::Vector3::zeros());
        data.a[0] = minus_g;
        data.deriv.ov[0] = Motion::zero();
        data.deriv.oa[0] = minus_g;
        let joints = model.joints();
        for i in 1..model.nbodies() {
            let (x, oxi) = place_body(model, data, i, q);
            let p = model.parents()[i];
            // World axes about the body's own origin; `d` from the local placement (see
            // `place_body_with_offset`), not from a difference of world positions.
            let d = mul3(&data.world_x_body[p].rotation, &x.translation);
            let or = oxi.rotation; // world axes, at the body's origin: a pure change of axes
            let rotate = |m: &Motion<S>| Motion::new(mul3(&or, &m.linear), mul3(&or, &m.angular));
            data.deriv.offsets[i] = d;
            let joint = &joints[i];
            let kind = joint.kind();
            let (v, vj) = if qd.is_empty() {
                data.v[i] = Motion::zero();
                (Motion::zero(), Motion::zero())
            } else {
                move_body(model, data, i, &x, qd)
            };
            let mut a = x.inv_act_motion(&data.a[p]) + v.cross(&vj);
            if !qdd.is_empty() {
                a += kind.motion(joint.v_of(qdd));
            }
            if kind.has_bias() && !qd.is_empty() {
                a += kind.bias(joint.q_of(q), joint.v_of(qd));
            }
            data.a[i] = a;
            let ws = &mut data.deriv;
            let (ov, oa) = (rotate(&v), rotate(&a));
            // The parent's velocity and acceleration about this body's origin.
            let (ov_p, oa_p) = (shifted(&ws.ov[p], &d), shifted(&ws.oa[p], &d));
            ws.ov[i] = ov;
            ws.oa[i] = oa;
            let oy = model.inertias()[i].rotated(&or);
            let oh = oy.apply(&ov);
            ws.of[i] = oy.apply(&oa) + ov.cross_force(&oh);
            ws.oy[i] = oy;
            ws.doy[i] = BodyCoriolis::new(&oy, &ov).scaled(S::from_f64(2.0));
            for k in 0..joint.nv() {
                let c = joint.idx_v_tree() + k;
                let s = kind.column_rotated(k, &or);
                let dj = ov.cross(&s);
                let dvdq = ov_p.cross(&s);
                let dadq = oa_p.cross(&s) + ov_p.cross(&dvdq);
                set(&mut ws.j, c, &s.to_vector());
                set(&mut ws.dvdq, c, &dvdq.to_vector());
                set(&mut ws.dadq, c, &dadq.to_vector());
                set(&mut ws.dadv, c, &(dj + dvdq).to_vector());
            }
        }
    }
}

#[cfg_attr(not(debug_assertions), inline(always))]
fn set<S: Real>(m: &mut nalgebra::Matrix6xX<S>, c: usize, v: &Vector6<S>) {
    m.as_mut_slice()[6 * c..6 * c + 6].copy_from_slice(v.as_slice());
}

#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn col<S: Real>(m: &nalgebra::Matrix6xX<S>, c: usize) -> Vector6<S> {
    Vector6::from_column_slice(&m.as_slice()[6 * c..6 * c + 6])
}

crate::inlining::with_inlined_twin! {
    /// The backward pass into `dtau_dq`, `dtau_dv` (`with_velocity`) or `dg_dq` (not), then the
    /// mimic reduction.
    pub(crate) fn derivatives_backward / derivatives_backward_inline<S: Real>(
        model: &Model<S>,
        data: &mut Data<S>,
        with_velocity: bool,
    ) {
        let mimic = !model.mimic().is_identity();
        let Data {
            deriv,
            dtau_dq,
            dtau_dv,
            dg_dq,
            tree_out,
            ..
        } = data;
        let (dq, dv): (&mut DMatrix<S>, &mut DMatrix<S>) = match (mimic, with_velocity) {
            (false, true) => (dtau_dq, dtau_dv),
            (false, false) => (dg_dq, &mut tree_out.dv),
            (true, _) => (&mut tree_out.dq, &mut tree_out.dv),
        };
        let n = model.nv_tree();
        let joints = model.joints();
        let dqs = dq.as_mut_slice();
        let dvs = dv.as_mut_slice();
        for i in (1..model.nbodies()).rev() {
            let ji = &joints[i];
            let c0 = ji.idx_v_tree();
            let nvi = ji.nv();
            let end = c0 + model.nv_subtree()[i];
            let (oy, doy, of) = (deriv.oy[i], deriv.doy[i], deriv.of[i]);
            let p = model.parents()[i];
            for k in 0..nvi {
                let c = c0 + k;
                let s = col(&deriv.j, c);
                set(
                    &mut deriv.dfda,
                    c,
                    &oy.apply(&Motion::from_vector(&s)).to_vector(),
                );
                let dadq = col(&deriv.dadq, c);
                let mut dfdq = oy.apply(&Motion::from_vector(&dadq));
                if p != 0 {
                    dfdq += doy.apply(&Motion::from_vector(&col(&deriv.dvdq, c)));
                }
                set(&mut deriv.dfdq, c, &dfdq.to_vector());
                let sm = Motion::from_vector(&s);
                set(&mut deriv.dytj, c, &doy.apply_transpose(&sm).to_vector());
                if with_velocity {
                    let dfdv =
                        doy.apply(&sm) + oy.apply(&Motion::from_vector(&col(&deriv.dadv, c)));
                    set(&mut deriv.dfdv, c, &dfdv.to_vector());
                }
            }
            // Rows below i, columns of joint i.
            for k in 0..nvi {
                let c = c0 + k;
                let (dadq, dvdq) = (col(&deriv.dadq, c), col(&deriv.dvdq, c));
                let (dadv, s) = (col(&deriv.dadv, c), col(&deriv.j, c));
                for r in c0 + nvi..end {
                    let (fa, yt) = (col(&deriv.dfda, r), col(&deriv.dytj, r));
                    dqs[c * n + r] = dot6(fa.as_slice(), dadq.as_slice())
                        + dot6(yt.as_slice(), dvdq.as_slice());
                    if with_velocity {
                        dvs[c * n + r] = dot6(fa.as_slice(), dadv.as_slice())
                            + dot6(yt.as_slice(), s.as_slice());
                    }
                }
            }
            // Rows of joint i, columns of its subtree.
            for k in 0..nvi {
                let r = c0 + k;
                let s = col(&deriv.j, r);
                for c in c0..end {
                    dqs[c * n + r] = dot6(s.as_slice(), &deriv.dfdq.as_slice()[6 * c..]);
                    if with_velocity {
                        dvs[c * n + r] = dot6(s.as_slice(), &deriv.dfdv.as_slice()[6 * c..]);
                    }
                }
            }
            for k in 0..nvi {
                let c = c0 + k;
                let sm = Motion::from_vector(&col(&deriv.j, c));
                let add = Force::from_vector(&col(&deriv.dfdq, c)) + sm.cross_force(&of);
                set(&mut deriv.dfdq, c, &add.to_vector());
            }
            if p != 0 {
                // The subtree's force columns, inertia, its rate and the net force, to the parent's
                // origin.
                let d = deriv.offsets[i];
                for c in c0..end {
                    for m in [&mut deriv.dfda, &mut deriv.dytj, &mut deriv.dfdq] {
                        move_forces(&mut m.as_mut_slice()[6 * c..6 * c + 6], &d);
                    }
                    if with_velocity {
                        move_forces(&mut deriv.dfdv.as_mut_slice()[6 * c..6 * c + 6], &d);
                    }
                }
                deriv.oy[p] += oy.translated(&d);
                deriv.doy[p] += doy.translated(&d);
                deriv.of[p] += shifted_force(&of, &d);
            }
        }
        if mimic {
            let map = model.mimic();
            if with_velocity {
                map.reduce_matrix(tree_out.dq.as_slice(), dtau_dq.as_mut_slice());
                map.reduce_matrix(tree_out.dv.as_slice(), dtau_dv.as_mut_slice());
            } else {
                map.reduce_matrix(tree_out.dq.as_slice(), dg_dq.as_mut_slice());
            }
        }
    }
}
