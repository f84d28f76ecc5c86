//! `urdyn dynamics`, `urdyn fk`, `urdyn jacobian`: one state, printed as labelled tables or JSON.

use crate::error::CliError;
use crate::format::{csv_field, csv_record, matrix, num};
use crate::load::ModelArgs;
use crate::state::{Space, parse_vector};
use clap::{Args, ValueEnum};
use serde_json::json;
use urdyn::{Data, JacobianConvention, JointModel, Model};

/// Output format.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Format {
    /// Aligned, labelled tables.
    Table,
    /// One JSON object.
    Json,
    /// CSV blocks (`quantity,row,col…`).
    Csv,
}

/// The state options.
#[derive(Args, Debug)]
pub struct StateArgs {
    /// Configuration: `0.3,-1.2` in model order, or `shoulder=0.3,elbow=-1.2` [default: neutral].
    #[arg(long, allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Joint velocities (rad/s, m/s), same forms [default: 0].
    #[arg(long, allow_hyphen_values = true)]
    pub qd: Option<String>,
    /// Joint accelerations (rad/s², m/s²), same forms [default: 0].
    #[arg(long, allow_hyphen_values = true)]
    pub qdd: Option<String>,
}

/// Print M, C, g, h and τ at one state.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  urdyn dynamics robots/planar_3r.urdf --q 0.3,-0.5,0.8 --qd 0.1,0.2,-0.3\n  urdyn dynamics robots/planar_2r.urdf --q joint1=0.3,joint2=-1.2 --format json"
)]
pub struct DynamicsArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub state: StateArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// Print the world placement of link frames.
#[derive(Args, Debug)]
#[command(after_help = "Example:\n  urdyn fk robots/planar_3r.urdf --q 0.3,-0.5,0.8 --frame tool")]
pub struct FkArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Configuration (see `urdyn dynamics --help`).
    #[arg(long, allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Only these frames (repeatable) [default: every link].
    #[arg(long)]
    pub frame: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// Jacobian convention on the command line.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum ConventionArg {
    /// Spatial velocity at the world origin, world axes.
    World,
    /// Frame-origin velocity, frame axes.
    Local,
    /// Frame-origin velocity, world axes.
    WorldAligned,
    /// Planar task Jacobian [ȧ, ḃ, φ̇] in the model's plane frame (e.g. [ẋ, ż, φ̇] for an
    /// arm in the vertical (x, z)-plane; φ about the plane normal).
    Planar,
}

/// Print a frame Jacobian.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  urdyn jacobian robots/planar_3r.urdf --frame tool --q 0.3,-0.5,0.8 --convention planar\n  urdyn jacobian robot.urdf --frame tool0 --convention local --format json"
)]
pub struct JacobianArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Configuration (see `urdyn dynamics --help`).
    #[arg(long, allow_hyphen_values = true)]
    pub q: Option<String>,
    /// The frame (link or joint name).
    #[arg(long)]
    pub frame: String,
    /// Convention (rows [vx, vy, vz, wx, wy, wz], or [ẋ, ẏ, φ̇] for planar).
    #[arg(long, value_enum, default_value_t = ConventionArg::WorldAligned)]
    pub convention: ConventionArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// An error when a result overflowed (inputs near the limits of double precision).
pub fn ensure_finite(what: &str, values: &[f64]) -> Result<(), CliError> {
    match values.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => Err(CliError::new(format!(
            "{what}[{i}] is not finite ({}): the inputs overflow double precision",
            values[i]
        ))
        .hint("reduce the magnitudes of q, q̇, q̈ or gravity")),
    }
}

/// `ẋ`, `ż`, … (precomposed where Unicode has one, so columns line up).
fn dotted(axis: &str) -> String {
    match axis {
        "x" => "ẋ".into(),
        "y" => "ẏ".into(),
        "z" => "ż".into(),
        "w" => "ẇ".into(),
        other => format!("{other}\u{307}"),
    }
}

/// Labels of the configuration coordinates (`joint`, or `joint.x` … for multi-DoF joints;
/// a floating joint's quaternion is `joint.qx` … `joint.qw`).
pub fn configuration_labels(model: &Model) -> Vec<String> {
    labels(model, |j| j.kind().coordinate_labels())
}

/// Labels of the velocity coordinates (`joint`, or `joint.vx` … for multi-DoF joints).
pub fn velocity_labels(model: &Model) -> Vec<String> {
    labels(model, |j| j.kind().velocity_labels())
}

/// SI units of the configuration coordinates, in the order of [`configuration_labels`].
pub fn configuration_units(model: &Model) -> Vec<&'static str> {
    units(model, |j| j.kind().coordinate_units())
}

/// SI units of the velocity coordinates, in the order of [`velocity_labels`].
pub fn velocity_units(model: &Model) -> Vec<&'static str> {
    units(model, |j| j.kind().velocity_units())
}

