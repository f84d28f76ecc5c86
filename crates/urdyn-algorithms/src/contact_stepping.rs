//! Time stepping with unilateral frictional point contacts on a ground plane (and optional
//! bilateral constraints such as loop closures).
//!
//! **Scheme** (velocity-level, semi-implicit Euler; Anitescu–Potra / Stewart–Trinkle, as
//! in MuJoCo, Bullet and Drake's discrete solvers): over a step `Δt`,
//!
//! ```text
//! q̇⁺ = q̇ + Δt M⁻¹(τ − h) + M⁻¹ Jᵀ Λ,      q⁺ = q ⊕ Δt q̇⁺
//! ```
//!
//! with `J` the rows of the active contact points (world axes, linear velocity of each point)
//! and of the bilateral constraints, and impulses `Λ` such that for every active point (its
//! signed distance `φ = n·p − d` to the plane at most [`ACTIVE_DISTANCE`]):
//!
//! * normal: `Λ_n ≥ 0`, `v_n⁺ ≥ b`, `Λ_n (v_n⁺ − b) = 0` with `b = −φ/Δt` when `φ ≥ 0` (the
//!   point may close the gap this step, not more) and `b = −β φ/Δt` when it penetrates
//!   (a fraction β of the depth is removed per step: Baumgarte stabilisation);
//! * friction (Coulomb cone, maximal dissipation): `‖Λ_t‖ ≤ μ Λ_n`, and `Λ_t` opposes the
//!   sliding velocity `v_t⁺` when `‖Λ_t‖ = μ Λ_n`, `v_t⁺ = 0` otherwise;
//!
//! and for every bilateral constraint `J_b q̇⁺ = −(β/Δt) e_p` (its position error, see
//! [`crate::constraint`]). Solved by **projected Gauss–Seidel** on the Delassus matrix `D =
//! J M⁻¹ Jᵀ`: per point, the normal impulse is updated (step `1/D_nn`) and clamped at 0,
//! then the tangential one is stepped by `1/λ_max(D_tt)` and projected on the disc of radius
//! `μ Λ_n` (a scalar step keeps the fixed points those of maximal dissipation); per bilateral
//! constraint, its block (regularised by [`BILATERAL_REGULARIZATION`] of its diagonal) is
//! solved exactly. The iterations start from the previous step's
//! impulses (warm start) and stop when no impulse changes by more than `tolerance · max(1,
//! max|Λ|)` or after `max_iter`; the last residual is reported (an unconverged step keeps the
//! iterate, a non-finite one is an error).

use crate::Data;
use crate::constrained_dynamics::{ConstrainedDynamics, factor_checked, solve_factored};
use crate::constraint::{ConstraintError, ConstraintKind, ConstraintSet, ConstraintSpec};
use crate::jacobian::JacobianConvention;
use nalgebra::{DMatrix, DVector, Matrix3, Vector2, Vector3};
use urdyn_model::Model;
use urdyn_spatial::Transform;

/// Relative regularisation of each bilateral constraint's Delassus block in the Gauss–Seidel
/// sweeps (constraint-force mixing), so that redundant rows get no impulse instead of a
/// singular block.
pub const BILATERAL_REGULARIZATION: f64 = 1e-9;

/// A point is in the contact problem when its distance to the plane is at most this, m.
pub const ACTIVE_DISTANCE: f64 = 1e-3;

/// The ground plane `{x : n·x = d}`, solid on the side `n·x < d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// Unit normal, pointing out of the ground.
    pub normal: Vector3<f64>,
    /// `d` in `n·x = d`, m.
    pub offset: f64,
}

impl Ground {
    /// The horizontal plane `z = height`.
    pub fn horizontal(height: f64) -> Self {
        Self {
            normal: Vector3::z(),
            offset: height,
        }
    }

    /// The plane through `(0, 0, height)` whose normal is `z` turned by `slope` rad about
    /// the world `y` axis (it rises along `−x` for `slope > 0`).
    pub fn sloped(height: f64, slope: f64) -> Self {
        let normal = Vector3::new(slope.sin(), 0.0, slope.cos());
        Self {
            normal,
            offset: normal.z * height,
        }
    }

