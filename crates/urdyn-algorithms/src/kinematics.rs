//! Forward kinematics: `ᵖX_i = ᵖX_J · X_J(qᵢ)`, `⁰X_i = ⁰X_λ(i) · ᵖX_i`, `⁰X_f = ⁰X_b · ᵇX_f`.

use crate::Data;
use nalgebra::Vector3;
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Force, Motion, Real, Transform};

/// Places body `i` in its parent and in the world (`parent_x_body[i]`, `world_x_body[i]`)
/// and returns `(ᵖX_i, ⁰X_i)`; the parent must be placed. Callers use the returned values
/// rather than reading them back from `data`: a reload of a transform just stored, at other
/// offsets than it was written, stalls on store-to-load forwarding.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn place_body<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    i: usize,
    q: &[S],
) -> (Transform<S>, Transform<S>) {
    let joint = &model.joints()[i];
    let qi = joint.q_of(q);
    let p = model.parents()[i];
    let (local, world) = if p == 0 {
        // Body 0 is the world: ⁰X_i = ᵖX_i.
        let x = joint.place_in_parent(qi);
        (x, x)
    } else {
        joint.place(qi, &data.world_x_body[p])
    };
    data.parent_x_body[i] = local;
    data.world_x_body[i] = world;
    (local, world)
}

/// `⁰X_i` of body `i` from its joint's own configuration `qi` and its parent's world placement;
/// the children of body 0 (the world) take `ᵖX_i` as it is, without the identity product.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn world_placement<S: Real>(
    model: &Model<S>,
    i: usize,
    qi: &[S],
    world_x_parent: &Transform<S>,
) -> Transform<S> {
    let joint = &model.joints()[i];
    if model.parents()[i] == 0 {
        joint.place_in_world_root(qi)
    } else {
        joint.place_in_world(qi, world_x_parent)
    }
}

/// Places body `i` in the world only (`world_x_body[i]`) and returns `⁰X_i`: what the
/// world-frame algorithms (FK, Jacobians, CRBA) need. The parent must be placed.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn place_body_in_world<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    i: usize,
    q: &[S],
) -> Transform<S> {
    let qi = model.joints()[i].q_of(q);
    let world = world_placement(model, i, qi, &data.world_x_body[model.parents()[i]]);
    data.world_x_body[i] = world;
    world
}

/// Places body `i` in its parent only (`parent_x_body[i]`) and returns `ᵖX_i`: what the
/// body-frame recursions (RNEA, g, ABA) need.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn place_body_in_parent<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    i: usize,
    q: &[S],
) -> Transform<S> {
    let joint = &model.joints()[i];
    let local = joint.place_in_parent(joint.q_of(q));
    data.parent_x_body[i] = local;
    local
}

/// Sets body `i`'s velocity `vᵢ = ⁱX_λ v_λ + Sᵢ q̇ᵢ` (body frame) in `data.v` from its placement
/// `parent_x_body` (`ᵖX_i`) and returns `(vᵢ, Sᵢ q̇ᵢ)`. The parent's velocity must be set.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn move_body<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    i: usize,
    parent_x_body: &Transform<S>,
    qd: &[S],
) -> (Motion<S>, Motion<S>) {
    let joint = &model.joints()[i];
    let vj = joint.kind().motion(joint.v_of(qd));
    let v = parent_x_body.inv_act_motion(&data.v[model.parents()[i]]) + vj;
    data.v[i] = v;
    (v, vj)
}

/// Places body `i` in the world (`world_x_body[i]`) and returns `(⁰X̃_i, dᵢ)`: its placement
/// with world axes at its own origin (rotation `⁰R_i`, zero translation) and the offset `dᵢ = pᵢ − p_λ` of its origin from its parent's, formed as `⁰R_λ ᵖpᵢ` from the
/// joint's own placement rather than as a difference of world positions (which would lose
/// `ε|p|` however far out the robot is). The body-centred recursions (CRBA, centroidal
/// momentum) express each body's quantities with world axes about its own origin and move
/// them between bodies by these offsets only: no number they form depends on where the
/// robot is, and the lever arms they form are the robot's own (a link 1e8 m long costs no
/// digits of the inertia of the body at its end). The parent must be placed.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn place_body_with_offset<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    i: usize,
    q: &[S],
) -> (Transform<S>, Vector3<S>) {
    let joint = &model.joints()[i];
    let qi = joint.q_of(q);
    let p = model.parents()[i];
    // The world's children: ⁰X_i = ᵖX_i, d = ᵖpᵢ (no product with the identity).
    let (world, d) = if p == 0 {
        let x = joint.place_in_world_root(qi);
        (x, x.translation)
    } else {
        joint.place_in_world_with_offset(qi, &data.world_x_body[p])
    };
    data.world_x_body[i] = world;
    let axes_only = Transform {
        rotation: world.rotation,
        translation: Vector3::zeros(),
    };
    (axes_only, d)
}

