//! `urdyn simulate`: forward-dynamics (ABA) integration, CSV trajectory, energy drift, plot;
//! with `--constraints`, constrained forward dynamics (loop closures); with `--contacts` and
//! `--ground`, velocity-level time stepping with frictional ground contacts
//! (`urdyn::contact_stepping`).

use crate::error::CliError;
use crate::load::ModelArgs;
use crate::state::{Space, parse_numbers, parse_vector};
use clap::{Args, ValueEnum};
use plotters::prelude::*;
use std::io::IsTerminal;
use urdyn::{Data, Model};

/// Integration scheme.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Integrator {
    /// Classical 4th-order Runge–Kutta on the configuration manifold.
    Rk4,
    /// Semi-implicit (symplectic) Euler: v ← v + h q̈(q, v); q ← q ⊕ h v.
    SemiImplicit,
}

/// Integrate the forward dynamics and write the trajectory.
#[derive(Args, Debug)]
#[command(
    after_help = "The CSV has columns t, the joint positions (q_<joint>), velocities (qd_<joint>), kinetic,\npotential, total energy, each header naming its SI unit (`t [s]`, `q_elbow [rad]`, `qd_slider [m/s]`,\n`kinetic [J]`; quaternion components `[1]`). A passive run (no --tau, no --tau-file) reports the energy drift.\nLimits: --duration must be a whole number of --dt steps, at most 100000000 steps; --every >= 1;\nthe plot keeps at most 100000 points (every k-th sample); a --tau-file is a regular file of at\nmost 256 MiB. The CSV and the plot must be different files, neither the URDF nor the tau file.\n\nExamples:\n  urdyn simulate robots/planar_2r.urdf --q0 0.3,0 --duration 5 --dt 1e-3 --output traj.csv --plot traj.svg\n  urdyn simulate robots/planar_3r.urdf --q0 0,0,0 --tau-file torques.csv --duration 2 --dt 1e-3\n  urdyn simulate robots/four_bar.urdf --constraints robots/four_bar.constraints.json --duration 2 --dt 1e-3\n  urdyn simulate solo12.urdf --floating-base --contacts FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT --ground z=0 --pd 5,0.2 --duration 2 --dt 1e-3\n\nWith --contacts/--ground: velocity-level semi-implicit Euler with unilateral Coulomb contacts solved by\nprojected Gauss-Seidel (at most 500 sweeps a step, tolerance 1e-10; docs/constraints.md); the CSV adds\nfx_/fy_/fz_<point> [N] (world axes) and distance_<point> [m] per contact point, the summary the largest\npenetration and slip, --plot the normal contact forces. A floating base starting with a point below the\nground is raised onto it. With --constraints (and no ground): constrained forward dynamics in the\nchosen integrator. Limits: at most 1024 constraint rows (3 per contact point)."
)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Initial configuration (model order or NAME=VALUE) [default: neutral].
    #[arg(long, allow_hyphen_values = true)]
    pub q0: Option<String>,
    /// Initial velocity [default: 0].
    #[arg(long, allow_hyphen_values = true)]
    pub qd0: Option<String>,
    /// Constant joint torques [default: 0].
    #[arg(long, allow_hyphen_values = true, conflicts_with = "tau_file")]
    pub tau: Option<String>,
    /// Torques over time: CSV rows `t,tau1,…` (a first line with a non-numeric token is a
    /// header), each row applied from its time stamp until the next (zero-order hold); zero
    /// before the first time stamp.
    #[arg(long)]
    pub tau_file: Option<std::path::PathBuf>,
    /// Simulated duration, s.
    #[arg(long)]
    pub duration: f64,
    /// Time step, s.
    #[arg(long)]
    pub dt: f64,
    /// Integrator [default: rk4; semi-implicit, the only one, with --contacts].
    #[arg(long, value_enum)]
    pub integrator: Option<Integrator>,
    /// Ground contact points: comma-separated FRAME or FRAME@X:Y:Z (a point at X, Y, Z m in
    /// the frame), unilateral with Coulomb friction on the --ground plane.
    #[arg(long, requires = "ground")]
    pub contacts: Option<String>,
    /// The ground plane: z=H (horizontal at height H m) or z=H,slope=DEG (through (0, 0, H),
    /// its normal turned by DEG degrees about the world y axis).
    #[arg(long, requires = "contacts")]
    pub ground: Option<String>,
    /// Coulomb friction coefficient of the ground contacts (>= 0).
    #[arg(long, default_value_t = 0.8, allow_hyphen_values = true)]
    pub friction: f64,
    /// Bilateral constraints (loop closures, welds): a constraints file as for `urdyn eval`.
    #[arg(long)]
    pub constraints: Option<std::path::PathBuf>,
    /// A PD posture controller KP,KD (N·m/rad, N·m·s/rad; N/m, N·s/m for prismatic joints)
    /// holding the start configuration: τ += KP (q0 ⊖ q) − KD q̇ on every joint but a
    /// floating base, added to --tau / --tau-file.
    #[arg(long, allow_hyphen_values = true)]
    pub pd: Option<String>,
    /// Trajectory CSV (`-` = standard output) [default: no CSV].
    #[arg(long, short)]
    pub output: Option<String>,
    /// Write an SVG plot of joint angles and energy against time.
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
    /// Write every n-th step to the CSV and plot (n >= 1).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    pub every: u64,
}

