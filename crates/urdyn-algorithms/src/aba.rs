//! Forward dynamics `q̈ = FD(q, q̇, τ)`, the solution of `M(q) q̈ + h(q, q̇) = τ`.
//!
//! [`aba`] is Featherstone's articulated-body algorithm in body frames, O(n):
//! pass 1 `vᵢ`, `cᵢ = vᵢ ×ₘ Sᵢq̇ᵢ`, `Iᴬᵢ = Iᵢ`, `pᴬᵢ = vᵢ ×* Iᵢvᵢ`;
//! pass 2 (leaves to root) `Uᵢ = IᴬᵢSᵢ`, `Dᵢ = SᵢᵀUᵢ`, `uᵢ = τᵢ − Sᵢᵀpᴬᵢ`,
//! `Iᵃ = Iᴬᵢ − UᵢDᵢ⁻¹Uᵢᵀ`, `pᵃ = pᴬᵢ + Iᵃcᵢ + UᵢDᵢ⁻¹uᵢ`, `Iᴬ_λ += ᵖX*ᵢ Iᵃ ⁱX_p`, `pᴬ_λ += ᵖX*ᵢ pᵃ`;
//! pass 3 (root to leaves, `a₀ = [−g; 0]`) `a′ = ⁱX_λ a_λ + cᵢ`, `q̈ᵢ = Dᵢ⁻¹(uᵢ − Uᵢᵀa′)`,
//! `aᵢ = a′ + Sᵢq̈ᵢ`.
//!
//! [`forward_dynamics`] uses ABA, except for models with mimic joints in reduced coordinates
//! (a mimic coupling is a constraint ABA's recursion cannot absorb): there it solves
//! `M q̈ = τ − h` by a Cholesky factorization (faer) of the CRBA mass matrix.

use crate::crba::crba_core;
use crate::kinematics::{move_body, place_body_in_parent};
use crate::rnea::rnea_core;
use faer::dyn_stack::MemStack;
use nalgebra::{DVector, Matrix6, Vector6};
use urdyn_model::{Axis, Data, DynamicsError, JointKind, Model};
use urdyn_spatial::{Force, Motion, Transform};

/// Relative pivot below which a joint is considered to see no inertia.
///
/// One rule for every path (1-, 3- and 6-DoF ABA steps and the Cholesky factor of M for
/// mimic models): a Cholesky pivot `dₖ` of `D = SᵀIᴬS` (of `M`) is singular when
/// `dₖ ≤ PIVOT_TOLERANCE · σₖ`, where `σₖ = Σⱼ S_{jk}² Iᴬⱼⱼ` (`σₖ = M_kk`) is the pivot's own
/// scale: the diagonal of the inertia seen along that column, in that column's units (kg for
/// a slider, kg·m² for a hinge). Comparing with the largest entry of `Iᴬ` instead mixes units
/// and calls a slider far from the origin singular.
pub const PIVOT_TOLERANCE: f64 = 1e-12;

/// Whether a pivot passes the test of [`PIVOT_TOLERANCE`] (false for NaN).
#[inline]
fn regular(pivot: f64, scale: f64) -> bool {
    pivot > PIVOT_TOLERANCE * scale
}

/// `σₖ = Σⱼ S_{jk}² Iᴬⱼⱼ` for a motion-subspace column `s`.
#[inline]
fn pivot_scale(ia: &Matrix6<f64>, s: &Vector6<f64>) -> f64 {
    (0..6).map(|j| s[j] * s[j] * ia[(j, j)]).sum()
}

/// Cholesky factor of the leading `n × n` block of `d` with the pivot test of
/// [`PIVOT_TOLERANCE`] against `scale`; `Err((k, pivot))` at the first singular pivot.
fn cholesky_tested(
    d: &Matrix6<f64>,
    n: usize,
    scale: &[f64; 6],
) -> Result<Matrix6<f64>, (usize, f64)> {
    let mut l = Matrix6::zeros();
    for k in 0..n {
        let pivot = d[(k, k)] - (0..k).map(|j| l[(k, j)] * l[(k, j)]).sum::<f64>();
        if !regular(pivot, scale[k]) {
            return Err((k, pivot));
        }
        let lkk = pivot.sqrt();
        l[(k, k)] = lkk;
        for i in k + 1..n {
            let v = d[(i, k)] - (0..k).map(|j| l[(i, j)] * l[(k, j)]).sum::<f64>();
            l[(i, k)] = v / lkk;
        }
    }
    Ok(l)
}

/// `Iᴬ_λ += ᵖX*ᵢ Iᵃ ⁱX_p` and `pᴬ_λ += ᵖX*ᵢ pᵃ`: body `i`'s articulated inertia and bias force
/// (its body frame) passed to its parent `p`.
#[inline(always)]
fn add_to_parent(data: &mut Data, i: usize, p: usize, ia: &Matrix6<f64>, pa: &Vector6<f64>) {
    let x = data.parent_x_body[i];
    data.articulated_inertia[p] += x.act_symmetric_inertia_matrix(ia);
    data.bias_force[p] += x.act_force(&Force::from_vector(pa));
}