/// A force-from-motion matrix (`[f; n] = B [v; ω]`) given about a point `B` taken about
/// `A = B − d`: `Xᵀ B X` with `X = [[1, −[d]], [0, 1]]` the motion transform from `A` to `B`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn moved_matrix<S: Real>(
    b: &nalgebra::Matrix6<S>,
    d: &Vector3<S>,
) -> nalgebra::Matrix6<S> {
    // With B = [[A, P], [Q, D]]: Xᵀ B X = [[A, E], [[d]A + Q, D − Q[d] + [d]E]], E = P − A[d];
    // M[d] has rows mᵣ × d, [d]M has columns d × m_c (72 multiplications against 432). Plain
    // arrays and index loops, which inline into the batch kernels (nalgebra's constructors
    // from rows and columns do not).
    let z = S::zero();
    let (a, p, q, dd) = (
        block3(b, 0, 0),
        block3(b, 0, 3),
        block3(b, 3, 0),
        block3(b, 3, 3),
    );
    let ad = times_skew(&a, d);
    let mut e = [[z; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            e[r][c] = p[r][c] - ad[r][c];
        }
    }
    let (da, qd, de) = (skew_times(d, &a), times_skew(&q, d), skew_times(d, &e));
    let mut out = nalgebra::Matrix6::zeros();
    for r in 0..3 {
        for c in 0..3 {
            out[(r, c)] = a[r][c];
            out[(r, 3 + c)] = e[r][c];
            out[(3 + r, c)] = da[r][c] + q[r][c];
            out[(3 + r, 3 + c)] = dd[r][c] - qd[r][c] + de[r][c];
        }
    }
    out
}

/// The 3 × 3 block of `b` at `(r0, c0)` as rows.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn block3<S: Real>(b: &nalgebra::Matrix6<S>, r0: usize, c0: usize) -> [[S; 3]; 3] {
    let mut m = [[S::zero(); 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            m[r][c] = b[(r0 + r, c0 + c)];
        }
    }
    m
}

/// `M[d]`: row r is `mᵣ × d`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn times_skew<S: Real>(m: &[[S; 3]; 3], d: &Vector3<S>) -> [[S; 3]; 3] {
    let mut out = [[S::zero(); 3]; 3];
    for r in 0..3 {
        let u = m[r];
        out[r] = [
            u[1] * d[2] - u[2] * d[1],
            u[2] * d[0] - u[0] * d[2],
            u[0] * d[1] - u[1] * d[0],
        ];
    }
    out
}

/// `[d]M`: column c is `d × m_c`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn skew_times<S: Real>(d: &Vector3<S>, m: &[[S; 3]; 3]) -> [[S; 3]; 3] {
    let mut out = [[S::zero(); 3]; 3];
    for c in 0..3 {
        let u = [m[0][c], m[1][c], m[2][c]];
        out[0][c] = d[1] * u[2] - d[2] * u[1];
        out[1][c] = d[2] * u[0] - d[0] * u[2];
        out[2][c] = d[0] * u[1] - d[1] * u[0];
    }
    out
}

/// Force columns `[f; n]` (6 numbers each, one after another) given about a point `B` taken
/// about `B − d`: `n += d × f`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn move_forces<S: Real>(columns: &mut [S], d: &Vector3<S>) {
    for f in columns.chunks_exact_mut(6) {
        let n = d.cross(&Vector3::new(f[0], f[1], f[2]));
        f[3] += n.x;
        f[4] += n.y;
        f[5] += n.z;
    }
}

/// A spatial motion about a point `A` taken about `A + d` (same axes): `[v + ω × d; ω]`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn shifted<S: Real>(m: &Motion<S>, d: &Vector3<S>) -> Motion<S> {
    use urdyn_spatial::products::{add3, cross};
    Motion::new(add3(&m.linear, &cross(&m.angular, d)), m.angular)
}