    /// Signed distance of `x` to the plane (negative inside the ground).
    pub fn distance(&self, x: &Vector3<f64>) -> f64 {
        self.normal.dot(x) - self.offset
    }

    /// An orthonormal frame `[t₁ t₂ n]` of the plane.
    pub fn frame(&self) -> Matrix3<f64> {
        let n = self.normal;
        let helper = if n.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let t1 = (helper - n * n.dot(&helper)).normalize();
        let t2 = n.cross(&t1);
        Matrix3::from_columns(&[t1, t2, n])
    }
}

/// A contact point: a frame of the model and a point in it.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactPoint {
    /// The frame's name.
    pub frame: String,
    /// The point in the frame's coordinates, m.
    pub offset: Vector3<f64>,
}

/// Settings of [`ContactStepper`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteppingSettings {
    /// Time step `Δt > 0`, s.
    pub dt: f64,
    /// Coulomb friction coefficient `μ ≥ 0`.
    pub friction: f64,
    /// Fraction `β ∈ [0, 1]` of a penetration (or bilateral position error) removed per step.
    pub stabilization: f64,
    /// Most Gauss–Seidel sweeps per step (≥ 1).
    pub max_iter: usize,
    /// Relative change of the impulses that ends the sweeps (> 0).
    pub tolerance: f64,
}

impl Default for SteppingSettings {
    /// `Δt = 1 ms`, `μ = 0.8`, `β = 0.2`, 500 sweeps, tolerance 1e-10.
    fn default() -> Self {
        Self {
            dt: 1e-3,
            friction: 0.8,
            stabilization: 0.2,
            max_iter: 500,
            tolerance: 1e-10,
        }
    }
}

impl SteppingSettings {
    fn check(&self) -> Result<(), ConstraintError> {
        let bad = |field, value, expected| {
            Err(ConstraintError::BadValue {
                constraint: "stepping".into(),
                field,
                value,
                expected,
            })
        };
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt", self.dt, "finite and > 0");
        }
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return bad("friction", self.friction, "finite and >= 0");
        }
        if !(self.stabilization.is_finite() && (0.0..=1.0).contains(&self.stabilization)) {
            return bad("stabilization", self.stabilization, "in [0, 1]");
        }
        if self.max_iter == 0 {
            return bad("max_iter", 0.0, ">= 1");
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return bad("tolerance", self.tolerance, "finite and > 0");
        }
        Ok(())
    }
}

/// What a contact point did in the last step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PointState {
    /// World position at the start of the step, m.
    pub position: Vector3<f64>,
    /// Signed distance to the ground at the start of the step, m.
    pub distance: f64,
    /// Whether the point took part in the contact problem.
    pub active: bool,
    /// Contact force `Λ/Δt` on the robot, world axes, N.
    pub force: Vector3<f64>,
    /// Velocity after the step, world axes, m/s.
    pub velocity: Vector3<f64>,
}

/// A contact point's quantities of one step, fixed during the sweeps: its Delassus block
/// `D_c` in the contact frame `[t₁ t₂ n]`, the largest eigenvalue of its tangential 2 × 2 block
/// (the tangential step is `1/λ_max`: the fixed points of `Λ_t = P(Λ_t − ρ v_t)` are exactly
/// the maximal-dissipation ones, `v_t` against `Λ_t` on the cone's edge, which a 2 × 2 inverse
/// would bend) and the normal velocity target `b`.
#[derive(Clone, Copy, Debug, Default)]
struct PointBlock {
    dc: Matrix3<f64>,
    lmax: f64,
    b: f64,
}

/// Convergence of one step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct StepReport {
    /// Gauss–Seidel sweeps.
    pub iterations: usize,
    /// Largest impulse change of the last sweep, relative to `max(1, max|Λ|)`.
    pub residual: f64,
    /// Whether the tolerance was reached.
    pub converged: bool,
}

