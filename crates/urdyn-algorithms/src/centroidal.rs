//! Centroidal momentum: the centroidal momentum matrix `A_g(q)` (6 × nv) and the centroidal
//! momentum `h_g = A_g q̇` (Orin & Goswami; Pinocchio's `ccrba`).
//!
//! Rows `[linear; angular]`, world axes, angular momentum about the centre of mass `c`.
//! Column `k` of joint `i` is the momentum of `i`'s subtree moving along `S_k` alone:
//! `[f; n_c] = Iᶜᵢ S_k` taken about `c` (`n_c = n_O + f × (c − O)`). Its linear rows are
//! `m J_c`. Mimic joints: `A_g = A_g,tree G`.

use crate::Data;
use crate::crba::crba_forward;
use nalgebra::{Matrix6xX, Vector3, Vector6};
use urdyn_model::{InputError, Model};
use urdyn_spatial::{Motion, Real, SpatialInertia};

/// `(A_g, h_g)` at `(q, q̇)`, written to and returned as `data.centroidal_matrix()` and
/// `data.centroidal_momentum()` (`[p; L_c]`: kg·m/s, kg·m²/s); also writes `data.com()`.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let (ag, hg) = urdyn_algorithms::ccrba(&model, &mut data, &[0.0], &[3.0]).unwrap();
/// assert_eq!(ag[(1, 0)], 2.0); // p = m J_c q̇: 2 kg moving along +y
/// assert_eq!(hg[5], 0.0); // a point mass has no angular momentum about itself
/// ```
pub fn ccrba<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
) -> Result<(&'d Matrix6xX<S>, &'d Vector6<S>), InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    if model.inertias()[1..].iter().map(|i| i.mass).sum::<S>().re() <= 0.0 {
        return Err(InputError::Massless);
    }
    crate::tree::on_tree(model, data, q, None, None, |data, q, _, _| {
        crba_forward(model, data, q)
    });
    let identity = model.mimic().is_identity();
    let Data {
        crba,
        ag,
        tree_out,
        world_x_body,
        ..
    } = data;
    let out = if identity { ag } else { &mut tree_out.ag };
    // Each body's origin relative to body 1's, summed along the tree from the offsets (the
    // robot's own lever arms; a root other than body 1 by the difference of placements).
    let nb = model.nbodies();
    let origin_rel = &mut crba.positions;
    for i in 1..nb {
        let p = model.parents()[i];
        origin_rel[i] = if p == 0 {
            world_x_body[i].translation - world_x_body[1].translation
        } else {
            origin_rel[p] + crba.offsets[i]
        };
    }
    // Composites about each body's origin, the subtree momenta along each column, and the
    // whole robot's inertia about body 1's origin.
    let mut total = SpatialInertia::zero();
    for i in (1..nb).rev() {
        let joint = &model.joints()[i];
        let ci = crba.composite[i];
        for k in 0..joint.nv() {
            let c = joint.idx_v_tree() + k;
            let s = Motion::from_vector(&crba.axes.fixed_view::<6, 1>(0, c).into_owned());
            out.set_column(c, &ci.apply(&s).to_vector());
        }
        let p = model.parents()[i];
        if p != 0 {
            crba.composite[p] += ci.translated(&crba.offsets[i]);
        } else {
            total += ci.translated(&origin_rel[i]);
        }
    }
    let com = total.first_moment / total.mass; // relative to body 1's origin
    // Angular rows about the centre of mass: n_c = n_i + f × (c − pᵢ).
    for b in 1..nb {
        let joint = &model.joints()[b];
        let lever = com - origin_rel[b];
        for c in joint.idx_v_tree()..joint.idx_v_tree() + joint.nv() {
            let f = Vector3::new(out[(0, c)], out[(1, c)], out[(2, c)]);
            let n = Vector3::new(out[(3, c)], out[(4, c)], out[(5, c)]) + f.cross(&lever);
            out[(3, c)] = n.x;
            out[(4, c)] = n.y;
            out[(5, c)] = n.z;
        }
    }
    data.com = com + world_x_body[1].translation;
    if !identity {
        model
            .mimic()
            .reduce_columns(6, data.tree_out.ag.as_slice(), data.ag.as_mut_slice());
    }
    let mut hg = Vector6::zeros();
    for (c, &x) in qd.iter().enumerate() {
        for r in 0..6 {
            hg[r] += data.ag[(r, c)] * x;
        }
    }
    data.hg = hg;
    Ok((&data.ag, &data.hg))
}
