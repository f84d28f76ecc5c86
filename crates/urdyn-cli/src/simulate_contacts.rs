//! The constraint side of `urdyn simulate`: ground contacts (`--contacts`, `--ground`,
//! `--friction`), bilateral constraints (`--constraints`), the PD posture controller (`--pd`),
//! their CSV columns, plot series and summary (penetration, slip, energy).

use crate::error::CliError;
use crate::simulate::SimulateArgs;
use urdyn::{
    ConstrainedDynamics, ConstraintSet, ContactPoint, ContactStepper, Data, Ground, Model,
    ProximalSettings, SteppingSettings, Vector3,
};

/// Bilateral constraints integrated at the acceleration level (no ground).
pub struct Bilateral {
    pub set: ConstraintSet,
    pub settings: ProximalSettings,
    pub dynamics: ConstrainedDynamics,
}

/// Everything `simulate` needs besides plain forward dynamics.
pub struct Setup {
    stepper: Option<ContactStepper>,
    bilateral: Option<Bilateral>,
    names: Vec<String>,
    pd: Option<(f64, f64, Vec<f64>)>,
    err: Vec<f64>,
    max_penetration: f64,
    slip: Vec<f64>,
    max_iterations: usize,
    unconverged: usize,
    steps: usize,
    peak_force: f64,
}

/// Parses `FRAME` or `FRAME@X:Y:Z`.
fn parse_point(item: &str) -> Result<ContactPoint, CliError> {
    let (frame, offset) = match item.split_once('@') {
        None => (item, Vector3::zeros()),
        Some((f, xyz)) => {
            let v: Vec<f64> = xyz
                .split(':')
                .map(|t| t.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| {
                    CliError::new(format!(
                        "--contacts: '{item}': the point after @ must be X:Y:Z (three numbers, m)"
                    ))
                })?;
            if v.len() != 3 || v.iter().any(|x| !x.is_finite()) {
                return Err(CliError::new(format!(
                    "--contacts: '{item}': the point after @ must be three finite numbers X:Y:Z"
                )));
            }
            (f, Vector3::new(v[0], v[1], v[2]))
        }
    };
    if frame.trim().is_empty() {
        return Err(CliError::new(format!(
            "--contacts: '{item}' names no frame"
        )));
    }
    Ok(ContactPoint {
        frame: frame.trim().to_string(),
        offset,
    })
}

/// Parses `z=H` or `z=H,slope=DEG`.
pub fn parse_ground(s: &str) -> Result<Ground, CliError> {
    let bad = || {
        CliError::new(format!("--ground '{s}': expected z=H or z=H,slope=DEG"))
            .hint("e.g. --ground z=0 or --ground z=0,slope=10")
    };
    let (mut z, mut slope) = (None, 0.0);
    for part in s.split(',') {
        let (k, v) = part.split_once('=').ok_or_else(bad)?;
        let v: f64 = v.trim().parse().map_err(|_| bad())?;
        if !v.is_finite() {
            return Err(bad());
        }
        match k.trim() {
            "z" if z.is_none() => z = Some(v),
            "slope" if (-89.0..=89.0).contains(&v) => slope = v,
            "slope" => {
                return Err(CliError::new(format!(
                    "--ground: slope {v} degrees is not within ±89"
                )));
            }
            _ => return Err(bad()),
        }
    }
    let z = z.ok_or_else(bad)?;
    Ok(Ground::sloped(z, slope.to_radians()))
}

