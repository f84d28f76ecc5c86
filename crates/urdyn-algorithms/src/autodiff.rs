//! Derivatives of any algorithm's output by forward-mode automatic differentiation: the
//! algorithm runs on [`Dual`] numbers, `N` input directions per pass, and the Jacobian of
//! its outputs is read off the derivative parts.
//!
//! ```
//! use urdyn_algorithms::autodiff::{ForwardDiff, Wrt};
//! # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
//! # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
//! # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
//! let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
//! let mut ad = ForwardDiff::<4>::new(&model);
//! // ∂τ/∂q of RNEA for a 2 kg point mass at 1 m: τ = −m g cos q ⇒ ∂τ/∂q = m g sin q.
//! let q = [0.5];
//! let dtau_dq = ad
//!     .jacobian(Wrt::Q, &q, &[0.0], &[0.0], |m, d, q, v, a| {
//!         Ok(urdyn_algorithms::rnea(m, d, q, v, a)?.as_slice().to_vec())
//!     })
//!     .unwrap();
//! assert!((dtau_dq[(0, 0)] - 2.0 * 9.81 * 0.5f64.sin()).abs() < 1e-12);
//! ```

use crate::Data;
use nalgebra::DMatrix;
use urdyn_model::{DynamicsError, InputError, Model};
use urdyn_spatial::Dual;

/// The inputs a Jacobian is taken with respect to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrt {
    /// The configuration, in the tangent space: `∂f(q ⊕ δ)/∂δ` at `δ = 0` (nv columns; for
    /// a free-flyer `δ` is a twist in the body frame, as the analytical derivatives use).
    Q,
    /// The velocity `q̇` (nv columns).
    V,
    /// The third input (`q̈` or `τ`, nv columns).
    A,
    /// The inertial parameters of bodies `1 … nb−1` ([`Model::dynamic_parameters`],
    /// 10 (nb − 1) columns).
    Parameters,
}

/// A model and a `Data` in `Dual<f64, N>` numbers, kept for repeated Jacobians (nothing is
/// allocated per pass but the closure's output).
pub struct ForwardDiff<const N: usize> {
    model: Model<Dual<f64, N>>,
    data: Data<Dual<f64, N>>,
    parameters: Vec<f64>,
}

impl<const N: usize> ForwardDiff<N> {
    /// The dual copy of `model` ([`Model::cast`]) and a full `Data` for it.
    pub fn new(model: &Model) -> Self {
        let model = model.cast::<Dual<f64, N>>();
        let data = Data::new(&model);
        let parameters = model.dynamic_parameters().iter().map(|p| p.re).collect();
        Self {
            model,
            data,
            parameters,
        }
    }

    /// The dual copy of the model.
    pub fn model(&self) -> &Model<Dual<f64, N>> {
        &self.model
    }

    /// The Jacobian `∂f/∂x` (rows: the outputs of `f`, columns: the inputs `wrt`) at
    /// `(q, v, a)`, by `⌈n/N⌉` passes of `f` on dual numbers, each seeding `N` directions.
    /// `f(model, data, q, v, a)` runs any algorithm and returns the outputs to differentiate
    /// (the same number every pass).
    pub fn jacobian<F>(
        &mut self,
        wrt: Wrt,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        mut f: F,
    ) -> Result<DMatrix<f64>, DynamicsError>
    where
        F: FnMut(
            &Model<Dual<f64, N>>,
            &mut Data<Dual<f64, N>>,
            &[Dual<f64, N>],
            &[Dual<f64, N>],
            &[Dual<f64, N>],
        ) -> Result<Vec<Dual<f64, N>>, DynamicsError>,
    {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        urdyn_model::internals::check_vector("q", q, nq)?;
        urdyn_model::internals::check_vector("v", v, nv)?;
        urdyn_model::internals::check_vector("a", a, nv)?;
        let n = match wrt {
            Wrt::Parameters => self.parameters.len(),
            _ => nv,
        };
        let constant = |x: &[f64]| x.iter().map(|&x| Dual::constant(x)).collect::<Vec<_>>();
        let (mut qd, mut vd, mut ad) = (constant(q), constant(v), constant(a));
        let mut out: Option<DMatrix<f64>> = None;
        let mut delta = vec![Dual::<f64, N>::constant(0.0); nv];
        for start in (0..n).step_by(N.max(1)) {
            let width = N.min(n - start);
            let seed = |x: &mut [Dual<f64, N>], base: &[f64]| {
                for (k, xk) in x.iter_mut().enumerate() {
                    *xk = Dual::constant(base[k]);
                    if k >= start && k < start + width {
                        xk.eps[k - start] = 1.0;
                    }
                }
            };
            match wrt {
                Wrt::Q => {
                    seed(&mut delta, &vec![0.0; nv]);
                    self.model
                        .integrate(&constant(q), &delta, 1.0, &mut qd)
                        .map_err(DynamicsError::from)?;
                }
                Wrt::V => seed(&mut vd, v),
                Wrt::A => seed(&mut ad, a),
                Wrt::Parameters => {
                    let mut p = constant(&self.parameters);
                    seed(&mut p, &self.parameters);
                    self.model.set_dynamic_parameters(&p).map_err(|e| {
                        DynamicsError::from(InputError::Data(format!("parameters: {e}")))
                    })?;
                }
            }
            let y = f(&self.model, &mut self.data, &qd, &vd, &ad)?;
            let jac = out.get_or_insert_with(|| DMatrix::zeros(y.len(), n));
            if jac.nrows() != y.len() {
                return Err(InputError::Data(format!(
                    "the function returned {} outputs, then {}",
                    jac.nrows(),
                    y.len()
                ))
                .into());
            }
            for (r, yr) in y.iter().enumerate() {
                for k in 0..width {
                    jac[(r, start + k)] = yr.eps[k];
                }
            }
            match wrt {
                Wrt::Q => qd = constant(q),
                Wrt::V => vd = constant(v),
                Wrt::A => ad = constant(a),
                Wrt::Parameters => {}
            }
        }
        if wrt == Wrt::Parameters {
            let p = constant(&self.parameters);
            self.model
                .set_dynamic_parameters(&p)
                .expect("the model's own parameters");
        }
        Ok(out.unwrap_or_else(|| DMatrix::zeros(0, n)))
    }
}

impl<const N: usize> ForwardDiff<N> {
    /// The kinematic Hessian of a frame's Jacobian `J` (6 × nv, `convention`) at `q`: the
    /// derivative of column `j` along the tangent direction `k` (`q ⊕ δ`), returned as 6 nv²
    /// numbers with `∂J_rj/∂q_k` at `(r nv + j) nv + k` (Pinocchio's
    /// `getJointKinematicHessian(…)(r, j, k)` for a joint's frame).
    pub fn frame_jacobian_hessian(
        &mut self,
        q: &[f64],
        frame: usize,
        convention: crate::JacobianConvention,
    ) -> Result<Vec<f64>, DynamicsError> {
        let nv = self.model.nv();
        let zero = vec![0.0; nv];
        let d = self.jacobian(Wrt::Q, q, &zero, &zero, |m, data, q, _, _| {
            Ok(crate::frame_jacobian(m, data, q, frame, convention)?
                .as_slice()
                .to_vec())
        })?;
        // Row r + 6 j of `d` (column-major J) is ∂J_rj/∂q.
        let mut out = vec![0.0; 6 * nv * nv];
        for r in 0..6 {
            for j in 0..nv {
                for k in 0..nv {
                    out[(r * nv + j) * nv + k] = d[(r + 6 * j, k)];
                }
            }
        }
        Ok(out)
    }
}
