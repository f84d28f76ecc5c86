//! `urdyn simulate`: forward-dynamics (ABA) integration, CSV trajectory, energy drift, plot.

use crate::error::CliError;
use crate::load::ModelArgs;
use crate::state::{Space, parse_numbers, parse_vector};
use clap::{Args, ValueEnum};
use plotters::prelude::*;
use std::io::{IsTerminal, Write};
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
    after_help = "The CSV has columns t, q…, qd…, kinetic, potential, total (SI units).\nA passive run (no --tau, no --tau-file) reports the energy drift.\n\nExamples:\n  urdyn simulate robots/planar_2r.urdf --q0 0.3,0 --duration 5 --dt 1e-3 --output traj.csv --plot traj.svg\n  urdyn simulate robots/planar_3r.urdf --q0 0,0,0 --tau-file torques.csv --duration 2 --dt 1e-3"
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
    /// Torques over time: CSV rows `t,tau1,…` (a header line is allowed), held constant
    /// between rows (zero-order hold).
    #[arg(long)]
    pub tau_file: Option<std::path::PathBuf>,
    /// Simulated duration, s.
    #[arg(long)]
    pub duration: f64,
    /// Time step, s.
    #[arg(long)]
    pub dt: f64,
    /// Integrator.
    #[arg(long, value_enum, default_value_t = Integrator::Rk4)]
    pub integrator: Integrator,
    /// Trajectory CSV (`-` = standard output) [default: no CSV].
    #[arg(long, short)]
    pub output: Option<String>,
    /// Write an SVG plot of joint angles and energy against time.
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
    /// Write every n-th step to the CSV and plot.
    #[arg(long, default_value_t = 1)]
    pub every: usize,
}

/// Torque schedule.
enum Torque {
    Constant(Vec<f64>),
    Table(Vec<(f64, Vec<f64>)>),
}

impl Torque {
    fn at(&self, t: f64) -> &[f64] {
        match self {
            Torque::Constant(v) => v,
            Torque::Table(rows) => {
                let k = rows.partition_point(|(rt, _)| *rt <= t).max(1);
                &rows[k - 1].1
            }
        }
    }
}

fn read_tau_file(path: &std::path::Path, nv: usize) -> Result<Torque, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("cannot read {}: {e}", path.display())))?;
    let mut rows = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.trim().is_empty() || (n == 0 && line.chars().any(|c| c.is_alphabetic())) {
            continue;
        }
        let v = parse_numbers(line)
            .map_err(|e| CliError::new(format!("{} line {}: {e}", path.display(), n + 1)))?;
        if v.len() != nv + 1 {
            return Err(CliError::new(format!(
                "{} line {}: {} values, expected t plus {nv} torques",
                path.display(),
                n + 1,
                v.len()
            )));
        }
        if rows
            .last()
            .is_some_and(|(t, _): &(f64, Vec<f64>)| v[0] < *t)
        {
            return Err(CliError::new(format!(
                "{} line {}: times must not decrease",
                path.display(),
                n + 1
            )));
        }
        rows.push((v[0], v[1..].to_vec()));
    }
    if rows.is_empty() {
        return Err(CliError::new(format!("{}: no torque rows", path.display())));
    }
    Ok(Torque::Table(rows))
}

