//! Geometric Jacobians: `ν_f = J(q) q̇` maps joint velocities to the spatial velocity of a frame.
//!
//! Rows are `[v; ω]` (linear first, m/s per unit q̇, then angular rad/s per unit q̇); columns
//! follow the model's velocity coordinates. The three conventions differ only in where the
//! linear part is measured and in which axes both parts are written:
//!
//! | [`JacobianConvention`] | point whose velocity `v` is | axes |
//! |---|---|---|
//! | `World` | the point of the body at the world origin | world |
//! | `Local` | the frame origin | the frame's own |
//! | `WorldAligned` | the frame origin | world |

use crate::Data;
use crate::kinematics::{frame_placements_core, place_body_in_world, world_placement};
use crate::plane::MotionPlane;
use nalgebra::{Matrix3xX, Matrix6xX};
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Motion, Real, Transform};

/// The frame in which a Jacobian is expressed (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JacobianConvention {
    /// Spatial velocity at the world origin, world axes (Pinocchio `WORLD`).
    World,
    /// Velocity of the frame origin and angular velocity, in the frame's axes (`LOCAL`).
    Local,
    /// Velocity of the frame origin and angular velocity, in world axes
    /// (`LOCAL_WORLD_ALIGNED`).
    WorldAligned,
}

impl JacobianConvention {
    /// Re-expresses a world-convention column (spatial velocity at the world origin, world
    /// axes) for the frame placed at `world_x_frame`, in this convention.
    #[inline]
    pub fn express<S: Real>(
        &self,
        world_column: &Motion<S>,
        world_x_frame: &Transform<S>,
    ) -> Motion<S> {
        match self {
            JacobianConvention::World => *world_column,
            JacobianConvention::Local => world_x_frame.inv_act_motion(world_column),
            JacobianConvention::WorldAligned => Motion::new(
                world_column.linear + world_column.angular.cross(&world_x_frame.translation),
                world_column.angular,
            ),
        }
    }
}

/// Writes `m` (as `[v; ω]`) to column `col` of a zeroed 6-row Jacobian (added to the zeros,
/// so that an exact zero is always `+0`).
#[cfg_attr(not(debug_assertions), inline(always))]
fn set_column<S: Real>(j: &mut Matrix6xX<S>, col: usize, m: &Motion<S>) {
    let c = &mut j.as_mut_slice()[6 * col..6 * col + 6];
    c[0] += m.linear.x;
    c[1] += m.linear.y;
    c[2] += m.linear.z;
    c[3] += m.angular.x;
    c[4] += m.angular.y;
    c[5] += m.angular.z;
}

/// The Jacobian a tree-coordinate pass writes into: `data.jacobian()` itself, or for mimic
/// models the tree Jacobian reduced afterwards by [`finish_jacobian`].
#[cfg_attr(not(debug_assertions), inline(always))]
fn tree_jacobian<'a, S: Real>(
    model: &Model<S>,
    jacobian: &'a mut Matrix6xX<S>,
    tree: &'a mut Matrix6xX<S>,
) -> &'a mut Matrix6xX<S> {
    let out = if model.mimic().is_identity() {
        jacobian
    } else {
        tree
    };
    out.as_mut_slice().fill(S::zero());
    out
}

/// `J = J_tree G` for mimic models.
#[cfg_attr(not(debug_assertions), inline(always))]
fn finish_jacobian<S: Real>(model: &Model<S>, data: &mut Data<S>) {
    if !model.mimic().is_identity() {
        model.mimic().reduce_columns(
            6,
            data.tree_out.jacobian.as_slice(),
            data.jacobian.as_mut_slice(),
        );
        data.jacobian_support_body = None;
    }
}