impl Setup {
    /// From the arguments; may raise a floating base in `q` so that no contact point starts
    /// inside the ground (said on standard error).
    pub fn new(model: &Model, args: &SimulateArgs, q: &mut [f64]) -> Result<Self, CliError> {
        if !(args.friction.is_finite() && args.friction >= 0.0) {
            return Err(CliError::new(format!(
                "--friction {} must be a finite number >= 0",
                args.friction
            )));
        }
        let (bilateral_specs, proximal) = match &args.constraints {
            Some(f) => {
                let (specs, settings) = crate::constraints::read_file(f)?;
                (specs, settings)
            }
            None => (Vec::new(), ProximalSettings::default()),
        };
        let mut stepper = None;
        let mut bilateral = None;
        let mut names = Vec::new();
        if let (Some(list), Some(g)) = (&args.contacts, &args.ground) {
            if args.integrator == Some(crate::simulate::Integrator::Rk4) {
                return Err(CliError::new(
                    "--integrator rk4 with --contacts: ground contacts use the velocity-level semi-implicit scheme",
                )
                .hint("leave --integrator out (or give semi-implicit)"));
            }
            let ground = parse_ground(g)?;
            let points: Vec<ContactPoint> = list
                .split(',')
                .filter(|t| !t.trim().is_empty())
                .map(parse_point)
                .collect::<Result<_, _>>()?;
            if points.is_empty() {
                return Err(CliError::new("--contacts lists no point"));
            }
            names = list
                .split(',')
                .filter(|t| !t.trim().is_empty())
                .map(|t| t.trim().to_string())
                .collect();
            if let Some(dup) = names
                .iter()
                .enumerate()
                .find(|(i, n)| names[..*i].contains(n))
            {
                return Err(CliError::new(format!(
                    "--contacts: '{}' is listed twice",
                    dup.1
                )));
            }
            let settings = SteppingSettings {
                dt: args.dt,
                friction: args.friction,
                ..Default::default()
            };
            let s = ContactStepper::new(model, &points, ground, &bilateral_specs, settings)
                .map_err(|e| {
                    let e2 = CliError::new(format!("--contacts: {e}"));
                    if matches!(e, urdyn::ConstraintError::UnknownFrame { .. }) {
                        e2.hint("`urdyn inspect ROBOT.urdf` lists the frames")
                    } else {
                        e2
                    }
                })?;
            lift_base(model, &s, &ground, q)?;
            stepper = Some(s);
        } else if !bilateral_specs.is_empty() {
            let what = args
                .constraints
                .as_ref()
                .map(|p| p.display().to_string())
                .unwrap_or_default();
            let set = crate::constraints::set(&what, model, &bilateral_specs)?;
            bilateral = Some(Bilateral {
                dynamics: ConstrainedDynamics::new(model, &set),
                set,
                settings: proximal,
            });
        }
        let pd = match &args.pd {
            None => None,
            Some(text) => {
                let v = crate::state::parse_numbers(text)
                    .map_err(|e| CliError::new(format!("--pd: {e}")))?;
                if v.len() != 2 || v.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
                    return Err(CliError::new(format!(
                        "--pd '{text}': expected KP,KD, two finite numbers >= 0"
                    )));
                }
                Some((v[0], v[1], q.to_vec()))
            }
        };
        if let (Some(s), Some((kp, kd, _))) = (stepper.as_mut(), &pd) {
            let skip = base_dofs(model);
            let b: Vec<f64> = (0..model.nv())
                .map(|k| {
                    if k < skip {
                        0.0
                    } else {
                        args.dt * (kd + args.dt * kp)
                    }
                })
                .collect();
            s.set_implicit_damping(&b)
                .map_err(|e| CliError::new(format!("--pd: {e}")))?;
        }
        let n = names.len();
        Ok(Self {
            stepper,
            bilateral,
            names,
            pd,
            err: vec![0.0; model.nv()],
            max_penetration: 0.0,
            slip: vec![0.0; n],
            max_iterations: 0,
            unconverged: 0,
            steps: 0,
            peak_force: 0.0,
        })
    }

    /// Whether the run uses the contact time stepper.
    pub fn stepping(&self) -> bool {
        self.stepper.is_some()
    }

    /// The bilateral constraints integrated at the acceleration level.
    pub fn bilateral(&mut self) -> Option<&mut Bilateral> {
        self.bilateral.as_mut()
    }

    /// The same, shared.
    pub fn bilateral_ref(&self) -> Option<&Bilateral> {
        self.bilateral.as_ref()
    }

    /// The contact points' names as given.
    pub fn point_names(&self) -> Vec<String> {
        self.names.clone()
    }

    /// `tau_cmd` plus the PD posture torques into `out`.
    pub fn torque(
        &mut self,
        model: &Model,
        q: &[f64],
        v: &[f64],
        tau_cmd: &[f64],
        out: &mut [f64],
    ) -> Result<(), CliError> {
        out.copy_from_slice(tau_cmd);
        if let Some((kp, kd, reference)) = &self.pd {
            model.difference(q, reference, &mut self.err)?;
            let skip = base_dofs(model);
            // With the contact stepper the PD is implicit (stable at any gain): the stepper
            // uses M + Δt (KD + Δt KP) and the torque KP e − (KD + Δt KP) q̇.
            let extra = match &self.stepper {
                Some(s) => s.settings().dt * kp,
                None => 0.0,
            };
            for k in skip..model.nv() {
                out[k] += kp * self.err[k] - (kd + extra) * v[k];
            }
        }
        Ok(())
    }

    /// One contact step; records penetration, slip, forces.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        model: &Model,
        data: &mut Data,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        q_next: &mut [f64],
        v_next: &mut [f64],
        t: f64,
    ) -> Result<(), CliError> {
        let Some(s) = self.stepper.as_mut() else {
            return Ok(());
        };
        let report = s
            .step(model, data, q, v, tau, q_next, v_next)
            .map_err(|e| CliError::new(format!("contact step at t = {t} s: {e}")))?;
        self.steps += 1;
        self.max_iterations = self.max_iterations.max(report.iterations);
        if !report.converged {
            self.unconverged += 1;
        }
        let dt = s.settings().dt;
        let normal = s.ground().normal;
        for (k, p) in s.points().iter().enumerate() {
            self.max_penetration = self.max_penetration.max(-p.distance);
            if p.active {
                let fn_ = p.force.dot(&normal);
                self.peak_force = self.peak_force.max(fn_);
                let vn = p.velocity.dot(&normal);
                let vt = (p.velocity - normal * vn).norm();
                if fn_ > 0.0 {
                    self.slip[k] += vt * dt;
                }
            }
        }
        Ok(())
    }

    fn normal(&self) -> Vector3<f64> {
        self.stepper
            .as_ref()
            .map_or(Vector3::z(), |s| s.ground().normal)
    }

    /// The CSV columns of the contact points: force (world axes) and distance.
    pub fn csv_columns(&self) -> Vec<String> {
        self.names
            .iter()
            .flat_map(|n| {
                [
                    format!("fx_{n} [N]"),
                    format!("fy_{n} [N]"),
                    format!("fz_{n} [N]"),
                    format!("distance_{n} [m]"),
                ]
            })
            .collect()
    }

    /// This sample's CSV fields (`,…`), after the last step.
    pub fn csv_fields(&self, buf: &mut String) {
        use std::fmt::Write as _;
        if let Some(s) = &self.stepper {
            for p in s.points() {
                let _ = write!(
                    buf,
                    ",{},{},{},{}",
                    p.force.x, p.force.y, p.force.z, p.distance
                );
            }
        }
    }

    /// The first contact quantity of the last step that is not finite, named (`fz_FL_FOOT`).
    pub fn non_finite(&self) -> Option<String> {
        let s = self.stepper.as_ref()?;
        // Checked every step: the column names are made only for a value that fails.
        let k = s
            .points()
            .iter()
            .flat_map(|p| [p.force.x, p.force.y, p.force.z, p.distance])
            .position(|x| !x.is_finite())?;
        self.csv_columns().into_iter().nth(k)
    }

    /// The normal contact force of every point in the last step, N.
    pub fn normal_forces(&self) -> Vec<f64> {
        let n = self.normal();
        self.stepper.as_ref().map_or(Vec::new(), |s| {
            s.points().iter().map(|p| p.force.dot(&n)).collect()
        })
    }

    /// Summary lines.
    pub fn summary(&self, e0: f64, e_end: f64) -> Vec<String> {
        let mut out = Vec::new();
        if let Some(s) = &self.stepper {
            let slip = self.slip.iter().copied().fold(0.0f64, f64::max);
            out.push(format!(
                "ground contacts ({} points, friction {}): max penetration {:.3e} m, max slip {:.3e} m, peak normal force {:.3} N",
                self.names.len(),
                s.settings().friction,
                self.max_penetration.max(0.0),
                slip,
                self.peak_force
            ));
            out.push(format!(
                "contact solver: projected Gauss-Seidel, at most {} sweeps per step ({} of {} steps stopped at the limit of {})",
                self.max_iterations,
                self.unconverged,
                self.steps,
                s.settings().max_iter
            ));
        }
        if self.stepper.is_some() || self.bilateral.is_some() {
            out.push(format!(
                "energy: E(0) = {e0:.6} J, E(end) = {e_end:.6} J (contacts and constraints do work: no drift figure)"
            ));
        }
        out
    }
}

