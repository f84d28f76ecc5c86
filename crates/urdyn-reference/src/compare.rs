//! Closed form against the recursive algorithms, quantity by quantity.

use crate::derive::ClosedForm;
use nalgebra::{DMatrix, DVector};
use urdyn_algorithms as algo;
use urdyn_model::{Data, Model, SplitMix64};

/// The largest difference seen for one quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct QuantityError {
    /// `FK`, `J`, `M`, `C`, `g`, `h`, `tau`, `qdd`.
    pub name: &'static str,
    /// max |closed − recursive|.
    pub max_abs: f64,
    /// max |closed − recursive| / max |recursive|.
    pub max_rel: f64,
}

/// The result of [`compare`].
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Number of states compared.
    pub states: usize,
    /// One row per quantity.
    pub quantities: Vec<QuantityError>,
}

impl Comparison {
    /// Whether every quantity agrees to `rel` (or to 1e-14 absolute where it vanishes).
    pub fn passed(&self, rel: f64) -> bool {
        self.quantities
            .iter()
            .all(|q| q.max_rel <= rel || q.max_abs <= 1e-14)
    }
}

struct Acc {
    diff: f64,
    scale: f64,
}

impl Acc {
    fn add(&mut self, got: f64, want: f64) {
        self.diff = self.diff.max((got - want).abs());
        self.scale = self.scale.max(want.abs());
    }
}

/// Evaluates `closed` (derived from `model`) and the recursive algorithms at `states` seeded
/// random states (configurations within limits, velocities, accelerations and torques
/// uniform in [−2, 2]) and returns the worst difference per quantity.
pub fn compare(model: &Model, closed: &ClosedForm, states: usize, seed: u64) -> Comparison {
    let n = model.nv;
    let mut rng = SplitMix64(seed);
    let mut data = Data::new(model);
    let names = ["FK", "J", "M", "C", "g", "h", "tau", "qdd"];
    let mut acc: Vec<Acc> = names
        .iter()
        .map(|_| Acc {
            diff: 0.0,
            scale: 0.0,
        })
        .collect();
    let p = &closed.system.symbols.values;
    for _ in 0..states {
        let q = model.random_configuration(|| rng.next_f64());
        let mut draw = || -> Vec<f64> { (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect() };
        let (qd, qdd, tau_in) = (draw(), draw(), draw());
        let ev = |e: &crate::Expr| e.eval(p, &q, &qd);
        algo::forward_kinematics(model, &mut data, &q).expect("valid state");
        for f in &closed.frames {
            let id = model.link_frame_id(&f.name).expect("frame of the model");
            let x = data.world_x_frame[id];
            acc[0].add(ev(&f.pose[0]), x.translation.x);
            acc[0].add(ev(&f.pose[1]), x.translation.y);
            let phi = x.rotation[(1, 0)].atan2(x.rotation[(0, 0)]);
            let d = (ev(&f.pose[2]) - phi + std::f64::consts::PI)
                .rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
            acc[0].add(phi + d, phi);
            let j = algo::planar_jacobian(model, &mut data, &q, id).expect("planar model");
            for r in 0..3 {
                for k in 0..n {
                    acc[1].add(ev(&f.jacobian[r][k]), j[(r, k)]);
                }
            }
        }
        let m_ref = algo::mass_matrix(model, &mut data, &q)
            .expect("valid state")
            .clone();
        let c_ref = algo::coriolis_matrix(model, &mut data, &q, &qd)
            .expect("valid state")
            .clone();
        let g_ref = algo::gravity_torques(model, &mut data, &q)
            .expect("valid state")
            .clone();
        let h_ref = algo::nonlinear_effects(model, &mut data, &q, &qd)
            .expect("valid state")
            .clone();
        let tau_ref = algo::rnea(model, &mut data, &q, &qd, &qdd)
            .expect("valid state")
            .clone();
        let m = DMatrix::from_fn(n, n, |i, j| ev(&closed.mass_matrix[i][j]));
        let h = DVector::from_fn(n, |i, _| ev(&closed.nle[i]));
        for i in 0..n {
            for j in 0..n {
                acc[2].add(m[(i, j)], m_ref[(i, j)]);
                acc[3].add(ev(&closed.coriolis[i][j]), c_ref[(i, j)]);
            }
            acc[4].add(ev(&closed.gravity[i]), g_ref[i]);
            acc[5].add(h[i], h_ref[i]);
        }
        let tau = &m * DVector::from_column_slice(&qdd) + &h;
        for i in 0..n {
            acc[6].add(tau[i], tau_ref[i]);
        }
        if let (Some(chol), Ok(qdd_ref)) = (
            m.clone().cholesky(),
            algo::forward_dynamics(model, &mut data, &q, &qd, &tau_in),
        ) {
            let a = chol.solve(&(DVector::from_column_slice(&tau_in) - &h));
            for i in 0..n {
                acc[7].add(a[i], qdd_ref[i]);
            }
        }
    }
    Comparison {
        states,
        quantities: names
            .iter()
            .zip(acc)
            .map(|(name, a)| QuantityError {
                name,
                max_abs: a.diff,
                max_rel: if a.scale > 0.0 {
                    a.diff / a.scale
                } else {
                    a.diff
                },
            })
            .collect(),
    }
}
