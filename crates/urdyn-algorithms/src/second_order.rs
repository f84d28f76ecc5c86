//! Second-order derivatives of inverse dynamics `τ = ID(q, q̇, q̈)`: the three nv × nv × nv
//! tensors `∂²τ/∂q²`, `∂²τ/∂q̇²`, `∂²τ/∂q∂q̇`, and `∂M/∂q` (= `∂²τ/∂q̈∂q`), as Pinocchio's
//! `ComputeRNEASecondOrderDerivatives` returns them.
//!
//! They are the forward-mode derivatives of the analytical first derivatives
//! ([`rnea_derivatives`](crate::rnea_derivatives), [`mass_matrix`](crate::mass_matrix)) run on
//! [`Dual`] numbers: one pass seeds `N` tangent directions of `q` (`q ⊕ δ`, as the first
//! derivatives are taken) and gives `∂²τ/∂q²`, `∂²τ/∂q̇∂q` and `∂M/∂q`; one pass seeds `N`
//! directions of `q̇` and gives `∂²τ/∂q̇²`; `⌈nv/N⌉` of each. Exact to rounding, no
//! second-order recursion of its own to get wrong.
//!
//! # Layout
//! Each tensor is stored row-major as `nv³` numbers: entry `[i][j][k]` at `(i nv + j) nv + k`,
//! * `d2tau_dq2[i][j][k] = ∂²τᵢ/∂qⱼ∂qₖ`,
//! * `d2tau_dqd2[i][j][k] = ∂²τᵢ/∂q̇ⱼ∂q̇ₖ`,
//! * `d2tau_dqdqd[i][j][k] = ∂²τᵢ/∂qⱼ∂q̇ₖ`,
//! * `dm_dq[i][j][k] = ∂Mᵢⱼ/∂qₖ = ∂²τᵢ/∂q̈ⱼ∂qₖ`
//!
//! — Pinocchio's `(i, j, k)` indices of its `Eigen::Tensor`s (`d2tau_dqdq`, `d2tau_dvdv`,
//! `dtau_dqdv`, `dtau_dadq`), which store them column-major.

use crate::Data;
use urdyn_model::{DynamicsError, InputError, Model};
use urdyn_spatial::Dual;

/// Largest nv [`RneaSecondOrder::new`] accepts: four `nv³` tensors of `f64` are 67 MB at 128.
pub const SECOND_ORDER_NV_LIMIT: usize = 128;

/// Directions per dual pass.
const WIDTH: usize = 8;
type D = Dual<f64, WIDTH>;

/// The dual model and `Data` the passes run on, and the four tensors (see the module
/// documentation). Made once per model: [`RneaSecondOrder::new`].
pub struct RneaSecondOrder {
    model: Model<D>,
    data: Data<D>,
    nv: usize,
    d2tau_dq2: Vec<f64>,
    d2tau_dqd2: Vec<f64>,
    d2tau_dqdqd: Vec<f64>,
    dm_dq: Vec<f64>,
    q: Vec<D>,
    v: Vec<D>,
    a: Vec<D>,
    delta: Vec<D>,
}

impl RneaSecondOrder {
    /// The workspace for `model` (allocates the dual copy and the `4 nv³` outputs); refuses
    /// models with more than [`SECOND_ORDER_NV_LIMIT`] velocity coordinates.
    pub fn new(model: &Model) -> Result<Self, InputError> {
        if model.nv() > SECOND_ORDER_NV_LIMIT {
            return Err(InputError::Data(format!(
                "second-order derivatives hold nv³ numbers per tensor: nv = {} is above the limit {SECOND_ORDER_NV_LIMIT}",
                model.nv()
            )));
        }
        let dual = model.cast::<D>();
        let data = Data::new(&dual);
        let (nq, nv) = (model.nq(), model.nv());
        let zero = D::constant(0.0);
        Ok(Self {
            model: dual,
            data,
            nv,
            d2tau_dq2: vec![0.0; nv * nv * nv],
            d2tau_dqd2: vec![0.0; nv * nv * nv],
            d2tau_dqdqd: vec![0.0; nv * nv * nv],
            dm_dq: vec![0.0; nv * nv * nv],
            q: vec![zero; nq],
            v: vec![zero; nv],
            a: vec![zero; nv],
            delta: vec![zero; nv],
        })
    }