fn units(
    model: &Model,
    of: impl Fn(&urdyn::Joint) -> &'static [&'static str],
) -> Vec<&'static str> {
    let joints = model.joints();
    model
        .coordinate_bodies()
        .iter()
        .flat_map(|&b| of(&joints[b]).iter().copied())
        .collect()
}

/// `joint` for a one-coordinate joint, else `joint.<label>` per coordinate.
fn labels(model: &Model, of: impl Fn(&urdyn::Joint) -> &'static [&'static str]) -> Vec<String> {
    let mut out = Vec::new();
    for &b in model.coordinate_bodies() {
        let j = &model.joints()[b];
        match of(j) {
            [] => out.push(j.name().to_string()),
            names => out.extend(names.iter().map(|s| format!("{}.{s}", j.name()))),
        }
    }
    out
}

fn csv_matrix(
    name: &str,
    rows: &[String],
    cols: &[String],
    v: impl Fn(usize, usize) -> f64,
) -> String {
    let mut s = csv_record(std::iter::once(name).chain(cols.iter().map(String::as_str)));
    s.push('\n');
    for (r, label) in rows.iter().enumerate() {
        let cells: Vec<String> = (0..cols.len()).map(|c| format!("{}", v(r, c))).collect();
        s += &format!("{},{}\n", csv_field(label), cells.join(","));
    }
    s
}

pub fn run_dynamics(args: &DynamicsArgs) -> Result<(), CliError> {
    let model = args.model.load_dynamics()?.model;
    let q = parse_vector(&model, "--q", args.state.q.as_deref(), Space::Configuration)?;
    let qd = parse_vector(&model, "--qd", args.state.qd.as_deref(), Space::Velocity)?;
    let qdd = parse_vector(&model, "--qdd", args.state.qdd.as_deref(), Space::Velocity)?;
    let mut data = crate::load::dense_data(&model)?;
    let m = urdyn::mass_matrix(&model, &mut data, &q)?.clone();
    let c = urdyn::coriolis_matrix(&model, &mut data, &q, &qd)?.clone();
    let g = urdyn::gravity_torques(&model, &mut data, &q)?.clone();
    let h = urdyn::nonlinear_effects(&model, &mut data, &q, &qd)?.clone();
    let tau = urdyn::rnea(&model, &mut data, &q, &qd, &qdd)?.clone();
    for (name, v) in [
        ("M", m.as_slice()),
        ("C", c.as_slice()),
        ("g", g.as_slice()),
        ("h", h.as_slice()),
        ("tau", tau.as_slice()),
    ] {
        ensure_finite(name, v)?;
    }
    let labels = velocity_labels(&model);
    match args.format {
        Format::Json => {
            let rows = |m: &nalgebra::DMatrix<f64>| {
                (0..m.nrows())
                    .map(|r| (0..m.ncols()).map(|c| m[(r, c)]).collect::<Vec<_>>())
                    .collect::<Vec<_>>()
            };
            let out = json!({"robot": model.name(), "joint_names": model.coordinate_names(),
                "gravity": [model.gravity().x, model.gravity().y, model.gravity().z], "q": q, "qd": qd, "qdd": qdd,
                "M": rows(&m), "C": rows(&c), "g": g.as_slice(), "h": h.as_slice(), "tau": tau.as_slice()});
            outln!("{}", serde_json::to_string_pretty(&out)?);
        }
        Format::Csv => {
            out!("{}", csv_matrix("M", &labels, &labels, |r, cc| m[(r, cc)]));
            out!("{}", csv_matrix("C", &labels, &labels, |r, cc| c[(r, cc)]));
            let vecs = ["g".to_string(), "h".into(), "tau".into()];
            out!(
                "{}",
                csv_matrix("vector", &labels, &vecs, |r, k| [g[r], h[r], tau[r]][k])
            );
        }
        Format::Table => {
            outln!(
                "robot '{}' at q = [{}], q̇ = [{}], q̈ = [{}]",
                urdyn_urdf::one_line(model.name()),
                join(&q),
                join(&qd),
                join(&qdd)
            );
            outln!(
                "M(q) q̈ + C(q, q̇) q̇ + g(q) = τ   (SI units; gravity [{} {} {}] m/s²)\n",
                num(model.gravity().x),
                num(model.gravity().y),
                num(model.gravity().z)
            );
            outln!(
                "{}",
                matrix("M(q)  mass matrix", &labels, &labels, |r, cc| m[(r, cc)])
            );
            outln!(
                "{}",
                matrix(
                    "C(q, q̇)  Coriolis matrix (Christoffel)",
                    &labels,
                    &labels,
                    |r, cc| c[(r, cc)]
                )
            );
            let cols = ["g(q)".to_string(), "h = Cq̇ + g".into(), "τ = RNEA".into()];
            out!(
                "{}",
                matrix("generalized forces", &labels, &cols, |r, k| [
                    g[r], h[r], tau[r]
                ][k])
            );
        }
    }
    Ok(())
}