/// `(L Lᵀ)⁻¹ = L⁻ᵀ L⁻¹` from the Cholesky factor `L` (lower triangle of the leading `n × n`
/// block of `l`) of an SPD matrix: `L⁻¹` by substitution with one division per row, then the
/// symmetric product. nalgebra's `Cholesky::inverse` solves against the identity with a
/// division per entry, which perf showed dominating a free-flyer's ABA step.
fn spd_inverse_from_factor(l: &Matrix6<f64>, n: usize) -> Matrix6<f64> {
    let mut inv_diag = [0.0; 6];
    for i in 0..n {
        inv_diag[i] = 1.0 / l[(i, i)];
    }
    let mut m = Matrix6::zeros(); // L⁻¹, lower triangular
    for j in 0..n {
        m[(j, j)] = inv_diag[j];
        for i in j + 1..n {
            let s: f64 = (j..i).map(|k| l[(i, k)] * m[(k, j)]).sum();
            m[(i, j)] = -s * inv_diag[i];
        }
    }
    let mut out = Matrix6::zeros();
    for i in 0..n {
        for j in 0..=i {
            let s: f64 = (i..n).map(|k| m[(k, i)] * m[(k, j)]).sum();
            out[(i, j)] = s;
            out[(j, i)] = s;
        }
    }
    out
}

/// Forward dynamics `q̈` (length nv) for `τ` (length nv), written to and returned as
/// `data.qdd`. Uses [`aba`], or CRBA + Cholesky when the model has mimic joints.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_model::Data::new(&model);
/// // Released from horizontal, the point mass falls: q̈ = −g/L·(−1) about +y … = +9.81 rad/s².
/// let qdd = urdyn_algorithms::forward_dynamics(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap();
/// assert!((qdd[0] - 9.81).abs() < 1e-12);
/// ```
pub fn forward_dynamics<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
) -> Result<&'d DVector<f64>, DynamicsError> {
    if !model.has_mimic() {
        return aba(model, data, q, qd, tau);
    }
    check(model, q, qd, tau)?;
    crate::crba::require_dense(model, data)?;
    crba_core(model, data, q);
    rnea_core(model, data, q, qd, None, true);
    let nv = model.nv;
    for c in 0..nv {
        for r in 0..nv {
            data.factor[(r, c)] = data.mass_matrix[(r, c)];
        }
        data.scratch_v[(c, 0)] = tau[c] - data.tau[c];
    }
    let stack = MemStack::new(&mut data.stack);
    let res = faer::linalg::cholesky::llt::factor::cholesky_in_place(
        data.factor.as_mut(),
        Default::default(),
        faer::Par::Seq,
        stack,
        Default::default(),
    );
    let joint_of = |index: usize| {
        model
            .coordinate_bodies
            .iter()
            .map(|&b| &model.joints[b])
            .find(|j| index >= j.idx_v && index < j.idx_v + j.kind.nv())
            .map_or_else(|| format!("#{index}"), |j| j.name.clone())
    };
    // The pivot at column k: M_kk minus the squares of the factor's row k so far.
    let pivot_at = |factor: &faer::Mat<f64>, k: usize| {
        data.mass_matrix[(k, k)] - (0..k).map(|j| factor[(k, j)] * factor[(k, j)]).sum::<f64>()
    };
    if let Err(faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index }) = res {
        return Err(DynamicsError::Singular {
            joint: joint_of(index),
            pivot: pivot_at(&data.factor, index),
        });
    }
    for k in 0..nv {
        let lkk = data.factor[(k, k)];
        if !regular(lkk * lkk, data.mass_matrix[(k, k)]) {
            return Err(DynamicsError::Singular {
                joint: joint_of(k),
                pivot: lkk * lkk,
            });
        }
    }
    let stack = MemStack::new(&mut data.stack);
    faer::linalg::cholesky::llt::solve::solve_in_place(
        data.factor.as_ref(),
        data.scratch_v.as_mut(),
        faer::Par::Seq,
        stack,
    );
    for r in 0..nv {
        data.qdd[r] = data.scratch_v[(r, 0)];
    }
    Ok(&data.qdd)
}

fn check(model: &Model, q: &[f64], qd: &[f64], tau: &[f64]) -> Result<(), DynamicsError> {
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("tau", tau)?;
    Ok(())
}