    /// Computes the four tensors at `(q, q̇, q̈)` (read them with the accessors). The same
    /// input checks as [`rnea_derivatives`](crate::rnea_derivatives).
    pub fn compute(
        &mut self,
        model: &Model,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<(), DynamicsError> {
        if model.id() != self.model.id() {
            return Err(
                InputError::Data("this RneaSecondOrder was made for another model".into()).into(),
            );
        }
        model.check_configuration(q)?;
        model.check_velocity("qd", qd)?;
        model.check_velocity("qdd", qdd)?;
        let nv = self.nv;
        let q0: Vec<D> = q.iter().map(|&x| D::constant(x)).collect();
        for (d, &x) in self.v.iter_mut().zip(qd) {
            *d = D::constant(x);
        }
        for (d, &x) in self.a.iter_mut().zip(qdd) {
            *d = D::constant(x);
        }
        let at = |i: usize, j: usize, k: usize| (i * nv + j) * nv + k;
        // Pass 1: directions of q (q ⊕ δ).
        for start in (0..nv).step_by(WIDTH) {
            let width = WIDTH.min(nv - start);
            for (k, d) in self.delta.iter_mut().enumerate() {
                *d = D::constant(0.0);
                if (start..start + width).contains(&k) {
                    d.eps[k - start] = 1.0;
                }
            }
            self.model.integrate(&q0, &self.delta, 1.0, &mut self.q)?;
            let (dq, dv) =
                crate::rnea_derivatives(&self.model, &mut self.data, &self.q, &self.v, &self.a)?;
            for i in 0..nv {
                for j in 0..nv {
                    let (x, y) = (&dq[(i, j)], &dv[(i, j)]);
                    for w in 0..width {
                        self.d2tau_dq2[at(i, j, start + w)] = x.eps[w];
                        // ∂(∂τᵢ/∂q̇ⱼ)/∂qₖ = ∂²τᵢ/∂qₖ∂q̇ⱼ.
                        self.d2tau_dqdqd[at(i, start + w, j)] = y.eps[w];
                    }
                }
            }
            let m = crate::mass_matrix(&self.model, &mut self.data, &self.q)?;
            for i in 0..nv {
                for j in 0..nv {
                    for w in 0..width {
                        self.dm_dq[at(i, j, start + w)] = m[(i, j)].eps[w];
                    }
                }
            }
        }
        // Pass 2: directions of q̇.
        for (d, &x) in self.q.iter_mut().zip(q) {
            *d = D::constant(x);
        }
        for start in (0..nv).step_by(WIDTH) {
            let width = WIDTH.min(nv - start);
            for (k, d) in self.v.iter_mut().enumerate() {
                *d = D::constant(qd[k]);
                if (start..start + width).contains(&k) {
                    d.eps[k - start] = 1.0;
                }
            }
            let (_, dv) =
                crate::rnea_derivatives(&self.model, &mut self.data, &self.q, &self.v, &self.a)?;
            for i in 0..nv {
                for j in 0..nv {
                    for w in 0..width {
                        self.d2tau_dqd2[at(i, j, start + w)] = dv[(i, j)].eps[w];
                    }
                }
            }
        }
        Ok(())
    }

    /// Number of velocity coordinates (each tensor holds `nv³` numbers).
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// `∂²τᵢ/∂qⱼ∂qₖ` at `[(i nv + j) nv + k]` (tangent space).
    pub fn d2tau_dq2(&self) -> &[f64] {
        &self.d2tau_dq2
    }
    /// `∂²τᵢ/∂q̇ⱼ∂q̇ₖ` at `[(i nv + j) nv + k]`.
    pub fn d2tau_dqd2(&self) -> &[f64] {
        &self.d2tau_dqd2
    }
    /// `∂²τᵢ/∂qⱼ∂q̇ₖ` at `[(i nv + j) nv + k]`.
    pub fn d2tau_dqdqd(&self) -> &[f64] {
        &self.d2tau_dqdqd
    }
    /// `∂Mᵢⱼ/∂qₖ` at `[(i nv + j) nv + k]`.
    pub fn dm_dq(&self) -> &[f64] {
        &self.dm_dq
    }
}
