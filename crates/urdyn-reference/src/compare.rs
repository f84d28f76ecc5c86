//! Closed form against the recursive algorithms, quantity by quantity.

use crate::derive::ClosedForm;
use nalgebra::{DMatrix, DVector};
use urdyn_algorithms as algo;
use urdyn_algorithms::Data;
use urdyn_model::{InputError, JointModel, Model, MotionGeometry, SplitMix64};

/// The largest difference seen for one quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct QuantityError {
    /// `FK`, `J`, `M`, `C`, `g`, `h`, `tau`, `qdd`.
    pub name: &'static str,
    /// max |closed − recursive|.
    pub max_abs: f64,
    /// max |closed − recursive| / max |recursive|.
    pub max_rel: f64,
    /// At how many of the states the quantity was compared.
    pub compared: usize,
    /// Why it was not compared at some states (e.g. `qdd` where M is singular).
    pub skipped: Option<String>,
    /// How many values (closed form or recursive) were not finite: any makes it fail.
    pub non_finite: usize,
}

/// The result of [`compare`].
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Number of states compared.
    pub states: usize,
    /// One row per quantity.
    pub quantities: Vec<QuantityError>,
}

impl QuantityError {
    /// Whether the states it was compared at agree to `rel` (or to 1e-14 absolute where the
    /// quantity vanishes). A quantity compared at no state, or with any non-finite value,
    /// does not pass.
    pub fn passed(&self, rel: f64) -> bool {
        self.compared > 0 && self.non_finite == 0 && (self.max_rel <= rel || self.max_abs <= 1e-14)
    }
}

impl Comparison {
    /// Whether every quantity compared agrees to `rel` (see [`QuantityError::passed`]);
    /// quantities compared at no state are left out (see [`Comparison::complete`]), but a
    /// non-finite value anywhere fails.
    pub fn passed(&self, rel: f64) -> bool {
        self.quantities
            .iter()
            .all(|q| q.non_finite == 0 && (q.compared == 0 || q.passed(rel)))
    }

    /// Whether every quantity was compared at every state.
    pub fn complete(&self) -> bool {
        self.quantities.iter().all(|q| q.compared == self.states)
    }
}

struct Acc {
    diff: f64,
    scale: f64,
    compared: usize,
    skipped: Option<String>,
    non_finite: usize,
}

impl Acc {
    /// Records one pair; a non-finite value (which `f64::max` would drop) is counted and
    /// makes the differences infinite.
    fn add(&mut self, got: f64, want: f64) {
        if !(got.is_finite() && want.is_finite()) {
            self.non_finite += 1;
            self.diff = f64::INFINITY;
            return;
        }
        self.diff = self.diff.max((got - want).abs());
        self.scale = self.scale.max(want.abs());
    }
}

/// The map from urdyn's velocity `v` to the closed form's coordinate rates `q̇ = S(q) v`, and
/// its time derivative `Ṡ` along `v`, from each joint's rate matrix: identity (and zero) but
/// for URDF planar joints, whose `v` is in the child frame (`[q̇ₓ, q̇_y] = Rot(q_θ) [vₓ, v_y]`).
pub fn velocity_map(model: &Model, q: &[f64], v: &[f64]) -> (DMatrix<f64>, DMatrix<f64>) {
    let (nq, nv) = (model.nq(), model.nv());
    let (mut s, mut sdot) = (DMatrix::zeros(nq, nv), DMatrix::zeros(nq, nv));
    for &b in model.coordinate_bodies() {
        let j = &model.joints()[b];
        let (iq, iv) = (j.idx_q(), j.idx_v());
        let qj = &q[iq..iq + j.nq()];
        let r = j.kind().rate_matrix(qj);
        let rd = j.kind().rate_matrix_dot(qj, &v[iv..iv + j.nv()]);
        for a in 0..j.nq() {
            for c in 0..j.nv() {
                s[(iq + a, iv + c)] = r[(a, c)];
                sdot[(iq + a, iv + c)] = rd[(a, c)];
            }
        }
    }
    (s, sdot)
}