/// A spatial force about a point `B` taken about `B − d` (same axes): `[f; n + d × f]` — a
/// body's force at its parent's origin, `d` the body's offset from it ([`move_forces`] on one
/// force).
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn shifted_force<S: Real>(f: &Force<S>, d: &Vector3<S>) -> Force<S> {
    use urdyn_spatial::products::{add3, cross};
    Force::new(f.linear, add3(&f.angular, &cross(d, &f.linear)))
}

/// [`shifted`] on a motion stored as 6 numbers `[v; ω]`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn shifted_motion<S: Real>(m: &[S], d: &Vector3<S>) -> [S; 6] {
    let w = Vector3::new(m[3], m[4], m[5]);
    let l = Vector3::new(m[0], m[1], m[2]) + w.cross(d);
    [l.x, l.y, l.z, m[3], m[4], m[5]]
}

/// Places every body (`data.world_x_body`) and every frame (`data.world_x_frame`) in the world
/// for configuration `q` (length nq). Positions in m, world frame. (`data.parent_x_body` is
/// not written: the body-frame algorithms compute it themselves.)
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
/// # <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// urdyn_algorithms::forward_kinematics(&model, &mut data, &[0.5]).unwrap();
/// let f = model.frame_id("b").unwrap();
/// assert_eq!(data.world_x_frame()[f].translation.x, 1.0);
/// ```
pub fn forward_kinematics<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
) -> Result<(), InputError> {
    body_placements(model, data, q)?;
    frame_placements_core(model, data);
    Ok(())
}

/// Places every body only (`data.world_x_body`), not the frames: the cheaper part of
/// [`forward_kinematics`] for inner loops.
pub fn body_placements<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
) -> Result<(), InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        placements_core(model, data, q)
    });
    Ok(())
}

/// [`body_placements`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn body_placements_inline<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
) -> Result<(), InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    crate::tree::on_tree_inlined!(model, data, q, None, None, |data, q, _, _| {
        placements_core(model, data, q)
    });
    Ok(())
}

/// [`body_placements`] on tree coordinates.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn placements_core<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S]) {
    data.world_x_body[0] = Transform::identity();
    // Along a chain (parent = previous body) the parent's placement is taken from registers
    // rather than reloaded from the store just made.
    let mut prev = Transform::identity();
    for i in 1..model.nbodies() {
        let p = model.parents()[i];
        let qi = model.joints()[i].q_of(q);
        // By value: a reference would pin `prev` to memory (store, then reload).
        let world_x_parent = if p + 1 == i {
            prev
        } else {
            data.world_x_body[p]
        };
        let world = world_placement(model, i, qi, &world_x_parent);
        data.world_x_body[i] = world;
        prev = world;
    }
}

/// `⁰X_f = ⁰X_b · ᵇX_f` for every frame, from the body placements already in `data`.
pub fn update_frame_placements<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
) -> Result<(), InputError> {
    data.check_model(model)?;
    frame_placements_core(model, data);
    Ok(())
}

#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn frame_placements_core<S: Real>(model: &Model<S>, data: &mut Data<S>) {
    for (f, frame) in model.frames().iter().enumerate() {
        data.world_x_frame[f] = data.world_x_body[frame.body] * frame.placement;
    }
}

/// Placement of frame `frame` in the world from the body placements already in `data`.
pub fn frame_placement<S: Real>(
    model: &Model<S>,
    data: &Data<S>,
    frame: usize,
) -> Result<Transform<S>, InputError> {
    data.check_model(model)?;
    let fr = model
        .frames()
        .get(frame)
        .ok_or(InputError::FrameIndex(frame))?;
    Ok(data.world_x_body[fr.body] * fr.placement)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The block form of `Xᵀ B X` equals the product of the 6 × 6 matrices.
    #[test]
    fn moved_matrix_is_the_transformed_product() {
        let b =
            nalgebra::Matrix6::from_fn(|r, c| ((r * 7 + c * 3) % 11) as f64 - 4.5 + 0.1 * r as f64);
        let d = Vector3::new(0.3, -1.7, 2.2);
        let mut x = nalgebra::Matrix6::identity();
        x.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&-urdyn_spatial::skew(&d));
        let want = x.transpose() * b * x;
        let got = moved_matrix(&b, &d);
        assert!((got - want).abs().max() < 1e-12, "{got} vs {want}");
    }
}
