//! Forward dynamics `q̈ = FD(q, q̇, τ)`, the solution of `M(q) q̈ + h(q, q̇) = τ`.
//!
//! [`aba`] is Featherstone's articulated-body algorithm in body frames, O(n):
//! pass 1 `vᵢ`, `cᵢ = vᵢ ×ₘ Sᵢq̇ᵢ`, `Iᴬᵢ = Iᵢ`, `pᴬᵢ = vᵢ ×* Iᵢvᵢ`;
//! pass 2 (leaves to root) `Uᵢ = IᴬᵢSᵢ`, `Dᵢ = SᵢᵀUᵢ`, `uᵢ = τᵢ − Sᵢᵀpᴬᵢ`,
//! `Iᵃ = Iᴬᵢ − UᵢDᵢ⁻¹Uᵢᵀ`, `pᵃ = pᴬᵢ + Iᵃcᵢ + UᵢDᵢ⁻¹uᵢ`, `Iᴬ_λ += ᵖX*ᵢ Iᵃ ⁱX_p`, `pᴬ_λ += ᵖX*ᵢ pᵃ`;
//! pass 3 (root to leaves, `a₀ = [−g; 0]`) `a′ = ⁱX_λ a_λ + cᵢ`, `q̈ᵢ = Dᵢ⁻¹(uᵢ − Uᵢᵀa′)`,
//! `aᵢ = a′ + Sᵢq̈ᵢ`. Each joint kind does its own step (`JointModel::aba_backward`,
//! `aba_forward`: `U`, `D⁻¹`, `u` with the one singularity rule of [`PIVOT_TOLERANCE`]).
//!
//! [`forward_dynamics`] uses ABA, except for models with mimic joints in reduced coordinates
//! (a mimic coupling is a constraint ABA's recursion cannot absorb): there it solves
//! `M q̈ = τ − h` by a Cholesky factorization (faer) of the CRBA mass matrix.

use crate::Data;
use crate::crba::{crba, require_dense};
use crate::kinematics::{move_body, place_body_in_parent};
use crate::rnea::{Generalized, rnea_core};
use nalgebra::{DMatrix, DVector};
use urdyn_model::internals::regular;
use urdyn_model::{DynamicsError, JointModel, Model};
use urdyn_spatial::{Force, Motion, Real, Transform};

pub use urdyn_model::joint::PIVOT_TOLERANCE;

/// Forward dynamics `q̈` (length nv) for `τ` (length nv), written to and returned as
/// `data.qdd()`. Uses [`aba`], or CRBA + Cholesky when the model has mimic joints (then
/// `data.mass_matrix()` and `data.nle()` hold `M` and `h` at this state).
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // Released from horizontal, the point mass falls: q̈ = −g/L·(−1) about +y … = +9.81 rad/s².
/// let qdd = urdyn_algorithms::forward_dynamics(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap();
/// assert!((qdd[0] - 9.81).abs() < 1e-12);
/// ```
pub fn forward_dynamics<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<&'d DVector<S>, DynamicsError> {
    if model.mimic().is_identity() {
        return aba(model, data, q, qd, tau);
    }
    check(model, data, q, qd, tau)?;
    require_dense(data)?;
    crba(model, data, q);
    crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        rnea_core(model, data, q, qd, &[], Generalized::Nle)
    });
    let nv = model.nv();
    let Data {
        mass_matrix,
        nle,
        cholesky,
        qdd,
        ..
    } = data;
    for c in 0..nv {
        for r in 0..nv {
            cholesky.factor[(r, c)] = mass_matrix[(r, c)];
        }
        cholesky.rhs[c] = tau[c] - nle[c];
    }
    let res = crate::dense::cholesky_in_place(&mut cholesky.factor, &mut cholesky.stack);
    let joint_of = |index: usize| {
        model
            .coordinate_bodies()
            .iter()
            .map(|&b| &model.joints()[b])
            .find(|j| index >= j.idx_v() && index < j.idx_v() + j.nv())
            .map_or_else(|| format!("#{index}"), |j| j.name().to_string())
    };
    // The pivot at column k: M_kk minus the squares of the factor's row k so far.
    let pivot_at = |factor: &DMatrix<S>, k: usize| {
        (mass_matrix[(k, k)] - (0..k).map(|j| factor[(k, j)] * factor[(k, j)]).sum::<S>()).re()
    };
    if let Err(index) = res {
        return Err(DynamicsError::Singular {
            joint: joint_of(index),
            pivot: pivot_at(&cholesky.factor, index),
        });
    }
    for k in 0..nv {
        let lkk = cholesky.factor[(k, k)];
        if !regular(lkk * lkk, mass_matrix[(k, k)].re()) {
            return Err(DynamicsError::Singular {
                joint: joint_of(k),
                pivot: (lkk * lkk).re(),
            });
        }
    }
    crate::dense::cholesky_solve_in_place(
        &cholesky.factor,
        cholesky.rhs.as_mut_slice(),
        1,
        &mut cholesky.stack,
    );
    for r in 0..nv {
        qdd[r] = cholesky.rhs[r];
    }
    Ok(&data.qdd)
}