/// Evaluates `closed` (derived from `model`) and the recursive algorithms at `states` seeded
/// random states (configurations within limits — revolute angles within [−π, π] where the
/// limits are wider —, velocities, accelerations and torques uniform in [−2, 2]) and returns
/// the worst difference per quantity.
///
/// Recursive results are read back in the plane frame of `closed` (position along `e₁`, `e₂`,
/// angle about `n`). For URDF planar joints the closed form, which is in coordinate rates
/// `q̇ = S(q) v`, is mapped to urdyn's velocity `v`: `M_v = SᵀMS`, `C_v = Sᵀ(C S + M Ṡ)`,
/// `g_v = Sᵀg`, `h_v = Sᵀ(h + M Ṡ v)`, `J_v = J S`. `qdd` is not compared at states where the
/// closed-form M has no Cholesky factor or forward dynamics reports a singular M.
pub fn compare(
    model: &Model,
    closed: &ClosedForm,
    states: usize,
    seed: u64,
) -> Result<Comparison, InputError> {
    let n = model.nv();
    let plane = &closed.system.plane;
    let mut rng = SplitMix64(seed);
    let mut data = Data::new(model);
    let names = ["FK", "J", "M", "C", "g", "h", "tau", "qdd"];
    let mut acc: Vec<Acc> = names
        .iter()
        .map(|_| Acc {
            diff: 0.0,
            scale: 0.0,
            compared: 0,
            skipped: None,
            non_finite: 0,
        })
        .collect();
    let frame_ids: Vec<usize> = closed
        .frames
        .iter()
        .map(|f| model.link_frame_id(&f.name))
        .collect::<Result<_, _>>()?;
    let p = &closed.system.symbols.values;
    for _ in 0..states {
        let mut q = model.random_configuration(|| rng.next_f64());
        // Angles beyond one turn say nothing new and lose the digits of φ (a URDF limit of
        // ±1e16 rad is "continuous"): revolute angles are drawn in [−π, π] where the limits
        // allow more.
        for b in 1..model.nbodies() {
            let j = &model.joints()[b];
            if j.mimic().is_none()
                && matches!(j.kind().geometry(), MotionGeometry::Rotation(_))
                && j.limits().upper - j.limits().lower > 2.0 * std::f64::consts::PI
            {
                let lo = j.limits().lower.max(-std::f64::consts::PI);
                let hi = j.limits().upper.min(std::f64::consts::PI);
                q[j.idx_q()] = lo + (hi - lo) * rng.next_f64();
            }
        }
        let mut draw = || -> Vec<f64> { (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect() };
        let (v, vdot, tau_in) = (draw(), draw(), draw());
        let (s, sdot) = velocity_map(model, &q, &v);
        let sdot_v = &sdot * DVector::from_column_slice(&v);
        let qd: Vec<f64> = (&s * DVector::from_column_slice(&v))
            .iter()
            .copied()
            .collect();
        let ev = |e: &crate::Expr| e.eval(p, &q, &qd);
        algo::forward_kinematics(model, &mut data, &q)?;
        for (f, &id) in closed.frames.iter().zip(&frame_ids) {
            let x = data.world_x_frame()[id];
            let [a, b] = plane.coordinates(&x.translation);
            acc[0].add(ev(&f.pose[0]), a);
            acc[0].add(ev(&f.pose[1]), b);
            let phi = plane.angle(&x.rotation);
            let d = (ev(&f.pose[2]) - phi + std::f64::consts::PI)
                .rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
            acc[0].add(phi + d, phi);
        }
        for (f, &id) in closed.frames.iter().zip(&frame_ids) {
            let j = algo::planar_jacobian(model, &mut data, plane, &q, id)?;
            let jq = DMatrix::from_fn(3, n, |r, k| ev(&f.jacobian[r][k]));
            let jv = jq * &s;
            for r in 0..3 {
                for k in 0..n {
                    acc[1].add(jv[(r, k)], j[(r, k)]);
                }
            }
        }
        acc[0].compared += 1;
        acc[1].compared += 1;
        let m_ref = algo::mass_matrix(model, &mut data, &q)?.clone();
        let c_ref = algo::coriolis_matrix(model, &mut data, &q, &v)?.clone();
        let g_ref = algo::gravity_torques(model, &mut data, &q)?.clone();
        let h_ref = algo::nonlinear_effects(model, &mut data, &q, &v)?.clone();
        let tau_ref = algo::rnea(model, &mut data, &q, &v, &vdot)?.clone();
        let mq = DMatrix::from_fn(n, n, |i, j| ev(&closed.mass_matrix[i][j]));
        let cq = DMatrix::from_fn(n, n, |i, j| ev(&closed.coriolis[i][j]));
        let gq = DVector::from_fn(n, |i, _| ev(&closed.gravity[i]));
        let hq = DVector::from_fn(n, |i, _| ev(&closed.nle[i]));
        let st = s.transpose();
        let m = &st * &mq * &s;
        let c = &st * (&cq * &s + &mq * &sdot);
        let g = &st * &gq;
        let h = &st * (&hq + &mq * &sdot_v);
        for i in 0..n {
            for j in 0..n {
                acc[2].add(m[(i, j)], m_ref[(i, j)]);
                acc[3].add(c[(i, j)], c_ref[(i, j)]);
            }
            acc[4].add(g[i], g_ref[i]);
            acc[5].add(h[i], h_ref[i]);
        }
        let tau = &m * DVector::from_column_slice(&vdot) + &h;
        for i in 0..n {
            acc[6].add(tau[i], tau_ref[i]);
        }
        for k in 2..7 {
            acc[k].compared += 1;
        }
        let chol = m.clone().cholesky();
        match (
            chol,
            algo::forward_dynamics(model, &mut data, &q, &v, &tau_in),
        ) {
            (Some(chol), Ok(qdd_ref)) => {
                let a = chol.solve(&(DVector::from_column_slice(&tau_in) - &h));
                for i in 0..n {
                    acc[7].add(a[i], qdd_ref[i]);
                }
                acc[7].compared += 1;
            }
            (chol, fd) => {
                acc[7].skipped.get_or_insert_with(|| match (chol, fd) {
                    (_, Err(e)) => format!("forward dynamics failed: {e}"),
                    _ => "the closed-form M has no Cholesky factor (singular)".into(),
                });
            }
        }
    }
    Ok(Comparison {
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
                compared: a.compared,
                skipped: a.skipped,
                non_finite: a.non_finite,
            })
            .collect(),
    })
}