/// The velocity coordinates of a floating base (the first joint's), which the PD leaves
/// free; 0 for a fixed base.
fn base_dofs(model: &Model) -> usize {
    if model.floating_base() {
        model.joints()[model.coordinate_bodies()[0]].nv()
    } else {
        0
    }
}

/// Raises a floating base so that the lowest contact point starts on the ground.
fn lift_base(
    model: &Model,
    s: &ContactStepper,
    ground: &Ground,
    q: &mut [f64],
) -> Result<(), CliError> {
    if !model.floating_base() {
        return Ok(());
    }
    let mut data = Data::kinematic(model);
    urdyn::forward_kinematics(model, &mut data, q)?;
    let lowest = s
        .constraint_set()
        .constraints()
        .iter()
        .take(s.points().len())
        .map(|c| {
            let (body, x) = c.frame1();
            ground.distance(&(data.world_x_body()[body] * *x).translation)
        })
        .fold(f64::INFINITY, f64::min);
    if lowest < 0.0 {
        let root = &model.joints()[model.coordinate_bodies()[0]];
        let iq = root.idx_q();
        for k in 0..3 {
            q[iq + k] -= lowest * ground.normal[k];
        }
        errln!(
            "note: the floating base was raised by {:.6} m so that the lowest contact point starts on the ground",
            -lowest
        );
    }
    Ok(())
}
