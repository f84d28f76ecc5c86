//! Composite-rigid-body algorithm: the joint-space mass matrix `M(q)`.
//!
//! With world axes, each body's quantities about its own origin `pᵢ` (translation-invariant:
//! nothing depends on where the robot is, and no lever arm longer than the robot's own
//! appears): `Iᶜᵢ = Iᵢ + Σ_{children c} T(d_c) Iᶜ_c` (`T(d)` the parallel-axis shift by the
//! offset `d_c = p_c − pᵢ`), and for every joint `i` and every joint `j` on the path from `i`
//! to the root (`j = i` included), `M_ji = Sⱼᵀ Fᵢ` with `Fᵢ = Iᶜᵢ Sᵢ` moved to `j`'s body
//! origin (`n += d × f` across each offset). Only those blocks are visited (the others are structurally zero, and stay zero:
//! the matrix is private to `Data`); the lower triangle is mirrored so the result is the full
//! symmetric matrix. One backward pass on tree coordinates; mimic joints enter through the
//! map `M = Gᵀ M_tree G` (`crate::tree`). Units: kg·m² (revolute–revolute), kg·m, kg.

use crate::Data;
use crate::kinematics::place_body_with_offset;
use nalgebra::{DMatrix, Vector3};
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Motion, Real, Transform, dot6};

/// The full symmetric mass matrix `M(q)` (nv × nv), written to and returned as
/// `data.mass_matrix()`. Also fills the world body placements (`data.world_x_body()`).
/// Internally each body's composite inertia and motion subspace are formed with world axes
/// about its own origin, and moved between bodies by their offsets only: M is exact however
/// far the robot is from the world origin and however long its links are.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let m = urdyn_algorithms::mass_matrix(&model, &mut data, &[0.3]).unwrap();
/// assert!((m[(0, 0)] - 2.0).abs() < 1e-12); // m L²
/// ```
pub fn mass_matrix<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DMatrix<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    require_dense(data)?;
    crba(model, data, q);
    Ok(&data.mass_matrix)
}

/// [`mass_matrix`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn mass_matrix_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
) -> Result<&'d DMatrix<S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    require_dense(data)?;
    crba(model, data, q);
    Ok(&data.mass_matrix)
}

/// Fails unless `data` holds the dense `nv × nv` matrices (see `Data::kinematic`).
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn require_dense<S: Real>(data: &Data<S>) -> Result<(), InputError> {
    if data.has_dense() {
        Ok(())
    } else {
        Err(InputError::Data(format!(
            "this Data has no nv × nv matrices (made by Data::kinematic, nv = {}); use Data::new",
            data.tau.len()
        )))
    }
}

/// Fails unless `data` holds the derivative matrices and M⁻¹ (see `Data::new`).
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn require_derivatives<S: Real>(data: &Data<S>) -> Result<(), InputError> {
    require_dense(data)?;
    if data.has_derivatives() {
        Ok(())
    } else {
        Err(InputError::Data(
            "this Data has no derivative matrices (made by Data::dynamics); use Data::new".into(),
        ))
    }
}

/// CRBA on the model's coordinates (inputs checked).
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn crba<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S]) {
    crate::tree::on_tree_inlined!(model, data, q, None, None, |data, q, _, _| {
        crba_forward(model, data, q)
    });
    let Data {
        mass_matrix,
        tree_out,
        crba,
        ..
    } = data;
    if model.mimic().is_identity() {
        crba_backward(model, crba, mass_matrix.as_mut_slice());
    } else {
        crba_backward(model, crba, tree_out.mass_matrix.as_mut_slice());
        model
            .mimic()
            .reduce_matrix(tree_out.mass_matrix.as_slice(), mass_matrix.as_mut_slice());
    }
}

/// Forward pass on tree coordinates: world placements, and each body's subspace, inertia
/// (world axes, about its origin) and offset from its parent.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn crba_forward<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S]) {
    data.world_x_body[0] = Transform::identity();
    let joints = model.joints();
    for i in 1..model.nbodies() {
        let (axes_only, d) = place_body_with_offset(model, data, i, q);
        let joint = &joints[i];
        let c0 = joint.idx_v_tree();
        joint.kind().columns_rotated(
            &axes_only.rotation,
            &mut data.crba.axes.as_mut_slice()[6 * c0..6 * (c0 + joint.nv())],
        );
        data.crba.composite[i] = model.inertias()[i].rotated(&axes_only.rotation);
        data.crba.offsets[i] = d;
    }
}