/// A time stepper for one model with ground contacts and bilateral constraints (module
/// documentation). Allocates its buffers once.
pub struct ContactStepper {
    ground: Ground,
    frame: Matrix3<f64>,
    settings: SteppingSettings,
    /// Point contacts first (3 rows each, world-aligned), then the bilateral constraints.
    set: ConstraintSet,
    points: usize,
    dynamics: ConstrainedDynamics,
    impulses: DVector<f64>,
    velocity: DVector<f64>,
    bilateral_factors: Vec<DMatrix<f64>>,
    states: Vec<PointState>,
    blocks: Vec<PointBlock>,
    damping: DVector<f64>,
}

impl ContactStepper {
    /// A stepper for `points` on `ground` and the bilateral constraints `bilateral` of
    /// `model`; names are checked as [`ConstraintSet::new`] does.
    pub fn new(
        model: &Model,
        points: &[ContactPoint],
        ground: Ground,
        bilateral: &[ConstraintSpec],
        settings: SteppingSettings,
    ) -> Result<Self, ConstraintError> {
        settings.check()?;
        let n = ground.normal;
        if !(n.iter().all(|v| v.is_finite())
            && (n.norm() - 1.0).abs() < 1e-9
            && ground.offset.is_finite())
        {
            return Err(ConstraintError::BadValue {
                constraint: "ground".into(),
                field: "normal",
                value: n.norm(),
                expected: "a finite unit vector with a finite offset",
            });
        }
        let mut specs: Vec<ConstraintSpec> = points
            .iter()
            .enumerate()
            .map(|(k, p)| ConstraintSpec {
                name: Some(format!("contact {k} ({})", p.frame)),
                kind: ConstraintKind::Point,
                frame1: p.frame.clone(),
                placement1: Transform::new(nalgebra::Matrix3::identity(), p.offset),
                frame2: None,
                placement2: None,
                reference: JacobianConvention::WorldAligned,
                kp: 0.0,
                kd: 0.0,
            })
            .collect();
        if let Some(bad) = points
            .iter()
            .find(|p| !p.offset.iter().all(|v| v.is_finite()))
        {
            return Err(ConstraintError::BadValue {
                constraint: bad.frame.clone(),
                field: "offset",
                value: f64::NAN,
                expected: "finite",
            });
        }
        specs.extend(bilateral.iter().cloned());
        let set = ConstraintSet::new(model, &specs)?;
        let dynamics = ConstrainedDynamics::new(model, &set);
        let bilateral_factors = set.constraints()[points.len()..]
            .iter()
            .map(|c| DMatrix::zeros(c.dim(), c.dim()))
            .collect();
        Ok(Self {
            ground,
            frame: ground.frame(),
            settings,
            points: points.len(),
            dynamics,
            impulses: DVector::zeros(set.rows()),
            velocity: DVector::zeros(set.rows()),
            bilateral_factors,
            states: vec![PointState::default(); points.len()],
            blocks: vec![PointBlock::default(); points.len()],
            damping: DVector::zeros(model.nv()),
            set,
        })
    }

    /// The contact points' states of the last step.
    pub fn points(&self) -> &[PointState] {
        &self.states
    }

    /// Sets the implicit joint damping `B` (diagonal, ≥ 0, N·m·s/rad or N·s/m per
    /// coordinate): each step uses `M + B` in place of `M`, i.e. adds the torque `−B q̇⁺/Δt`
    /// at the velocity after the step. A PD controller `τ = K_p e − K_d q̇` is stable at any
    /// gain when given as `B = Δt (K_d + Δt K_p)` with `τ = K_p e − (K_d + Δt K_p) q̇`
    /// passed to [`ContactStepper::step`] (the implicit PD of MuJoCo and Drake).
    pub fn set_implicit_damping(&mut self, damping: &[f64]) -> Result<(), ConstraintError> {
        if damping.len() != self.damping.len() {
            return Err(urdyn_model::InputError::Length {
                name: "damping",
                got: damping.len(),
                expected: self.damping.len(),
            }
            .into());
        }
        if let Some(&b) = damping.iter().find(|b| !(b.is_finite() && **b >= 0.0)) {
            return Err(ConstraintError::BadValue {
                constraint: "stepping".into(),
                field: "damping",
                value: b,
                expected: "finite and >= 0",
            });
        }
        self.damping.copy_from_slice(damping);
        Ok(())
    }