/// One step of the chosen integrator; returns the new (q, v).
fn step(
    model: &Model,
    data: &mut Data,
    integ: Integrator,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    h: f64,
    s: &mut Scratch,
) -> Result<(), CliError> {
    // q̈ = FD(q, v, τ) into `out`.
    let fd = |data: &mut Data, q: &[f64], v: &[f64], out: &mut [f64]| -> Result<(), CliError> {
        let a = urdyn::forward_dynamics(model, data, q, v, tau)
            .map_err(|e| CliError::new(format!("forward dynamics failed: {e}")))?;
        out.copy_from_slice(a.as_slice());
        Ok(())
    };
    let n = model.nv;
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
struct Scratch {
    q: Vec<f64>,
    v: Vec<f64>,
    tmp: Vec<f64>,
    a: [Vec<f64>; 4],
    vs: [Vec<f64>; 3],
    vavg: Vec<f64>,
}

fn energy(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> Result<(f64, f64), CliError> {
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
    let model = args.model.load()?.model;
    let mut q = parse_vector(&model, "--q0", args.q0.as_deref(), Space::Configuration)?;
    let mut v = parse_vector(&model, "--qd0", args.qd0.as_deref(), Space::Velocity)?;
    let passive = args.tau.is_none() && args.tau_file.is_none();
    let torque = match &args.tau_file {
        Some(p) => read_tau_file(p, model.nv)?,
        None => Torque::Constant(parse_vector(
            &model,
            "--tau",
            args.tau.as_deref(),
            Space::Velocity,
        )?),
    };
    let steps = (args.duration / args.dt).round() as usize;
    let mut data = Data::new(&model);
    let mut s = Scratch {
        q: vec![0.0; model.nq],
        v: vec![0.0; model.nv],
        tmp: vec![0.0; model.nq],
        a: std::array::from_fn(|_| vec![0.0; model.nv]),
        vs: std::array::from_fn(|_| vec![0.0; model.nv]),
        vavg: vec![0.0; model.nv],
    };
    let mut csv: Option<Box<dyn Write>> = match args.output.as_deref() {
        None => None,
        Some("-") => Some(Box::new(std::io::stdout().lock())),
        Some(p) => Some(Box::new(std::io::BufWriter::new(
            std::fs::File::create(p)
                .map_err(|e| CliError::new(format!("cannot write {p}: {e}")))?,
        ))),
    };
    let labels = crate::dynamics::velocity_labels(&model);
    if let Some(w) = csv.as_mut() {
        let qn: Vec<String> = (0..model.nq).map(|k| format!("q{k}")).collect();
        let vn: Vec<String> = labels.iter().map(|l| format!("qd_{l}")).collect();
        writeln!(
            w,
            "t,{},{},kinetic,potential,total",
            qn.join(","),
            vn.join(",")
        )?;
    }
    let bar = if std::io::stderr().is_terminal() && steps >= 10_000 {
        indicatif::ProgressBar::new(steps as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let (t0, v0) = energy(&model, &mut data, &q, &v)?;
    let e0 = t0 + v0;
    let mut max_drift = 0.0f64;
    let mut series: Vec<(f64, Vec<f64>, f64)> = Vec::new();
    for n in 0..=steps {
        let t = n as f64 * args.dt;
        let (ke, pe) = energy(&model, &mut data, &q, &v)?;
        max_drift = max_drift.max((ke + pe - e0).abs());
        if n % args.every.max(1) == 0 {
            if let Some(w) = csv.as_mut() {
                let nums: Vec<String> = q.iter().chain(&v).map(|x| x.to_string()).collect();
                writeln!(w, "{t},{},{ke},{pe},{}", nums.join(","), ke + pe)?;
            }
            if args.plot.is_some() {
                series.push((t, q.clone(), ke + pe));
            }
        }
        if n == steps {
            break;
        }
        let tau = torque.at(t);
        step(
            &model,
            &mut data,
            args.integrator,
            &q,
            &v,
            &tau,
            args.dt,
            &mut s,
        )?;
        q.copy_from_slice(&s.q);
        v.copy_from_slice(&s.v);
        bar.inc(1);
    }
    bar.finish_and_clear();
    if let Some(w) = csv.as_mut() {
        w.flush()?;
    }
    let (ke, pe) = energy(&model, &mut data, &q, &v)?;
    let summary = format!(
        "simulated '{}' for {} s ({} steps of {} s, {:?}); final energy {:.9} J",
        model.name,
        args.duration,
        steps,
        args.dt,
        args.integrator,
        ke + pe
    );
    let drift = passive.then(|| format!("passive run: energy drift max |E(t) − E(0)| = {:.3e} J ({:.3e} relative to E(0) = {:.6} J)", max_drift, max_drift / e0.abs().max(1e-300), e0));
    // Keep standard output clean when the CSV goes there.
    if args.output.as_deref() == Some("-") {
        eprintln!("{summary}");
        if let Some(d) = &drift {
            eprintln!("{d}");
        }
    } else {
        println!("{summary}");
        if let Some(d) = &drift {
            println!("{d}");
        }
    }
    if let Some(p) = &args.plot {
        plot(p, &model, &series)
            .map_err(|e| CliError::new(format!("cannot draw {}: {e}", p.display())))?;
    }
    Ok(())
}

fn plot(
    path: &std::path::Path,
    model: &Model,
    series: &[(f64, Vec<f64>, f64)],
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (900, 640)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(400);
    let t_end = series.last().map_or(1.0, |s| s.0).max(1e-9);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (_, q, _) in series {
        for x in q {
            lo = lo.min(*x);
            hi = hi.max(*x);
        }
    }
    if !(hi > lo) {
        (lo, hi) = (lo - 1.0, lo + 1.0);
    }
    let pad = 0.05 * (hi - lo);
    let mut chart = ChartBuilder::on(&top)
        .caption(
            format!("{}: joint coordinates", model.name),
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
    for k in 0..model.nq {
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
    root.present()?;
    Ok(())
}