/// Fills `data.joint_axes_world` (the world-frame motion subspace of every tree joint, i.e.
/// the world-convention Jacobian columns before mimic reduction), together with the world
/// placements of all bodies and frames (`data.world_x_body`, `data.world_x_frame`), for
/// configuration `q`.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// use urdyn_algorithms::{compute_joint_jacobians, frame_jacobian_from_joint_jacobians, JacobianConvention};
/// compute_joint_jacobians(&model, &mut data, &[0.0]).unwrap();
/// let f = model.frame_id("b").unwrap();
/// let j = frame_jacobian_from_joint_jacobians(&model, &mut data, f, JacobianConvention::Local).unwrap();
/// assert_eq!(j[(4, 0)], 1.0); // ω_y
/// ```
pub fn compute_joint_jacobians<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
) -> Result<(), InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        data.world_x_body[0] = Transform::identity();
        for i in 1..model.nbodies() {
            let oxi = place_body_in_world(model, data, i, q);
            let joint = &model.joints()[i];
            let c0 = joint.idx_v_tree();
            joint.kind().columns_in(
                &oxi,
                &mut data.joint_axes_world.as_mut_slice()[6 * c0..6 * (c0 + joint.nv())],
            );
        }
    });
    frame_placements_core(model, data);
    data.joint_jacobians_ready = true;
    Ok(())
}

/// The Jacobian of frame `frame` in `convention`, from the joint Jacobians and frame
/// placements already in `data` (call [`compute_joint_jacobians`] first). Writes and returns
/// `data.jacobian()` (6 × nv). Mimic joints enter through the map `J = J_tree G`.
pub fn frame_jacobian_from_joint_jacobians<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    frame: usize,
    convention: JacobianConvention,
) -> Result<&'d Matrix6xX<S>, InputError> {
    data.check_model(model)?;
    let fr = model
        .frames()
        .get(frame)
        .ok_or(InputError::FrameIndex(frame))?;
    if !data.joint_jacobians_ready {
        return Err(InputError::Data(
            "no joint Jacobians in this Data yet: call compute_joint_jacobians first".into(),
        ));
    }
    let oxf = data.world_x_frame[frame];
    data.jacobian_support_body = None; // every column is cleared and rewritten here
    let Data {
        jacobian,
        tree_out,
        joint_axes_world,
        ..
    } = data;
    let out = tree_jacobian(model, jacobian, &mut tree_out.jacobian);
    let mut b = fr.body;
    while b != 0 {
        let joint = &model.joints()[b];
        for k in 0..joint.nv() {
            let t = joint.idx_v_tree() + k;
            let col = Motion::from_vector(&joint_axes_world.column(t).into_owned());
            set_column(out, t, &convention.express(&col, &oxf));
        }
        b = model.parents()[b];
    }
    finish_jacobian(model, data);
    Ok(&data.jacobian)
}

/// The Jacobian of frame `frame` in `convention` at configuration `q` (length nq), written
/// to and returned as `data.jacobian()`. Places only the bodies that support the frame (their
/// `data.world_x_body`; the other placements in `data` are left as they were) and this
/// frame. To get the Jacobians of many frames at one `q`, call [`compute_joint_jacobians`]
/// once and then [`frame_jacobian_from_joint_jacobians`] per frame.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
/// # <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint></robot>"#;
/// use urdyn_algorithms::{frame_jacobian, JacobianConvention};
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let f = model.frame_id("b").unwrap();
/// let j = frame_jacobian(&model, &mut data, &[0.0], f, JacobianConvention::World).unwrap();
/// // Rotation about z through p = (1, 0, 0): the body point at the world origin moves at
/// // v = ω × (0 − p) = p × ω = (0, −1, 0).
/// assert_eq!(j[(1, 0)], -1.0);
/// assert_eq!(j[(5, 0)], 1.0);
/// ```
pub fn frame_jacobian<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    frame: usize,
    convention: JacobianConvention,
) -> Result<&'d Matrix6xX<S>, InputError> {
    data.check_model(model)?;
    if frame >= model.frames().len() {
        return Err(InputError::FrameIndex(frame));
    }
    model.check_configuration(q)?;
    if model.mimic().is_identity() {
        support_jacobian(model, data, q, frame, convention);
    } else {
        crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
            support_jacobian(model, data, q, frame, convention)
        });
        finish_jacobian(model, data);
    }
    Ok(&data.jacobian)
}

/// [`frame_jacobian`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn frame_jacobian_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    frame: usize,
    convention: JacobianConvention,
) -> Result<&'d Matrix6xX<S>, InputError> {
    data.check_model(model)?;
    if frame >= model.frames().len() {
        return Err(InputError::FrameIndex(frame));
    }
    model.check_configuration(q)?;
    if model.mimic().is_identity() {
        support_jacobian(model, data, q, frame, convention);
    } else {
        crate::tree::on_tree_inlined!(model, data, q, None, None, |data, q, _, _| {
            support_jacobian(model, data, q, frame, convention)
        });
        finish_jacobian(model, data);
    }
    Ok(&data.jacobian)
}