/// Torque schedule.
enum Torque {
    Constant(Vec<f64>),
    /// Rows `(t, τ)` and the zero torque applied before the first.
    Table(Vec<(f64, Vec<f64>)>, Vec<f64>),
}

impl Torque {
    fn at(&self, t: f64) -> &[f64] {
        match self {
            Torque::Constant(v) => v,
            Torque::Table(rows, zero) => {
                let k = rows.partition_point(|(rt, _)| *rt <= t);
                if k == 0 { zero } else { &rows[k - 1].1 }
            }
        }
    }
}

/// Largest tau file read, bytes.
const MAX_TAU_FILE_BYTES: u64 = 256 << 20;
/// Most integration steps of one run.
const MAX_STEPS: f64 = 1e8;
/// Most points in the plot.
const MAX_PLOT_POINTS: usize = 100_000;

fn read_tau_file(path: &std::path::Path, nv: usize) -> Result<Torque, CliError> {
    let name = path.display();
    let meta =
        std::fs::metadata(path).map_err(|e| CliError::new(format!("cannot read {name}: {e}")))?;
    if !meta.is_file() {
        return Err(CliError::new(format!(
            "cannot read {name}: not a regular file (devices, fifos and directories are not read)"
        )));
    }
    if meta.len() > MAX_TAU_FILE_BYTES {
        return Err(CliError::new(format!(
            "{name}: {} bytes, more than the {MAX_TAU_FILE_BYTES}-byte limit of a tau file",
            meta.len()
        )));
    }
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("cannot read {name}: {e}")))?;
    Ok(Torque::Table(
        parse_tau_rows(&text, &name.to_string(), nv)?,
        vec![0.0; nv],
    ))
}

/// The rows `(t, τ)` of a tau file's text (`name` for messages): an optional header (a first
/// line none of whose fields is a number), then `t,τ₁,…,τ_nv` rows with non-decreasing t.
pub fn parse_tau_rows(text: &str, name: &str, nv: usize) -> Result<Vec<(f64, Vec<f64>)>, CliError> {
    let mut rows = Vec::new();
    let mut seen_line = false;
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        // A header: a first line none of whose fields is a number (`t,tau1,tau2`); a row such
        // as `0,1e-3,2e-3` is data, and a row with a typo is an error, not a header.
        if rows.is_empty()
            && !seen_line
            && line.split(',').all(|t| t.trim().parse::<f64>().is_err())
        {
            seen_line = true;
            continue;
        }
        seen_line = true;
        let v = parse_numbers(line)
            .map_err(|e| CliError::new(format!("{name} line {}: {e}", n + 1)))?;
        if v.len() != nv + 1 {
            return Err(CliError::new(format!(
                "{name} line {}: {} values, expected t plus {nv} torques",
                n + 1,
                v.len()
            )));
        }
        if rows
            .last()
            .is_some_and(|(t, _): &(f64, Vec<f64>)| v[0] < *t)
        {
            return Err(CliError::new(format!(
                "{name} line {}: times must not decrease",
                n + 1
            )));
        }
        rows.push((v[0], v[1..].to_vec()));
    }
    if rows.is_empty() {
        return Err(CliError::new(format!("{name}: no torque rows")));
    }
    Ok(rows)
}

