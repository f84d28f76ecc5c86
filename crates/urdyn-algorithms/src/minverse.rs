//! The inverse of the joint-space mass matrix, `M⁻¹(q)`, without forming or factoring `M`:
//! Carpentier's O(n²) three-pass algorithm on the articulated-body recursion (Pinocchio's
//! `computeMinverse`), in a frame with world axes and the origin at body 1.
//!
//! Pass 1 places the bodies and writes each joint's `Sᵢ` and `Iᴬᵢ = Iᵢ`. Pass 2 (leaves to
//! root): `Uᵢ = IᴬᵢSᵢ`, `Dᵢ = SᵢᵀUᵢ`, `M⁻¹ᵢᵢ = Dᵢ⁻¹`, `M⁻¹ᵢ,sub = −Dᵢ⁻¹Sᵢᵀ F_sub` over the
//! columns of i's descendants, `F_subtree(i) += Uᵢ M⁻¹ᵢ,subtree(i)`, `Iᴬ_λ += Iᴬᵢ − UᵢDᵢ⁻¹Uᵢᵀ`.
//! Pass 3 (root to leaves): `M⁻¹ᵢ,≥ᵢ −= Dᵢ⁻¹Uᵢᵀ F_λ,≥ᵢ`, `Fᵢ,≥ᵢ = Sᵢ M⁻¹ᵢ,≥ᵢ + F_λ,≥ᵢ`. The
//! upper triangle is mirrored into the full symmetric matrix. Each `Dᵢ` is factored with the
//! pivot rule of `PIVOT_TOLERANCE`.
//!
//! Models with mimic joints (a constraint the recursion cannot absorb) get `M⁻¹` from the
//! Cholesky factor of the CRBA mass matrix instead.

use crate::Data;
use crate::crba::{crba, require_dense};
use crate::kinematics::{centre_on_base, place_body_in_world, restore_world_origin};
use faer::dyn_stack::MemStack;
use nalgebra::{DMatrix, Matrix6};
use urdyn_model::joint::{cholesky_tested, pivot_scale, regular, spd_inverse_from_factor};
use urdyn_model::{DynamicsError, InputError, JointModel, Model};
use urdyn_spatial::Transform;

/// `M⁻¹(q)` (nv × nv, full and symmetric), written to and returned as `data.minv()`.
/// Fails with [`DynamicsError::Singular`] when a joint sees no inertia.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// let minv = urdyn_algorithms::mass_matrix_inverse(&model, &mut data, &[0.3]).unwrap();
/// assert!((minv[(0, 0)] - 0.5).abs() < 1e-15); // 1 / (m L²)
/// ```
pub fn mass_matrix_inverse<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
) -> Result<&'d DMatrix<f64>, DynamicsError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    require_dense(data)?;
    require_minv(data)?;
    minv_core(model, data, q)?;
    Ok(&data.minv)
}

/// Fails unless `data` has the workspace of M⁻¹ and the derivatives (see
/// [`DERIVATIVES_NV_LIMIT`](crate::DERIVATIVES_NV_LIMIT)).
pub(crate) fn require_minv(data: &Data) -> Result<(), InputError> {
    if data.minv_ws.available {
        Ok(())
    } else {
        Err(InputError::Data(format!(
            "this Data has no workspace for M⁻¹ and the derivatives: Data::new allocates it for nv ≤ {} (this model has nv = {})",
            crate::DERIVATIVES_NV_LIMIT,
            data.tau.len()
        )))
    }
}