/// The backward pass into the column-major `nv_tree × nv_tree` matrix `ms`: every entry on a
/// support path is assigned exactly once. Row block `i` is `Sᵢᵀ [F_j]` over the joints `j`
/// of `i`'s subtree, whose columns are contiguous (depth-first order): `F_j = Iᶜ_j S_j` is
/// kept per column and moved, with the whole subtree's, to the parent's origin once body `i`
/// is done, so each row is a run of 6-vector dot products over consecutive memory (Pinocchio's
/// row-wise scheme) rather than a walk up the support path.
#[cfg_attr(not(debug_assertions), inline(always))]
fn crba_backward<S: Real>(model: &Model<S>, ws: &mut crate::data::CrbaWorkspace<S>, ms: &mut [S]) {
    let nv = model.nv_tree();
    let crate::data::CrbaWorkspace {
        composite,
        axes,
        axis_forces,
        offsets,
        ..
    } = ws;
    let s_all = axes.as_slice(); // column c of S at 6c .. 6c + 6
    let f_all = axis_forces.as_mut_slice();
    let joints = model.joints();
    for i in (1..model.nbodies()).rev() {
        let ji = &joints[i];
        let c0 = ji.idx_v_tree();
        let end = c0 + model.nv_subtree()[i];
        for col in c0..c0 + ji.nv() {
            let s = &s_all[6 * col..6 * col + 6];
            let (v, w) = (
                Vector3::new(s[0], s[1], s[2]),
                Vector3::new(s[3], s[4], s[5]),
            );
            let ic = &composite[i];
            let f = match zero_half(s) {
                Some(3) => ic.apply_angular(&w),
                Some(_) => ic.apply_linear(&v),
                None => ic.apply(&Motion::new(v, w)),
            };
            f_all[6 * col..6 * col + 6].copy_from_slice(&[
                f.linear.x,
                f.linear.y,
                f.linear.z,
                f.angular.x,
                f.angular.y,
                f.angular.z,
            ]);
        }
        for row in c0..c0 + ji.nv() {
            let s = &s_all[6 * row..6 * row + 6];
            // A half of S that is exactly zero (a prismatic axis; a revolute or free-flyer
            // column, since the axes are taken at the body's own origin) contributes nothing:
            // 3-term dot products.
            let half = zero_half(s);
            match half {
                Some(o) => {
                    let s = &s[o..o + 3];
                    for j in row..end {
                        let f = &f_all[6 * j + o..6 * j + o + 3];
                        let val = s[0] * f[0] + s[1] * f[1] + s[2] * f[2];
                        ms[j * nv + row] = val;
                        ms[row * nv + j] = val;
                    }
                }
                None => {
                    for j in row..end {
                        let val = dot6(s, &f_all[6 * j..6 * j + 6]);
                        ms[j * nv + row] = val;
                        ms[row * nv + j] = val;
                    }
                }
            }
        }
        let p = model.parents()[i];
        if p != 0 {
            // The subtree's forces and composite inertia, to the parent's origin.
            let d = offsets[i];
            crate::kinematics::move_forces(&mut f_all[6 * c0..6 * end], &d);
            let ci = composite[i].translated(&d);
            composite[p] += ci;
        }
    }
}

/// `Some(0)` when the angular half of the 6-column `s` is exactly zero, `Some(3)` when the
/// linear half is, else `None`. "Exactly zero" is the whole number (`==` on every part of a
/// derivative type): a zero value with a non-zero derivative is not skipped.
#[cfg_attr(not(debug_assertions), inline(always))]
fn zero_half<S: Real>(s: &[S]) -> Option<usize> {
    let zero = |h: &[S]| h.iter().all(|x| *x == S::zero());
    if zero(&s[3..6]) {
        Some(0)
    } else if zero(&s[0..3]) {
        Some(3)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use urdyn_spatial::Dual;

    /// A half whose value is zero but whose derivative is not must be kept.
    #[test]
    fn a_zero_value_with_a_derivative_is_not_a_zero_half() {
        type D = Dual<f64, 1>;
        let z = D::constant(0.0);
        let mut s = [
            D::constant(1.0),
            D::constant(2.0),
            D::constant(3.0),
            z,
            z,
            z,
        ];
        assert_eq!(super::zero_half(&s), Some(0));
        s[4] = D::new(0.0, [1.0]);
        assert_eq!(super::zero_half(&s), None);
        assert_eq!(super::zero_half(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]), Some(3));
    }
}
