//! Velocity and acceleration of any frame, and the time variation `J̇` of its Jacobian.
//!
//! In the conventions of [`JacobianConvention`]: `World` (the body point at the world origin,
//! world axes), `Local` (the frame origin, frame axes), `WorldAligned` (the frame origin, world
//! axes). The spatial acceleration is the derivative of the spatial velocity in that
//! convention's sense (`a = ᶠX_b a_b` for `Local`); the classical acceleration of the frame
//! origin is `a + [ω × v; 0]` (`Local`, `WorldAligned`). Gravity does not enter.

use crate::Data;
use crate::jacobian::JacobianConvention;
use crate::kinematics::place_body;
use nalgebra::Matrix6xX;
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Motion, Real, Transform};

/// Forward pass on tree coordinates: placements (`world_x_body`), body velocities and
/// gravity-free accelerations (empty `qdd`: zero; into `data.frame_motion`) of the bodies
/// supporting `body`, root first.
fn support_motion<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    body: usize,
) {
    data.body_scratch.clear();
    let mut b = body;
    while b != 0 {
        data.body_scratch.push(b);
        b = model.parents()[b];
    }
    data.world_x_body[0] = Transform::identity();
    data.frame_motion.v[0] = Motion::zero();
    data.frame_motion.a[0] = Motion::zero();
    for n in (0..data.body_scratch.len()).rev() {
        let i = data.body_scratch[n];
        let (x, _) = place_body(model, data, i, q);
        let joint = &model.joints()[i];
        let p = model.parents()[i];
        let vj = joint.kind().motion(joint.v_of(qd));
        let motion = &mut data.frame_motion;
        let v = x.inv_act_motion(&motion.v[p]) + vj;
        let mut a = x.inv_act_motion(&motion.a[p]) + v.cross(&vj);
        if !qdd.is_empty() {
            a += joint.kind().motion(joint.v_of(qdd));
        }
        if joint.kind().has_bias() {
            a += joint.kind().bias(joint.q_of(q), joint.v_of(qd));
        }
        motion.v[i] = v;
        motion.a[i] = a;
    }
}

/// A body-frame motion `m` of body `b` expressed for frame `frame` in `convention`.
fn express<S: Real>(
    model: &Model<S>,
    data: &Data<S>,
    frame: usize,
    m: &Motion<S>,
    convention: JacobianConvention,
) -> Motion<S> {
    let fr = &model.frames()[frame];
    let oxb = &data.world_x_body[fr.body];
    let local = fr.placement.inv_act_motion(m);
    match convention {
        JacobianConvention::Local => local,
        JacobianConvention::World => oxb.act_motion(m),
        JacobianConvention::WorldAligned => {
            let r = oxb.rotation * fr.placement.rotation;
            Motion::new(r * local.linear, r * local.angular)
        }
    }
}

fn check_frame<S: Real>(model: &Model<S>, frame: usize) -> Result<(), InputError> {
    if frame >= model.frames().len() {
        return Err(InputError::FrameIndex(frame));
    }
    Ok(())
}

/// The spatial velocity of frame `frame` at `(q, q̇)` in `convention` (`[v; ω]`, m/s and rad/s);
/// equals `J(q) q̇`. Places and moves only the bodies supporting the frame.
pub fn frame_velocity<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    qd: &[S],
    frame: usize,
    convention: JacobianConvention,
) -> Result<Motion<S>, InputError> {
    data.check_model(model)?;
    check_frame(model, frame)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    let body = model.frames()[frame].body;
    crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        support_motion(model, data, q, qd, &[], body)
    });
    Ok(express(
        model,
        data,
        frame,
        &data.frame_motion.v[body],
        convention,
    ))
}

/// The spatial acceleration of frame `frame` at `(q, q̇, q̈)` in `convention` (gravity not
/// included): `J q̈ + J̇ q̇` for `World` and `Local`.
pub fn frame_acceleration<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    frame: usize,
    convention: JacobianConvention,
) -> Result<Motion<S>, InputError> {
    data.check_model(model)?;
    check_frame(model, frame)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    let body = model.frames()[frame].body;
    crate::tree::on_tree(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        support_motion(model, data, q, qd, qdd, body)
    });
    Ok(express(
        model,
        data,
        frame,
        &data.frame_motion.a[body],
        convention,
    ))
}

/// The classical acceleration `a + [ω × v; 0]` from the spatial velocity and acceleration in
/// `convention`: `Local`, `WorldAligned`: the second derivative of the frame origin's position,
/// in frame or world axes; `World`: that of the body point passing through the world origin
/// (Pinocchio's `getFrameClassicalAcceleration` with `WORLD`).
pub fn frame_classical_acceleration<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    frame: usize,
    convention: JacobianConvention,
) -> Result<Motion<S>, InputError> {
    let a = frame_acceleration(model, data, q, qd, qdd, frame, convention)?;
    let body = model.frames()[frame].body;
    let v = express(model, data, frame, &data.frame_motion.v[body], convention);
    Ok(Motion::new(
        a.linear + v.angular.cross(&v.linear),
        a.angular,
    ))
}

/// `J̇(q, q̇)` of frame `frame` in `convention` (6 × nv), written to and returned as
/// `data.jacobian_dot()`: the frame's acceleration is `J q̈ + J̇ q̇` (spatial, `World`/`Local`;
/// classical origin acceleration minus `[ω × v; 0]` for `WorldAligned`).
pub fn frame_jacobian_time_variation<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    frame: usize,
    convention: JacobianConvention,
) -> Result<&'d Matrix6xX<S>, InputError> {
    data.check_model(model)?;
    check_frame(model, frame)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    let body = model.frames()[frame].body;
    crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        support_motion(model, data, q, qd, &[], body);
        jacobian_dot_core(model, data, frame, convention)
    });
    if !model.mimic().is_identity() {
        model.mimic().reduce_columns(
            6,
            data.tree_out.jacobian.as_slice(),
            data.jacobian_dot.as_mut_slice(),
        );
    }
    Ok(&data.jacobian_dot)
}

fn jacobian_dot_core<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    frame: usize,
    convention: JacobianConvention,
) {
    let fr = &model.frames()[frame];
    let oxf = data.world_x_body[fr.body] * fr.placement;
    let ov_frame_body = data.world_x_body[fr.body].act_motion(&data.frame_motion.v[fr.body]);
    // Velocity of the frame origin, world axes.
    let p = oxf.translation;
    let pdot = ov_frame_body.linear + ov_frame_body.angular.cross(&p);
    let identity = model.mimic().is_identity();
    let Data {
        jacobian_dot,
        tree_out,
        world_x_body,
        frame_motion,
        body_scratch,
        ..
    } = data;
    let v = &frame_motion.v;
    let out = if identity {
        jacobian_dot
    } else {
        &mut tree_out.jacobian
    };
    out.as_mut_slice().fill(S::zero());
    for &b in body_scratch.iter() {
        let joint = &model.joints()[b];
        let ov = world_x_body[b].act_motion(&v[b]);
        for k in 0..joint.nv() {
            let s = joint.kind().column_in(k, &world_x_body[b]);
            let sd = ov.cross(&s);
            let col = match convention {
                JacobianConvention::World => sd,
                JacobianConvention::WorldAligned => Motion::new(
                    sd.linear + sd.angular.cross(&p) + s.angular.cross(&pdot),
                    sd.angular,
                ),
                JacobianConvention::Local => oxf.inv_act_motion(&(sd - ov_frame_body.cross(&s))),
            };
            out.set_column(joint.idx_v_tree() + k, &col.to_vector());
        }
    }
}