/// The articulated-body algorithm (see the module documentation). Returns `data.qdd`.
/// Fails with [`DynamicsError::Singular`] when a joint sees no inertia (e.g. a massless leaf
/// link). For models with mimic joints in reduced coordinates, which ABA's recursion cannot
/// absorb, it hands over to [`forward_dynamics`] (CRBA + Cholesky).
pub fn aba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
) -> Result<&'d DVector<f64>, DynamicsError> {
    check(model, q, qd, tau)?;
    if model.has_mimic() {
        return forward_dynamics(model, data, q, qd, tau);
    }
    let nb = model.nbodies();
    data.world_x_body[0] = Transform::identity();
    data.v[0] = Motion::zero();
    for i in 1..nb {
        let x = place_body_in_parent(model, data, i, q);
        let (v, vj) = move_body(model, data, i, &x, qd);
        data.bias_acceleration[i] = v.cross(&vj);
        let inertia = &model.inertias[i];
        data.articulated_inertia[i] = inertia.matrix();
        data.bias_force[i] = v.cross_force(&inertia.apply(&v));
    }
    for i in (1..nb).rev() {
        let joint = &model.joints[i];
        let nv = joint.kind.nv();
        let ia = data.articulated_inertia[i];
        let pa = data.bias_force[i];
        let singular = |pivot: f64| DynamicsError::Singular {
            joint: joint.name.clone(),
            pivot,
        };
        let p = model.parents[i];
        if nv == 1 {
            // 1-DoF joints (most of them): U is a vector and D a scalar.
            let s = joint.kind.column(0).to_vector();
            // U = Iᴬ S: a signed column of Iᴬ for a principal axis.
            let u = match joint.kind {
                JointKind::Revolute(Axis::Principal { index, sign }) => ia.column(index + 3) * sign,
                JointKind::Prismatic(Axis::Principal { index, sign }) => ia.column(index) * sign,
                _ => ia * s,
            };
            let d = s.dot(&u);
            let scale = match joint.kind {
                JointKind::Revolute(Axis::Principal { index, .. }) => ia[(index + 3, index + 3)],
                JointKind::Prismatic(Axis::Principal { index, .. }) => ia[(index, index)],
                _ => pivot_scale(&ia, &s),
            };
            if !regular(d, scale) {
                return Err(singular(d));
            }
            let uu = tau[joint.idx_v] - joint.kind.project(&pa, 0);
            let d_inv = 1.0 / d; // one division, then products
            data.u_matrix[i].set_column(0, &u);
            data.d_inverse[i][(0, 0)] = d_inv;
            data.u_vector[i][0] = uu;
            if p != 0 {
                let u_d = u * d_inv;
                let iam = ia - u_d * u.transpose();
                let pam = pa.to_vector() + iam * data.bias_acceleration[i].to_vector() + u_d * uu;
                add_to_parent(data, i, p, &iam, &pam);
            }
            continue;
        }
        let mut u = Matrix6::zeros();
        let mut d = Matrix6::zeros();
        let mut uvec = Vector6::zeros();
        if joint.kind == JointKind::Floating {
            // S = 1₆ (child frame): U = D = Iᴬ and u = τ − pᴬ, no products.
            u = ia;
            d = ia;
            uvec = Vector6::from_column_slice(&tau[joint.idx_v..joint.idx_v + 6]) - pa.to_vector();
        } else {
            for k in 0..nv {
                let col = ia * joint.kind.column(k).to_vector();
                u.set_column(k, &col);
                let fcol = Force::from_vector(&col);
                for kk in 0..nv {
                    d[(kk, k)] = joint.kind.project(&fcol, kk);
                }
                uvec[k] = tau[joint.idx_v + k] - joint.kind.project(&pa, k);
            }
        }
        let mut scale = [0.0; 6];
        for k in 0..nv {
            scale[k] = if joint.kind == JointKind::Floating {
                ia[(k, k)]
            } else {
                pivot_scale(&ia, &joint.kind.column(k).to_vector())
            };
        }
        let l = cholesky_tested(&d, nv, &scale).map_err(|(_, pivot)| singular(pivot))?;
        let dinv = spd_inverse_from_factor(&l, nv);
        data.u_matrix[i] = u;
        data.d_inverse[i] = dinv;
        data.u_vector[i] = uvec;
        if p != 0 {
            let udinv = u * dinv;
            let iam = ia - udinv * u.transpose();
            let pam = pa.to_vector() + iam * data.bias_acceleration[i].to_vector() + udinv * uvec;
            add_to_parent(data, i, p, &iam, &pam);
        }
    }
    data.a[0] = Motion::new(-model.gravity, nalgebra::Vector3::zeros());
    for i in 1..nb {
        let joint = &model.joints[i];
        let nv = joint.kind.nv();
        let a = data.parent_x_body[i].inv_act_motion(&data.a[model.parents[i]])
            + data.bias_acceleration[i];
        let av = a.to_vector();
        if nv == 1 {
            let qdd = data.d_inverse[i][(0, 0)]
                * (data.u_vector[i][0] - data.u_matrix[i].column(0).dot(&av));
            data.qdd[joint.idx_v] = qdd;
            data.a[i] = a + joint.kind.column(0) * qdd;
            continue;
        }
        let rhs = data.u_vector[i] - data.u_matrix[i].transpose() * av;
        let qdd = data.d_inverse[i] * rhs;
        let mut acc = a;
        for k in 0..nv {
            data.qdd[joint.idx_v + k] = qdd[k];
            acc += joint.kind.column(k) * qdd[k];
        }
        data.a[i] = acc;
    }
    Ok(&data.qdd)
}