/// One step of the chosen integrator; the new (q, v) in `s.q`, `s.v`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn step(
    model: &Model,
    data: &mut Data,
    integ: Integrator,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    h: f64,
    s: &mut Scratch,
    mut bilateral: Option<&mut crate::simulate_contacts::Bilateral>,
) -> Result<(), CliError> {
    // q̈ = FD(q, v, τ) into `out` (constrained with bilateral constraints).
    let mut fd = |data: &mut Data, q: &[f64], v: &[f64], out: &mut [f64]| -> Result<(), CliError> {
        if let Some(b) = bilateral.as_deref_mut() {
            b.dynamics
                .forward(model, data, &b.set, q, v, tau, &b.settings)
                .map_err(|e| CliError::new(format!("constrained forward dynamics failed: {e}")))?;
            out.copy_from_slice(b.dynamics.qdd().as_slice());
            return Ok(());
        }
        let a = urdyn::forward_dynamics(model, data, q, v, tau)
            .map_err(|e| CliError::new(format!("forward dynamics failed: {e}")))?;
        out.copy_from_slice(a.as_slice());
        Ok(())
    };
    let n = model.nv();
    match integ {
        Integrator::SemiImplicit => {
            fd(data, q, v, &mut s.a[0])?;
            for k in 0..n {
                s.v[k] = v[k] + h * s.a[0][k];
            }
            model.integrate(q, &s.v, h, &mut s.q)?;
        }
        Integrator::Rk4 => {
            // Stage k uses velocity s.vs[k-1] (v for the first) and writes s.a[k].
            let add = |out: &mut [f64], x: &[f64], y: &[f64], c: f64| {
                for k in 0..out.len() {
                    out[k] = x[k] + c * y[k];
                }
            };
            fd(data, q, v, &mut s.a[0])?;
            add(&mut s.vs[0], v, &s.a[0], h / 2.0);
            model.integrate(q, v, h / 2.0, &mut s.tmp)?;
            fd(data, &s.tmp, &s.vs[0], &mut s.a[1])?;
            add(&mut s.vs[1], v, &s.a[1], h / 2.0);
            model.integrate(q, &s.vs[0], h / 2.0, &mut s.tmp)?;
            fd(data, &s.tmp, &s.vs[1], &mut s.a[2])?;
            add(&mut s.vs[2], v, &s.a[2], h);
            model.integrate(q, &s.vs[1], h, &mut s.tmp)?;
            fd(data, &s.tmp, &s.vs[2], &mut s.a[3])?;
            let (a, vs) = (&s.a, &s.vs);
            for k in 0..n {
                s.v[k] = v[k] + h / 6.0 * (a[0][k] + 2.0 * a[1][k] + 2.0 * a[2][k] + a[3][k]);
                s.vavg[k] = (v[k] + 2.0 * vs[0][k] + 2.0 * vs[1][k] + vs[2][k]) / 6.0;
            }
            model.integrate(q, &s.vavg, h, &mut s.q)?;
        }
    }
    Ok(())
}

/// Integrator buffers, allocated once per run.
pub(crate) struct Scratch {
    pub(crate) q: Vec<f64>,
    pub(crate) v: Vec<f64>,
    tmp: Vec<f64>,
    a: [Vec<f64>; 4],
    vs: [Vec<f64>; 3],
    vavg: Vec<f64>,
}

impl Scratch {
    pub(crate) fn new(model: &Model) -> Scratch {
        Scratch {
            q: vec![0.0; model.nq()],
            v: vec![0.0; model.nv()],
            tmp: vec![0.0; model.nq()],
            a: std::array::from_fn(|_| vec![0.0; model.nv()]),
            vs: std::array::from_fn(|_| vec![0.0; model.nv()]),
            vavg: vec![0.0; model.nv()],
        }
    }
}

pub(crate) fn energy(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    v: &[f64],
) -> Result<(f64, f64), CliError> {
    Ok((
        urdyn::kinetic_energy(model, data, q, v)?,
        urdyn::potential_energy(model, data, q)?,
    ))
}

pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    if !(args.dt > 0.0 && args.dt.is_finite())
        || !(args.duration >= 0.0 && args.duration.is_finite())
    {
        return Err(CliError::new(
            "--dt must be positive and --duration non-negative (seconds)",
        ));
    }
    let ratio = args.duration / args.dt;
    if ratio > MAX_STEPS {
        return Err(CliError::new(format!(
            "--duration {} / --dt {} is {ratio:e} steps, more than the limit of {MAX_STEPS:e}",
            args.duration, args.dt
        )));
    }
    if (ratio - ratio.round()).abs() > 1e-9 * ratio.max(1.0) {
        return Err(CliError::new(format!(
            "--duration {} is not a whole number of --dt {} steps ({ratio} steps)",
            args.duration, args.dt
        ))
        .hint("choose a duration that is a multiple of the time step"));
    }
    // Outputs are checked (and opened) before the run: a bad path fails at once.
    let urdf = args.model.urdf.clone();
    let mut inputs: Vec<(&str, &std::path::Path)> = vec![("the URDF", urdf.as_path())];
    if let Some(t) = &args.tau_file {
        inputs.push(("--tau-file", t.as_path()));
    }
    if let (Some(o), Some(p)) = (&args.output, &args.plot)
        && o != "-"
        && (std::path::Path::new(o) == p.as_path()
            || std::fs::canonicalize(o)
                .ok()
                .is_some_and(|c| std::fs::canonicalize(p).ok() == Some(c)))
    {
        return Err(CliError::new(format!(
            "--output and --plot name the same file {o}"
        )));
    }
    let mut csv = match args.output.as_deref() {
        None => None,
        Some(o) => Some(crate::output::Output::open("--output", o, &inputs)?),
    };
    let plot_out = match &args.plot {
        None => None,
        Some(p) => {
            let p = p.to_string_lossy().into_owned();
            if let Some(o) = args.output.as_deref() {
                inputs.push(("--output", std::path::Path::new(o)));
            }
            Some(crate::output::Output::open("--plot", &p, &inputs)?)
        }
    };
    let model = args.model.load_dynamics()?.model;
    let mut q = parse_vector(&model, "--q0", args.q0.as_deref(), Space::Configuration)?;
    let contact = crate::simulate_contacts::Setup::new(&model, args, &mut q)?;
    let mut v = parse_vector(&model, "--qd0", args.qd0.as_deref(), Space::Velocity)?;
    let passive = args.tau.is_none() && args.tau_file.is_none() && args.pd.is_none();
    let torque = match &args.tau_file {
        Some(p) => read_tau_file(p, model.nv())?,
        None => Torque::Constant(parse_vector(
            &model,
            "--tau",
            args.tau.as_deref(),
            Space::Velocity,
        )?),
    };
    let steps = (args.duration / args.dt).round() as usize;
    let mut data = crate::load::dense_data(&model)?;
    let mut s = Scratch::new(&model);
    let labels = crate::dynamics::velocity_labels(&model);
    let mut csv_buf = String::new();
    if let Some(w) = csv.as_mut() {
        // Every column names its SI unit: `t [s]`, `q_joint1 [rad]`, `qd_slider [m/s]`, ….
        let qn = crate::dynamics::configuration_labels(&model)
            .into_iter()
            .zip(crate::dynamics::configuration_units(&model))
            .map(|(l, u)| format!("q_{l} [{u}]"));
        let vn = labels
            .iter()
            .zip(crate::dynamics::velocity_units(&model))
            .map(|(l, u)| format!("qd_{l} [{u}]"));
        let columns: Vec<String> = ["t [s]".to_string()]
            .into_iter()
            .chain(qn)
            .chain(vn)
            .chain(["kinetic [J]", "potential [J]", "total [J]"].map(String::from))
            .chain(contact.csv_columns())
            .collect();
        let header = crate::format::csv_record(columns.iter().map(String::as_str));
        w.put(format!("{header}\n").as_bytes())?;
    }
    let plot_every = ((steps as u64 / args.every) as usize / MAX_PLOT_POINTS + 1) as u64;
    let bar = if std::io::stderr().is_terminal() && steps >= 10_000 {
        indicatif::ProgressBar::new(steps as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let (t0, v0) = energy(&model, &mut data, &q, &v)?;
    let e0 = t0 + v0;
    let mut max_drift = 0.0f64;
    let mut series: Vec<(f64, Vec<f64>, f64)> = Vec::new();
    let mut contact = contact;
    let mut forces: Vec<(f64, Vec<f64>)> = Vec::new();
    let mut tau_total = vec![0.0; model.nv()];
    let integrator = args.integrator.unwrap_or(if contact.stepping() {
        Integrator::SemiImplicit
    } else {
        Integrator::Rk4
    });
    for n in 0..=steps {
        let t = n as f64 * args.dt;
        let (ke, pe) = energy(&model, &mut data, &q, &v)?;
        max_drift = max_drift.max((ke + pe - e0).abs());
        if let Some(k) = q.iter().chain(&v).position(|x| !x.is_finite()) {
            let name = if k < model.nq() {
                format!("q[{k}]")
            } else {
                format!("qd[{}] ({})", k - model.nq(), labels[k - model.nq()])
            };
            return Err(CliError::new(format!(
                "the state is not finite at step {n}, t = {t} s ({name}): the motion diverged or overflowed"
            ))
            .hint("reduce --dt, the torques or the initial velocity"));
        }
        // Everything written (CSV, plot, summary) is finite, or the run fails: the energies
        // of a finite state overflow for huge masses or heights, contact terms likewise.
        let energy_fault = [
            ("kinetic energy", ke),
            ("potential energy", pe),
            ("total energy", ke + pe),
        ]
        .into_iter()
        .find(|(_, x)| !x.is_finite())
        .map(|(what, x)| format!("the {what} is {x}"))
        .or_else(|| {
            contact
                .non_finite()
                .map(|c| format!("the contact quantity {c} is not finite"))
        });
        if let Some(fault) = energy_fault {
            return Err(CliError::new(format!(
                "{fault} at step {n}, t = {t} s: a result overflows (masses, positions or --ground this far from 0 are beyond f64)"
            ))
            .hint("check the URDF's masses and the initial state; express them in units that keep values far below 1e300"));
        }
        let sample = n as u64 % args.every == 0;
        if sample {
            if let Some(w) = csv.as_mut() {
                use std::fmt::Write as _;
                csv_buf.clear();
                write!(csv_buf, "{t}").unwrap();
                for x in q.iter().chain(&v) {
                    write!(csv_buf, ",{x}").unwrap();
                }
                write!(csv_buf, ",{ke},{pe},{}", ke + pe).unwrap();
                contact.csv_fields(&mut csv_buf);
                csv_buf.push('\n');
                w.put(csv_buf.as_bytes())?;
            }
            if plot_out.is_some() && (n as u64 / args.every) % plot_every == 0 {
                series.push((t, q.clone(), ke + pe));
                if contact.stepping() {
                    forces.push((t, contact.normal_forces()));
                }
            }
        }
        if n == steps {
            break;
        }
        let tau = torque.at(t);
        contact.torque(&model, &q, &v, tau, &mut tau_total)?;
        if contact.stepping() {
            contact.step(&model, &mut data, &q, &v, &tau_total, &mut s.q, &mut s.v, t)?;
        } else {
            step(
                &model,
                &mut data,
                integrator,
                &q,
                &v,
                &tau_total,
                args.dt,
                &mut s,
                contact.bilateral(),
            )?;
        }
        q.copy_from_slice(&s.q);
        v.copy_from_slice(&s.v);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let (ke, pe) = energy(&model, &mut data, &q, &v)?;
    // The plot is drawn before either output is put in place: a trajectory that cannot be
    // plotted leaves both files as they were.
    let svg = match &args.plot {
        Some(p) => {
            let mut svg = String::new();
            plot(&mut svg, &model, &series, &forces, &contact.point_names())
                .map_err(|e| CliError::new(format!("cannot draw {}: {e}", p.display())))?;
            Some(svg)
        }
        None => None,
    };
    if let Some(w) = csv {
        w.commit()?;
    }
    let summary = format!(
        "simulated '{}' for {} s ({} steps of {} s, {:?}); final energy {:.9} J",
        urdyn_urdf::one_line(model.name()),
        args.duration,
        steps,
        args.dt,
        integrator,
        ke + pe
    );
    let contact_summary = contact.summary(e0, ke + pe);
    // A relative drift needs a reference: E(0) = 0 (an arm at rest at the potential's zero)
    // has none, and dividing by its rounding residue would print 1e290.
    let relative = |e0: f64| {
        if e0.abs() > 1e-9 {
            format!("{:.3e} relative to E(0) = {e0:.6} J", max_drift / e0.abs())
        } else {
            format!("E(0) = {e0:.1e} J, so no relative figure")
        }
    };
    let drift = passive.then(|| {
        format!(
            "passive run: energy drift max |E(t) − E(0)| = {max_drift:.3e} J ({})",
            relative(e0)
        )
    });
    // Keep standard output clean when the CSV goes there.
    let drift = if contact.stepping() || contact.bilateral_ref().is_some() {
        // Contacts and constraints do work (and Baumgarte terms too): no drift figure.
        None
    } else {
        drift
    };
    if args.output.as_deref() == Some("-") {
        errln!("{summary}");
        if let Some(d) = &drift {
            errln!("{d}");
        }
        for l in &contact_summary {
            errln!("{l}");
        }
    } else {
        outln!("{summary}");
        if let Some(d) = &drift {
            outln!("{d}");
        }
        for l in &contact_summary {
            outln!("{l}");
        }
    }
    if let (Some(mut out), Some(svg)) = (plot_out, svg) {
        out.put(svg.as_bytes())?;
        out.commit()?;
    }
    Ok(())
}

fn plot(
    svg: &mut String,
    model: &Model,
    series: &[(f64, Vec<f64>, f64)],
    forces: &[(f64, Vec<f64>)],
    point_names: &[String],
) -> Result<(), Box<dyn std::error::Error>> {
    let height = if forces.is_empty() { 640 } else { 900 };
    let root = SVGBackend::with_string(svg, (900, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, rest) = root.split_vertically(400);
    let (bottom, force_area) = rest.split_vertically(240);
    let t_end = series.last().map_or(1.0, |s| s.0).max(1e-9);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (_, q, _) in series {
        for x in q {
            lo = lo.min(*x);
            hi = hi.max(*x);
        }
    }
    crate::draw::check_plot_range("the joint coordinates", lo, hi)?;
    if !(hi - lo > 1e-9 * lo.abs().max(hi.abs())) {
        (lo, hi) = (lo - 1.0 - 1e-9 * lo.abs(), lo + 1.0 + 1e-9 * lo.abs());
    }
    let pad = 0.05 * (hi - lo);
    let mut chart = ChartBuilder::on(&top)
        .caption(
            format!("{}: joint coordinates", model.name()),
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("q [rad or m]")
        .light_line_style(RGBColor(242, 242, 242))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    let names = model.coordinate_names();
    for k in 0..model.nq() {
        let color = Palette99::pick(k).to_rgba();
        let label = names.get(k).map_or(format!("q{k}"), |s| s.to_string());
        chart
            .draw_series(LineSeries::new(
                series.iter().map(|(t, q, _)| (*t, q[k])),
                color.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    // Energy as the drift E(t) − E(0), which is what a reader wants to judge.
    let e0 = series.first().map_or(0.0, |s| s.2);
    let (elo, ehi) = series.iter().fold((0.0f64, 0.0f64), |(a, b), s| {
        (a.min(s.2 - e0), b.max(s.2 - e0))
    });
    crate::draw::check_plot_range("the energy drift", elo, ehi)?;
    crate::draw::check_plot_range("the time", 0.0, t_end)?;
    let (elo, ehi) = if ehi - elo <= 0.0 {
        (-1e-12, 1e-12)
    } else {
        (elo, ehi)
    };
    let mut e = ChartBuilder::on(&bottom)
        .caption(
            format!("energy drift E(t) − E(0), E(0) = {e0:.6} J"),
            ("sans-serif", 18),
        )
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(90)
        .build_cartesian_2d(0.0..t_end, elo..ehi)?;
    e.configure_mesh()
        .x_desc("t [s]")
        .y_desc("ΔE [J]")
        .y_label_formatter(&|v| format!("{v:.1e}"))
        .light_line_style(RGBColor(242, 242, 242))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    e.draw_series(LineSeries::new(
        series.iter().map(|(t, _, en)| (*t, *en - e0)),
        BLUE.stroke_width(2),
    ))?;
    if !forces.is_empty() {
        let fmax = forces
            .iter()
            .flat_map(|(_, f)| f.iter().copied())
            .fold(0.0f64, f64::max);
        crate::draw::check_plot_range("the contact forces", 0.0, fmax)?;
        let fmax = if fmax > 0.0 { 1.05 * fmax } else { 1.0 };
        let mut c = ChartBuilder::on(&force_area)
            .caption("normal contact forces", ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..t_end, 0.0..fmax)?;
        c.configure_mesh()
            .x_desc("t [s]")
            .y_desc("f_n [N]")
            .light_line_style(RGBColor(242, 242, 242))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()?;
        for (k, name) in point_names.iter().enumerate() {
            let color = Palette99::pick(k).to_rgba();
            c.draw_series(LineSeries::new(
                forces.iter().map(|(t, f)| (*t, f[k])),
                color.stroke_width(2),
            ))?
            .label(name.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        }
        c.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
    }
    root.present()?;
    Ok(())
}