/// `M⁻¹` into `data.minv` (inputs checked).
pub(crate) fn minv_core(model: &Model, data: &mut Data, q: &[f64]) -> Result<(), DynamicsError> {
    if !model.mimic().is_identity() {
        return minv_by_cholesky(model, data, q);
    }
    let nv = model.nv();
    let nb = model.nbodies();
    // Pass 1.
    data.world_x_body[0] = Transform::identity();
    let mut origin = nalgebra::Vector3::zeros();
    for i in 1..nb {
        let mut oxi = place_body_in_world(model, data, i, q);
        centre_on_base(model, data, i, &mut oxi, &mut origin);
        let joint = &model.joints()[i];
        for k in 0..joint.nv() {
            let s = joint.kind().column_in(k, &oxi);
            data.minv_ws
                .j
                .set_column(joint.idx_v_tree() + k, &s.to_vector());
        }
        data.minv_ws.ia[i] = model.inertias()[i].transformed(&oxi).matrix();
    }
    restore_world_origin(model, data, &origin);
    // Pass 2.
    let Data {
        minv, minv_ws: ws, ..
    } = data;
    let m = minv.as_mut_slice(); // column-major: (r, c) at c·nv + r
    m.fill(0.0);
    let f0 = &mut ws.f[0];
    f0.as_mut_slice().fill(0.0);
    let joints = model.joints();
    for i in (1..nb).rev() {
        let joint = &joints[i];
        let (c0, n) = (joint.idx_v_tree(), joint.nv());
        let end = c0 + model.nv_subtree()[i];
        let p = model.parents()[i];
        let ia = ws.ia[i];
        let mut u = Matrix6::zeros();
        let mut d = Matrix6::zeros();
        let mut scale = [0.0; 6];
        for k in 0..n {
            let s = ws.j.fixed_view::<6, 1>(0, c0 + k).into_owned();
            let col = ia * s;
            u.set_column(k, &col);
            scale[k] = pivot_scale(&ia, &s);
            for kk in 0..n {
                d[(kk, k)] = ws.j.fixed_view::<6, 1>(0, c0 + kk).dot(&col);
            }
        }
        let l = cholesky_tested(&d, n, &scale).map_err(|(_, pivot)| DynamicsError::Singular {
            joint: joint.name().to_string(),
            pivot,
        })?;
        let dinv = spd_inverse_from_factor(&l, n);
        for a in 0..n {
            for b in 0..n {
                m[(c0 + b) * nv + c0 + a] = dinv[(a, b)];
            }
        }
        let f0s = f0.as_mut_slice();
        if end > c0 + n {
            // M⁻¹ᵢ,children = −(Sᵢ Dᵢ⁻¹)ᵀ F_children.
            for a in 0..n {
                let mut sd = nalgebra::Vector6::zeros();
                for b in 0..n {
                    sd += ws.j.fixed_view::<6, 1>(0, c0 + b) * dinv[(b, a)];
                }
                for c in c0 + n..end {
                    let fc = &f0s[6 * c..6 * c + 6];
                    m[c * nv + c0 + a] = -(0..6).map(|r| sd[r] * fc[r]).sum::<f64>();
                }
            }
            if p != 0 {
                add_u_times_rows(&u, n, m, nv, c0, end, f0s, false);
            }
        } else {
            add_u_times_rows(&u, n, m, nv, c0, end, f0s, true);
        }
        ws.u[i] = u;
        ws.dinv[i] = dinv;
        if p != 0 {
            let udinv = u * dinv;
            let reduced = ia - udinv * u.transpose();
            ws.ia[p] += reduced;
        }
    }
    // Pass 3.
    for i in 1..nb {
        let joint = &joints[i];
        let (c0, n) = (joint.idx_v_tree(), joint.nv());
        let p = model.parents()[i];
        let (head, tail) = ws.f.split_at_mut(i);
        let fi = tail[0].as_mut_slice();
        if p != 0 {
            let fp = head[p].as_slice();
            let udinv = ws.u[i] * ws.dinv[i];
            for c in c0..nv {
                let fc = &fp[6 * c..6 * c + 6];
                for a in 0..n {
                    let s: f64 = (0..6).map(|r| udinv[(r, a)] * fc[r]).sum();
                    m[c * nv + c0 + a] -= s;
                }
            }
        }
        for c in c0..nv {
            for r in 0..6 {
                let mut s = 0.0;
                for a in 0..n {
                    s += ws.j[(r, c0 + a)] * m[c * nv + c0 + a];
                }
                fi[6 * c + r] = if p != 0 {
                    s + head[p].as_slice()[6 * c + r]
                } else {
                    s
                };
            }
        }
    }
    // Mirror the upper triangle.
    for c in 0..nv {
        for r in c + 1..nv {
            m[c * nv + r] = m[r * nv + c];
        }
    }
    Ok(())
}

/// `F[:, c0..end] (+)= U · M⁻¹[c0..c0+n, c0..end]` (`assign` for a leaf).
#[allow(clippy::too_many_arguments)]
#[inline]
fn add_u_times_rows(
    u: &Matrix6<f64>,
    n: usize,
    m: &[f64],
    nv: usize,
    c0: usize,
    end: usize,
    f: &mut [f64],
    assign: bool,
) {
    for c in c0..end {
        for r in 0..6 {
            let s: f64 = (0..n).map(|a| u[(r, a)] * m[c * nv + c0 + a]).sum();
            let x = &mut f[6 * c + r];
            *x = if assign { s } else { *x + s };
        }
    }
}

/// Mimic models: `M⁻¹` from the Cholesky factor of the CRBA `M`.
fn minv_by_cholesky(model: &Model, data: &mut Data, q: &[f64]) -> Result<(), DynamicsError> {
    crba(model, data, q);
    let nv = model.nv();
    let Data {
        mass_matrix,
        cholesky,
        minv,
        ..
    } = data;
    for c in 0..nv {
        for r in 0..nv {
            cholesky.factor[(r, c)] = mass_matrix[(r, c)];
        }
    }
    let res = faer::linalg::cholesky::llt::factor::cholesky_in_place(
        cholesky.factor.as_mut(),
        Default::default(),
        faer::Par::Seq,
        MemStack::new(&mut cholesky.stack),
        Default::default(),
    );
    let singular = |k: usize, pivot: f64| DynamicsError::Singular {
        joint: model
            .coordinate_bodies()
            .iter()
            .map(|&b| &model.joints()[b])
            .find(|j| k >= j.idx_v() && k < j.idx_v() + j.nv())
            .map_or_else(|| format!("#{k}"), |j| j.name().to_string()),
        pivot,
    };
    if let Err(faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index }) = res {
        return Err(singular(index, f64::NAN));
    }
    for k in 0..nv {
        let lkk = cholesky.factor[(k, k)];
        if !regular(lkk * lkk, mass_matrix[(k, k)]) {
            return Err(singular(k, lkk * lkk));
        }
    }
    minv.fill(0.0);
    minv.fill_diagonal(1.0);
    let mut view = faer::MatMut::from_column_major_slice_mut(minv.as_mut_slice(), nv, nv);
    faer::linalg::cholesky::llt::solve::solve_in_place(
        cholesky.factor.as_ref(),
        view.as_mut(),
        faer::Par::Seq,
        MemStack::new(&mut cholesky.stack),
    );
    Ok(())
}