fn check<S: Real>(
    model: &Model<S>,
    data: &Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<(), DynamicsError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("tau", tau)?;
    Ok(())
}

/// The articulated-body algorithm (see the module documentation). Returns `data.qdd()`.
/// Fails with [`DynamicsError::Singular`] when a joint sees no inertia (e.g. a massless leaf
/// link). For models with mimic joints in reduced coordinates, which ABA's recursion cannot
/// absorb, it hands over to [`forward_dynamics`] (CRBA + Cholesky).
pub fn aba<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<&'d DVector<S>, DynamicsError> {
    check(model, data, q, qd, tau)?;
    if !model.mimic().is_identity() {
        return forward_dynamics(model, data, q, qd, tau);
    }
    let nb = model.nbodies();
    let joints = model.joints();
    data.world_x_body[0] = Transform::identity();
    data.v[0] = Motion::zero();
    for i in 1..nb {
        let x = place_body_in_parent(model, data, i, q);
        let (v, vj) = move_body(model, data, i, &x, qd);
        let joint = &joints[i];
        let mut c = v.cross(&vj);
        if joint.kind().has_bias() {
            c += joint.kind().bias(joint.q_of(q), joint.v_of(qd));
        }
        let inertia = &model.inertias()[i];
        data.aba.bias_acceleration[i] = c;
        data.aba.articulated_inertia[i] = inertia.matrix();
        data.aba.bias_force[i] = v.cross_force(&inertia.apply(&v));
    }
    for i in (1..nb).rev() {
        let joint = &joints[i];
        let p = model.parents()[i];
        // By reference: a copy of the 288-byte Iᴬ per body showed up as memmove in perf.
        let crate::data::AbaWorkspace {
            articulated_inertia,
            bias_force,
            bias_acceleration,
            steps,
        } = &mut data.aba;
        let up = joint
            .kind()
            .aba_backward(
                &articulated_inertia[i],
                &bias_force[i],
                &bias_acceleration[i],
                joint.v_of(tau),
                &mut steps[i],
                p != 0,
            )
            .map_err(|pivot| DynamicsError::Singular {
                joint: joint.name().to_string(),
                pivot,
            })?;
        if let Some((iam, pam)) = up {
            // Iᴬ_λ += ᵖX*ᵢ Iᵃ ⁱX_p, pᴬ_λ += ᵖX*ᵢ pᵃ.
            let x = &data.parent_x_body[i];
            articulated_inertia[p] += x.act_symmetric_inertia_matrix(&iam);
            bias_force[p] += x.act_force(&Force::from_vector(&pam));
        }
    }
    data.a[0] = Motion::new(-model.gravity(), nalgebra::Vector3::zeros());
    for i in 1..nb {
        let joint = &joints[i];
        let a = data.parent_x_body[i].inv_act_motion(&data.a[model.parents()[i]])
            + data.aba.bias_acceleration[i];
        let k = joint.idx_v_tree();
        let out = &mut data.qdd.as_mut_slice()[k..k + joint.nv()];
        data.a[i] = joint.kind().aba_forward(&data.aba.steps[i], &a, out);
    }
    Ok(&data.qdd)
}