/// [`frame_jacobian`] on tree coordinates, into the tree Jacobian.
#[cfg_attr(not(debug_assertions), inline(always))]
fn support_jacobian<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    frame: usize,
    convention: JacobianConvention,
) {
    let fr = &model.frames()[frame];
    let identity = model.mimic().is_identity();
    // The bodies that support the frame, from the frame's body up: already in
    // `jacobian_support` when the last call was for a frame on the same body.
    let same_path = identity && data.jacobian_support_body == Some(fr.body);
    if !same_path {
        data.body_scratch.clear();
        let mut b = fr.body;
        while b != 0 {
            data.body_scratch.push(b);
            b = model.parents()[b];
        }
    }
    let Data {
        world_x_body,
        world_x_frame,
        jacobian,
        tree_out,
        body_scratch,
        jacobian_support,
        jacobian_support_body,
        ..
    } = data;
    let out = if same_path {
        // Every non-zero column is on this path and is overwritten below.
        jacobian
    } else if identity {
        // `data.jacobian` itself: only the columns of the last call's support path can be
        // non-zero, and the columns of this path are all overwritten below, so only the old
        // path's bodies that are not on this one are cleared (a whole 6 × nv fill was an
        // eighth of a talos Jacobian). Both paths list bodies in decreasing order.
        if jacobian_support_body.is_some() {
            clear_columns_off_path(
                model,
                jacobian.as_mut_slice(),
                jacobian_support,
                body_scratch,
            );
        } else {
            jacobian.as_mut_slice().fill(S::zero());
        }
        // This path becomes the recorded support (a swap: no copy); it is read from there.
        std::mem::swap(jacobian_support, body_scratch);
        *jacobian_support_body = Some(fr.body);
        jacobian
    } else {
        tree_jacobian(model, jacobian, &mut tree_out.jacobian)
    };
    let path: &[usize] = if identity {
        jacobian_support
    } else {
        body_scratch
    };
    // A support path is a chain: each body's parent is the one placed just before it, so the
    // running placement stays in registers instead of a store and reload per body.
    world_x_body[0] = Transform::identity();
    let mut world = Transform::identity();
    for &body in path.iter().rev() {
        let w = world_placement(model, body, model.joints()[body].q_of(q), &world);
        world_x_body[body] = w;
        world = w;
    }
    let oxf = world * fr.placement;
    world_x_frame[frame] = oxf;
    // Then the columns, reading the placements in place (a copy of each 96-byte transform
    // costs more than the column arithmetic; computing the columns inside the placement loop
    // measured slower too).
    let cols = out.as_mut_slice();
    for &b in path.iter() {
        let joint = &model.joints()[b];
        if convention == JacobianConvention::WorldAligned {
            // The world-aligned column is the world one taken about the frame origin: the
            // column of body b placed at ⁰p_b − ⁰p_f (one shift per body instead of a cross
            // product per column).
            let x = &world_x_body[b];
            let shifted = Transform::new(x.rotation, x.translation - oxf.translation);
            if joint.nv() == 1 {
                let col = joint.kind().column_in(0, &shifted);
                write_column(cols, joint.idx_v_tree(), &col);
            } else {
                // All of a multi-DoF joint's columns in one call (a free joint's six without a
                // dispatch each), then `+ 0` so that an exact zero is `+0`.
                let c0 = joint.idx_v_tree();
                let block = &mut cols[6 * c0..6 * (c0 + joint.nv())];
                joint.kind().columns_in(&shifted, block);
                for x in block.iter_mut() {
                    *x += S::zero();
                }
            }
            continue;
        }
        for k in 0..joint.nv() {
            let col = joint.kind().column_in(k, &world_x_body[b]);
            write_column(
                cols,
                joint.idx_v_tree() + k,
                &convention.express(&col, &oxf),
            );
        }
    }
}