fn join(v: &[f64]) -> String {
    v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
}

pub fn run_fk(args: &FkArgs) -> Result<(), CliError> {
    let model = args.model.load()?.model;
    let q = parse_vector(&model, "--q", args.q.as_deref(), Space::Configuration)?;
    let mut data = Data::kinematic(&model);
    urdyn::forward_kinematics(&model, &mut data, &q)?;
    let frames: Vec<usize> = if args.frame.is_empty() {
        model.link_frames().map(|(i, _)| i).collect()
    } else {
        args.frame
            .iter()
            .map(|n| crate::state::frame_arg(&model, n))
            .collect::<Result<_, _>>()?
    };
    for &f in &frames {
        let x = &data.world_x_frame()[f];
        ensure_finite(
            &format!("the placement of '{}'", model.frames()[f].name),
            x.translation.as_slice(),
        )?;
    }
    let mut out = serde_json::Map::new();
    for &f in &frames {
        let x = &data.world_x_frame()[f];
        let name = &model.frames()[f].name;
        match args.format {
            Format::Json => {
                let r: Vec<Vec<f64>> = (0..3)
                    .map(|i| (0..3).map(|j| x.rotation[(i, j)]).collect())
                    .collect();
                out.insert(
                    name.clone(),
                    json!({"p": [x.translation.x, x.translation.y, x.translation.z], "R": r}),
                );
            }
            Format::Csv => outln!(
                "{},{},{},{},{}",
                csv_field(name),
                x.translation.x,
                x.translation.y,
                x.translation.z,
                x.rotation
                    .iter()
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(",")
            ),
            Format::Table => {
                let t = x.translation;
                outln!(
                    "{}: p = [{} {} {}] m",
                    urdyn_urdf::one_line(name),
                    num(t.x),
                    num(t.y),
                    num(t.z)
                );
                for i in 0..3 {
                    outln!(
                        "    R[{i}] = [{} {} {}]",
                        num(x.rotation[(i, 0)]),
                        num(x.rotation[(i, 1)]),
                        num(x.rotation[(i, 2)])
                    );
                }
            }
        }
    }
    if args.format == Format::Json {
        outln!("{}", serde_json::to_string_pretty(&out)?);
    }
    Ok(())
}

pub fn run_jacobian(args: &JacobianArgs) -> Result<(), CliError> {
    let model = args.model.load()?.model;
    let q = parse_vector(&model, "--q", args.q.as_deref(), Space::Configuration)?;
    let mut data = Data::kinematic(&model);
    let f = crate::state::frame_arg(&model, &args.frame)?;
    let (rows, values): (Vec<String>, Vec<Vec<f64>>) = match args.convention {
        ConventionArg::Planar => {
            let plane = urdyn::MotionPlane::of(&model).map_err(|e| {
                CliError::new(format!("the model is not planar: {e}"))
                    .hint("the planar convention needs a planar model (see `urdyn derive --help`); use --convention world_aligned")
            })?;
            let j = urdyn::planar_jacobian(&model, &mut data, &plane, &q, f)?;
            let [a, b] = plane.axis_names;
            (
                vec![dotted(a), dotted(b), "φ̇".into()],
                (0..3)
                    .map(|r| (0..model.nv()).map(|c| j[(r, c)]).collect())
                    .collect(),
            )
        }
        other => {
            let conv = match other {
                ConventionArg::World => JacobianConvention::World,
                ConventionArg::Local => JacobianConvention::Local,
                _ => JacobianConvention::WorldAligned,
            };
            let j = urdyn::frame_jacobian(&model, &mut data, &q, f, conv)?;
            (
                ["vx", "vy", "vz", "wx", "wy", "wz"]
                    .iter()
                    .map(|s| s.to_string())
                    .collect(),
                (0..6)
                    .map(|r| (0..model.nv()).map(|c| j[(r, c)]).collect())
                    .collect(),
            )
        }
    };
    for row in &values {
        ensure_finite("J", row)?;
    }
    let labels = velocity_labels(&model);
    match args.format {
        Format::Json => outln!(
            "{}",
            serde_json::to_string_pretty(
                &json!({"frame": args.frame, "convention": format!("{:?}", args.convention).to_lowercase(), "rows": rows, "joint_names": model.coordinate_names(), "J": values})
            )?
        ),
        Format::Csv => out!("{}", csv_matrix("J", &rows, &labels, |r, c| values[r][c])),
        Format::Table => out!(
            "{}",
            matrix(
                &format!("J of '{}' ({:?})", args.frame, args.convention),
                &rows,
                &labels,
                |r, c| values[r][c]
            )
        ),
    }
    Ok(())
}