    /// The ground plane.
    pub fn ground(&self) -> &Ground {
        &self.ground
    }

    /// The settings.
    pub fn settings(&self) -> &SteppingSettings {
        &self.settings
    }

    /// The constraint set (points first, then the bilateral constraints).
    pub fn constraint_set(&self) -> &ConstraintSet {
        &self.set
    }

    /// One step from `(q, q̇)` under `τ` into `(q_next, qd_next)`.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        model: &Model,
        data: &mut Data,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
        q_next: &mut [f64],
        qd_next: &mut [f64],
    ) -> Result<StepReport, ConstraintError> {
        self.dynamics.check_set(model, &self.set)?;
        model.check_velocity("tau", tau)?;
        let dt = self.settings.dt;
        let cd = &mut self.dynamics;
        cd.kin.compute(model, data, &self.set, q, Some(qd))?;
        crate::mass_matrix(model, data, q)?;
        crate::nonlinear_effects(model, data, q, qd)?;
        cd.factor_mass(model, data, Some(&self.damping))?;
        let nv = model.nv();
        // Free velocity q̇ + Δt M⁻¹(τ − h).
        for r in 0..nv {
            cd.free[r] = tau[r] - data.nle[r];
        }
        let mut free = std::mem::take(&mut cd.free);
        cd.solve_mass(free.as_mut_slice());
        cd.free = free;
        for r in 0..nv {
            cd.free[r] = qd[r] + dt * cd.free[r];
        }
        // Contact-space free velocity c = J q̇_free.
        cd.kin.jacobian.mul_to(&cd.free, &mut self.velocity);
        let beta = self.settings.stabilization;
        // Point states and targets.
        for k in 0..self.points {
            let c = &self.set.constraints()[k];
            let (body, x) = c.frame1();
            let p = (data.world_x_body[body] * *x).translation;
            let phi = self.ground.distance(&p);
            let active = phi <= ACTIVE_DISTANCE;
            self.states[k] = PointState {
                position: p,
                distance: phi,
                active,
                ..Default::default()
            };
            if !active {
                for d in 0..3 {
                    self.impulses[3 * k + d] = 0.0;
                }
                continue;
            }
            // The point's Delassus block in the contact frame, once per step.
            let r0 = c.row();
            let dw = Matrix3::from_fn(|i, j| cd.delassus[(r0 + i, r0 + j)]);
            let dc = self.frame.transpose() * dw * self.frame;
            let (a, b, d) = (dc[(0, 0)], 0.5 * (dc[(0, 1)] + dc[(1, 0)]), dc[(1, 1)]);
            self.blocks[k] = PointBlock {
                dc,
                lmax: 0.5 * (a + d) + (0.25 * (a - d) * (a - d) + b * b).sqrt(),
                b: if phi >= 0.0 {
                    -phi / dt
                } else {
                    -beta * phi / dt
                },
            };
        }
        // Bilateral blocks D_cc.
        for (b, c) in self.set.constraints()[self.points..].iter().enumerate() {
            let (r0, d) = (c.row(), c.dim());
            let f = &mut self.bilateral_factors[b];
            let scale = (0..d).fold(0.0f64, |a, i| a.max(cd.delassus[(r0 + i, r0 + i)]));
            for i in 0..d {
                for j in 0..d {
                    f[(i, j)] = cd.delassus[(r0 + i, r0 + j)];
                }
                // Constraint-force mixing: a row that cannot move (a planar loop's
                // out-of-plane row) gets a regular pivot and a zero impulse.
                f[(i, i)] += BILATERAL_REGULARIZATION * scale.max(f64::MIN_POSITIVE);
            }
            if let Err((row, pivot)) = factor_checked(f) {
                return Err(ConstraintError::Redundant {
                    constraint: c.name().to_string(),
                    row: r0 + row,
                    pivot,
                });
            }
        }
        let (mu, frame) = (self.settings.friction, self.frame);
        let m = self.set.rows();
        let mut report = StepReport::default();
        let mut current = [0.0; 6];
        for sweep in 1..=self.settings.max_iter {
            let mut change = 0.0f64;
            let mut largest = 1.0f64;
            for k in 0..self.set.constraints().len() {
                let c = &self.set.constraints()[k];
                let (r0, d) = (c.row(), c.dim());
                if k < self.points && !self.states[k].active {
                    continue;
                }
                // Velocity of these rows at the current impulses.
                for (i, cur) in current.iter_mut().enumerate().take(d) {
                    let mut s = self.velocity[r0 + i];
                    for j in 0..m {
                        s += cd.delassus[(r0 + i, j)] * self.impulses[j];
                    }
                    *cur = s;
                }
                if k < self.points {
                    // Contact frame: t₁, t₂, n.
                    let v = frame.transpose() * Vector3::new(current[0], current[1], current[2]);
                    let old = Vector3::new(
                        self.impulses[r0],
                        self.impulses[r0 + 1],
                        self.impulses[r0 + 2],
                    );
                    let mut l = frame.transpose() * old;
                    let PointBlock { dc, lmax, b } = self.blocks[k];
                    let mut vc = v;
                    let ln = (l.z - (v.z - b) / dc[(2, 2)]).max(0.0);
                    vc += dc.column(2) * (ln - l.z);
                    l.z = ln;
                    // Tangential step with the scalar 1/λ_max(D_tt) (see `PointBlock`).
                    let vt = Vector2::new(vc.x, vc.y);
                    let mut lt = Vector2::new(l.x, l.y);
                    if lmax > 0.0 {
                        lt -= vt / lmax;
                    }
                    let cap = mu * l.z;
                    let norm = lt.norm();
                    if norm > cap {
                        lt *= if norm > 0.0 { cap / norm } else { 0.0 };
                    }
                    l.x = lt.x;
                    l.y = lt.y;
                    let new = frame * l;
                    for i in 0..3 {
                        change = change.max((new[i] - old[i]).abs());
                        largest = largest.max(new[i].abs());
                        self.impulses[r0 + i] = new[i];
                    }
                } else {
                    // Bilateral: D_cc δ = −(v + (β/Δt) e_p).
                    let f = &self.bilateral_factors[k - self.points];
                    let mut delta = [0.0; 6];
                    for i in 0..d {
                        delta[i] = -(current[i] + beta / dt * cd.kin.position_error[r0 + i]);
                    }
                    solve_factored(f, &mut delta[..d]);
                    for i in 0..d {
                        self.impulses[r0 + i] += delta[i];
                        change = change.max(delta[i].abs());
                        largest = largest.max(self.impulses[r0 + i].abs());
                    }
                }
            }
            report.iterations = sweep;
            report.residual = change / largest;
            if !report.residual.is_finite() {
                return Err(ConstraintError::NotConverged {
                    iterations: sweep,
                    residual: report.residual,
                    tolerance: self.settings.tolerance,
                });
            }
            if report.residual <= self.settings.tolerance {
                report.converged = true;
                break;
            }
        }
        // q̇⁺ = q̇_free + Y Λ, q⁺ = q ⊕ Δt q̇⁺.
        let mut dv = std::mem::take(&mut cd.qdd);
        cd.minv_jt_times(&self.impulses, &mut dv);
        cd.qdd = dv;
        for r in 0..nv {
            qd_next[r] = cd.free[r] + cd.qdd[r];
        }
        model.integrate(q, qd_next, dt, q_next)?;
        for k in 0..self.points {
            let r0 = 3 * k;
            let mut v = Vector3::zeros();
            for i in 0..3 {
                let mut s = self.velocity[r0 + i];
                for j in 0..m {
                    s += cd.delassus[(r0 + i, j)] * self.impulses[j];
                }
                v[i] = s;
            }
            let st = &mut self.states[k];
            st.velocity = v;
            st.force = Vector3::new(
                self.impulses[r0],
                self.impulses[r0 + 1],
                self.impulses[r0 + 2],
            ) / dt;
        }
        Ok(report)
    }
}