/// Zeroes the columns of the bodies of `old` that are not in `new` (both support paths, listed
/// from a body up, so in decreasing order): one merge pass, which stops at the first body the
/// paths share (its ancestors are on both).
#[cfg_attr(not(debug_assertions), inline(always))]
fn clear_columns_off_path<S: Real>(model: &Model<S>, cols: &mut [S], old: &[usize], new: &[usize]) {
    let mut new = new.iter().peekable();
    for &b in old {
        while new.next_if(|&&n| n > b).is_some() {}
        if new.peek() == Some(&&b) {
            break;
        }
        let joint = &model.joints()[b];
        let c0 = joint.idx_v_tree();
        if joint.nv() == 1 {
            // A constant-length fill: six stores, not a call to memset.
            cols[6 * c0..6 * c0 + 6].fill(S::zero());
        } else {
            cols[6 * c0..6 * (c0 + joint.nv())].fill(S::zero());
        }
    }
}

/// Writes `m` as `[v; ω]` to column `col` of a 6-row column-major Jacobian, overwriting it
/// (`+ 0.0` turns a `−0` into `+0`, as adding to a zeroed column would).
#[cfg_attr(not(debug_assertions), inline(always))]
fn write_column<S: Real>(cols: &mut [S], col: usize, m: &Motion<S>) {
    let c = &mut cols[6 * col..6 * col + 6];
    c[0] = m.linear.x + S::zero();
    c[1] = m.linear.y + S::zero();
    c[2] = m.linear.z + S::zero();
    c[3] = m.angular.x + S::zero();
    c[4] = m.angular.y + S::zero();
    c[5] = m.angular.z + S::zero();
}

/// The planar task Jacobian `[ȧ, ḃ, φ̇] = J q̇` of frame `frame` for a planar model moving in
/// `plane` (from [`MotionPlane::of`]), written to and returned as `data.planar_jacobian()`
/// (3 × nv, no allocation): rows are the velocity of the frame origin along the
/// plane axes `e₁`, `e₂` (m/s) and the angular velocity about the plane normal `n` (rad/s),
/// i.e. `e₁ᵀ`, `e₂ᵀ` times the linear rows and `nᵀ` times the angular rows of the
/// world-aligned Jacobian. For an arm in the world xy-plane these are rows vx, vy, wz; for
/// the paper's 3R arm it is its task Jacobian.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"/><link name="tip"/>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
/// # <joint name="t" type="fixed"><parent link="b"/><child link="tip"/><origin xyz="1 0 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let plane = urdyn_algorithms::MotionPlane::of(&model).unwrap(); // the (x, y)-plane
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let tip = model.frame_id("tip").unwrap();
/// let j = urdyn_algorithms::planar_jacobian(&model, &mut data, &plane, &[0.0], tip).unwrap();
/// assert_eq!((j[(0, 0)], j[(1, 0)], j[(2, 0)]), (0.0, 1.0, 1.0)); // [ẋ, ẏ, φ̇] per q̇
/// ```
pub fn planar_jacobian<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    plane: &MotionPlane,
    q: &[S],
    frame: usize,
) -> Result<&'d Matrix3xX<S>, InputError> {
    data.check_model(model)?;
    if frame >= model.frames().len() {
        return Err(InputError::FrameIndex(frame));
    }
    if plane.neutral.len() != model.nbodies() {
        return Err(InputError::NotPlanar(
            "the motion plane was computed for another model".into(),
        ));
    }
    compute_joint_jacobians(model, data, q)?;
    frame_jacobian_from_joint_jacobians(model, data, frame, JacobianConvention::WorldAligned)?;
    let j = &data.jacobian;
    let [e1, e2] = &plane.axes;
    let (e1, e2, n) = (
        urdyn_spatial::cast_vector3::<S>(e1),
        urdyn_spatial::cast_vector3::<S>(e2),
        urdyn_spatial::cast_vector3::<S>(&plane.normal),
    );
    let out = &mut data.planar_jacobian;
    for c in 0..model.nv() {
        out[(0, c)] = e1.x * j[(0, c)] + e1.y * j[(1, c)] + e1.z * j[(2, c)];
        out[(1, c)] = e2.x * j[(0, c)] + e2.y * j[(1, c)] + e2.z * j[(2, c)];
        out[(2, c)] = n.x * j[(3, c)] + n.y * j[(4, c)] + n.z * j[(5, c)];
    }
    Ok(&data.planar_jacobian)
}
