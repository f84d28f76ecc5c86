//! Derivatives of forward dynamics `q̈ = FD(q, q̇, τ)`: differentiating `ID(q, q̇, FD(q, q̇, τ)) = τ`
//! gives `∂q̈/∂q = −M⁻¹ ∂τ/∂q`, `∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇` and `∂q̈/∂τ = M⁻¹`, with `∂τ/∂x` the
//! analytical RNEA derivatives at `q̈ = FD(q, q̇, τ)` ([`rnea_derivatives`](fn@crate::rnea_derivatives)) and `M⁻¹`
//! from the recursive three-pass algorithm ([`crate::mass_matrix_inverse`]), never by
//! inverting or factoring `M` (mimic models excepted: Cholesky of `M`).

use crate::Data;
use crate::crba::require_derivatives;
use crate::minverse::{minv_core, require_minv};
use crate::rnea_derivatives::derivatives_forward;
use nalgebra::DMatrix;
use urdyn_model::{DynamicsError, Model};
use urdyn_spatial::Real;

/// `(∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)`, borrowed from `Data`.
pub type AbaDerivatives<'d, S = f64> = (&'d DMatrix<S>, &'d DMatrix<S>, &'d DMatrix<S>);

/// `(∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)` at `(q, q̇, τ)` (each nv × nv), written to and returned as
/// `data.dqdd_dq()`, `data.dqdd_dqd()`, `data.minv()`; also fills `data.qdd()`, `data.nle()` and the RNEA
/// derivatives at that `q̈` (`data.dtau_dq()`, `data.dtau_dqd()`). Conventions as
/// [`rnea_derivatives`](fn@crate::rnea_derivatives). Fails with [`DynamicsError::Singular`] where FD does.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // q̈ = (τ + m g L cos q) / (m L²): ∂q̈/∂q = −g sin q / L.
/// let (dq, _, minv) = urdyn_algorithms::aba_derivatives(&model, &mut data, &[0.5], &[0.0], &[0.0]).unwrap();
/// assert!((dq[(0, 0)] + 9.81 * 0.5f64.sin()).abs() < 1e-12);
/// assert!((minv[(0, 0)] - 0.5).abs() < 1e-15);
/// ```
pub fn aba_derivatives<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<AbaDerivatives<'d, S>, DynamicsError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("tau", tau)?;
    require_derivatives(data)?;
    require_minv(data)?;
    if model.mimic().is_identity() {
        // q̈ = M⁻¹(τ − h): M⁻¹ is needed anyway, h costs less than a second ABA.
        minv_core(model, data, q)?;
        crate::rnea::rnea_core(model, data, q, qd, &[], crate::rnea::Generalized::Nle);
        let nv = model.nv();
        let Data { minv, nle, qdd, .. } = data;
        for r in 0..nv {
            qdd[r] = S::zero();
        }
        for c in 0..nv {
            let x = tau[c] - nle[c];
            for r in 0..nv {
                qdd[r] += minv[(r, c)] * x;
            }
        }
    } else {
        crate::forward_dynamics(model, data, q, qd, tau)?;
        minv_core(model, data, q)?;
    }
    let qdd = std::mem::replace(&mut data.qdd, nalgebra::DVector::zeros(0));
    crate::tree::on_tree(
        model,
        data,
        q,
        Some(qd),
        Some(qdd.as_slice()),
        |data, q, qd, qdd| derivatives_forward(model, data, q, qd, qdd),
    );
    data.qdd = qdd;
    crate::rnea_derivatives::derivatives_backward(model, data, true);
    let Data {
        minv,
        dtau_dq,
        dtau_dv,
        dqdd_dq,
        dqdd_dv,
        ..
    } = data;
    crate::dense::matmul_scaled(dqdd_dq, minv, dtau_dq, -1.0);
    crate::dense::matmul_scaled(dqdd_dv, minv, dtau_dv, -1.0);
    Ok((&data.dqdd_dq, &data.dqdd_dv, &data.minv))
}

/// [`aba_derivatives`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn aba_derivatives_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<AbaDerivatives<'d, S>, DynamicsError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("tau", tau)?;
    require_derivatives(data)?;
    require_minv(data)?;
    if model.mimic().is_identity() {
        // q̈ = M⁻¹(τ − h): M⁻¹ is needed anyway, h costs less than a second ABA.
        crate::minverse::minv_core_inline(model, data, q)?;
        crate::rnea::rnea_core(model, data, q, qd, &[], crate::rnea::Generalized::Nle);
        let nv = model.nv();
        let Data { minv, nle, qdd, .. } = data;
        for r in 0..nv {
            qdd[r] = S::zero();
        }
        for c in 0..nv {
            let x = tau[c] - nle[c];
            for r in 0..nv {
                qdd[r] += minv[(r, c)] * x;
            }
        }
    } else {
        crate::forward_dynamics(model, data, q, qd, tau)?;
        crate::minverse::minv_core_inline(model, data, q)?;
    }
    let qdd = std::mem::replace(&mut data.qdd, nalgebra::DVector::zeros(0));
    crate::tree::on_tree_inlined!(
        model,
        data,
        q,
        Some(qd),
        Some(qdd.as_slice()),
        |data, q, qd, qdd| crate::rnea_derivatives::derivatives_forward_inline(
            model, data, q, qd, qdd
        ),
    );
    data.qdd = qdd;
    crate::rnea_derivatives::derivatives_backward_inline(model, data, true);
    let Data {
        minv,
        dtau_dq,
        dtau_dv,
        dqdd_dq,
        dqdd_dv,
        ..
    } = data;
    crate::dense::matmul_scaled(dqdd_dq, minv, dtau_dq, -1.0);
    crate::dense::matmul_scaled(dqdd_dv, minv, dtau_dv, -1.0);
    Ok((&data.dqdd_dq, &data.dqdd_dv, &data.minv))
}
