//! `urdyn draw`: an SVG picture of the robot at a configuration: links, joints, link frames,
//! centres of mass and the tip frame. Planar models are drawn in their plane, viewed along
//! the plane normal (a side view for an arm in a vertical plane) with axes and a grid in
//! metres; spatial ones as an isometric stick figure.

use crate::error::CliError;
use crate::load::ModelArgs;
use crate::state::{Space, parse_vector};
use clap::Args;
use plotters::prelude::*;
use urdyn::{Data, JointModel, Model};

/// Draw the robot at a configuration.
#[derive(Args, Debug)]
#[command(
    after_help = "Planar models (see `urdyn derive --help`) are drawn in their plane, seen along its normal,\nwith axes in metres; other models as an isometric stick figure.\nLegend: grey lines = links, circles = revolute joints, squares = prismatic and planar joints,\norange dots = centres of mass, red/green/blue = x/y/z axes of the link frames, the tip frame\nis labelled; the first 200 joints are named.\nLimits: at most 10000 moving bodies; coordinates within ±1e12 m.\n\nExamples:\n  urdyn draw robots/planar_3r.urdf --q 0.6,-0.9,0.5 -o arm.svg\n  urdyn draw robots/branched.urdf -o branched.svg"
)]
pub struct DrawArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Configuration (model order or NAME=VALUE) [default: neutral].
    #[arg(long, allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Output SVG file.
    #[arg(long, short)]
    pub output: std::path::PathBuf,
    /// Picture size in pixels (64 to 8192).
    #[arg(long, default_value_t = 700, value_parser = clap::value_parser!(u32).range(64..=8192))]
    pub size: u32,
}

type P3 = nalgebra::Vector3<f64>;

/// Most moving bodies a drawing takes (the work is linear in them past the labels).
pub const MAX_DRAW_BODIES: usize = 10_000;
/// Joints whose names are written (the first ones in coordinate order); the others are drawn
/// unlabelled.
const MAX_JOINT_LABELS: usize = 200;
/// How far a label moves down to clear the earlier ones, in steps, before it overprints.
const MAX_LABEL_SHIFTS: usize = 32;
/// Largest coordinate a drawing or plot takes (m, rad, J): beyond it there is nothing to
/// see at any page size, and the plotting crate's tick search does not end.
pub const MAX_PLOT_COORDINATE: f64 = 1e12;

/// Fails unless `lo..hi` (the extent of `what`) is finite and within ±[`MAX_PLOT_COORDINATE`].
pub fn check_plot_range(what: &str, lo: f64, hi: f64) -> Result<(), String> {
    if !(lo.is_finite() && hi.is_finite())
        || lo.abs() > MAX_PLOT_COORDINATE
        || hi.abs() > MAX_PLOT_COORDINATE
    {
        return Err(format!(
            "{what} spans [{lo:e}, {hi:e}], beyond the ±{MAX_PLOT_COORDINATE:e} a plot can show"
        ));
    }
    Ok(())
}

pub fn run(args: &DrawArgs) -> Result<(), CliError> {
    if args.model.gravity.is_some() {
        errln!("warning: --gravity does not change a drawing");
    }
    let model = args.model.load()?.model;
    if model.nbodies() - 1 > MAX_DRAW_BODIES {
        return Err(CliError::new(format!(
            "'{}' has {} moving bodies; draw takes at most {MAX_DRAW_BODIES}",
            model.name(),
            model.nbodies() - 1
        ))
        .hint("inspect lists the tree of a model of any size"));
    }
    let q = parse_vector(&model, "--q", args.q.as_deref(), Space::Configuration)?;
    let mut data = Data::kinematic(&model);
    urdyn::forward_kinematics(&model, &mut data, &q)?;
    let plane = urdyn::MotionPlane::of(&model).ok();
    let path = args.output.to_string_lossy().into_owned();
    let mut out = crate::output::Output::open(
        "--output",
        &path,
        &[("the URDF", args.model.urdf.as_path())],
    )?;
    let mut svg = String::new();
    draw(&mut svg, &model, &data, plane.as_ref(), args.size, &q)
        .map_err(|e| CliError::new(format!("cannot draw {}: {e}", args.output.display())))?;
    out.put(svg.as_bytes())?;
    out.commit()?;
    crate::format::print(&format!(
        "wrote {} ({} of '{}')\n",
        args.output.display(),
        match &plane {
            Some(p) => format!("{} seen along its normal", p.describe()),
            None => "isometric view".into(),
        },
        urdyn_urdf::one_line(model.name())
    ))
}

fn draw(
    svg: &mut String,
    model: &Model,
    data: &Data,
    plane: Option<&urdyn::MotionPlane>,
    size: u32,
    q: &[f64],
) -> Result<(), Box<dyn std::error::Error>> {
    let planar = plane.is_some();
    let project = |p: &P3| -> (f64, f64) {
        if let Some(plane) = plane {
            let [a, b] = plane.coordinates(p);
            (a, b)
        } else {
            let s2 = std::f64::consts::SQRT_2;
            let s6 = 6f64.sqrt();
            ((p.y - p.x) / s2, (2.0 * p.z - p.x - p.y) / s6)
        }
    };
    // Points of interest and the drawing scale.
    let mut pts: Vec<P3> = vec![P3::zeros()];
    pts.extend(data.world_x_body().iter().map(|x| x.translation));
    pts.extend(data.world_x_frame().iter().map(|x| x.translation));
    let coms: Vec<(usize, P3)> = (1..model.nbodies())
        .filter_map(|b| {
            model.inertias()[b]
                .com()
                .map(|c| (b, data.world_x_body()[b].act_point(&c)))
        })
        .collect();
    pts.extend(coms.iter().map(|(_, c)| *c));
    let proj: Vec<(f64, f64)> = pts.iter().map(project).collect();
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (x, y) in &proj {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    check_plot_range("the drawing", x0, x1)?;
    check_plot_range("the drawing", y0, y1)?;
    // At least 1e-9 of the distance from the origin: a window narrower than the coordinates'
    // resolution would leave the plotting crate no distinct tick positions.
    let span = (x1 - x0)
        .max(y1 - y0)
        .max(0.1)
        .max(1e-9 * cx.abs().max(cy.abs()));
    let half = 0.6 * span;
    let axis_len = 0.08 * span;
    let root = SVGBackend::with_string(svg, (size, size)).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!(
        "{} at q = [{}]",
        model.name(),
        q.iter()
            .map(|x| format!("{x:.3}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(15)
        .x_label_area_size(if planar { 30 } else { 0 })
        .y_label_area_size(if planar { 45 } else { 0 })
        .build_cartesian_2d((cx - half)..(cx + half), (cy - half)..(cy + half))?;
    if let Some(plane) = plane {
        chart
            .configure_mesh()
            .x_desc(format!("{} [m]", plane.axis_names[0]))
            .y_desc(format!("{} [m]", plane.axis_names[1]))
            .light_line_style(RGBColor(245, 245, 245))
            .bold_line_style(RGBColor(220, 220, 220))
            .draw()?;
    }
    let pr = |p: &P3| project(p);
    // Base marker.
    let base = pr(&P3::zeros());
    chart.draw_series(std::iter::once(TriangleMarker::new(
        base,
        12,
        BLACK.filled(),
    )))?;
    // Links: parent body origin → body origin, and body origin → each of its link frames.
    let link_style = RGBColor(120, 120, 120).stroke_width(6);
    for b in 1..model.nbodies() {
        let a = data.world_x_body()[model.parents()[b]].translation;
        let c = data.world_x_body()[b].translation;
        chart.draw_series(LineSeries::new([pr(&a), pr(&c)], link_style))?;
    }
    for (f, frame) in model.link_frames() {
        let a = data.world_x_body()[frame.body].translation;
        let c = data.world_x_frame()[f].translation;
        if (a - c).norm() > 1e-9 {
            chart.draw_series(LineSeries::new([pr(&a), pr(&c)], link_style))?;
        }
    }
    // A body with no child joint and no offset link frame (the last link of a pendulum, a
    // cart-pole's pole) is drawn from its joint to its centre of mass.
    let mut extended = vec![false; model.nbodies()];
    for k in 1..model.nbodies() {
        let p = model.parents()[k];
        if (data.world_x_body()[k].translation - data.world_x_body()[p].translation).norm() > 1e-9 {
            extended[p] = true;
        }
    }
    for (f, fr) in model.link_frames() {
        if (data.world_x_frame()[f].translation - data.world_x_body()[fr.body].translation).norm()
            > 1e-9
        {
            extended[fr.body] = true;
        }
    }
    for (b, c) in &coms {
        let o = data.world_x_body()[*b].translation;
        if !extended[*b] && (c - o).norm() > 1e-9 {
            chart.draw_series(LineSeries::new([pr(&o), pr(c)], link_style))?;
        }
    }
    // Frames: x red, y green, z blue.
    for (f, _) in model.link_frames() {
        let x = &data.world_x_frame()[f];
        for (k, color) in [(0, RED), (1, GREEN), (2, BLUE)] {
            // Seen along the plane normal, an axis along it is a point.
            if plane.is_some_and(|p| p.normal.dot(&x.rotation.column(k)).abs() > 0.99) {
                continue;
            }
            let tip = x.translation + x.rotation.column(k) * axis_len;
            chart.draw_series(LineSeries::new(
                [pr(&x.translation), pr(&tip)],
                color.stroke_width(2),
            ))?;
        }
    }
    // Joints and their names; a label that would overprint an earlier one moves down.
    let mut labels: Vec<(f64, f64)> = Vec::new();
    let mut place_label = |x: f64, y: f64| -> (f64, f64) {
        let mut y = y;
        for _ in 0..MAX_LABEL_SHIFTS {
            if !labels
                .iter()
                .any(|(lx, ly)| (lx - x).abs() < 0.25 * span && (ly - y).abs() < 0.035 * span)
            {
                break;
            }
            y -= 0.04 * span;
        }
        labels.push((x, y));
        (x, y)
    };
    for b in 1..model.nbodies() {
        let p = pr(&data.world_x_body()[b].translation);
        if !matches!(
            model.joints()[b].kind().geometry(),
            urdyn::MotionGeometry::Translation(_)
        ) {
            chart.draw_series(std::iter::once(Circle::new(p, 7, WHITE.filled())))?;
            chart.draw_series(std::iter::once(Circle::new(p, 7, BLACK.stroke_width(2))))?;
        } else {
            let corner = |d: f64| (p.0 + d * 0.012 * span, p.1 + d * 0.012 * span);
            chart.draw_series(std::iter::once(Rectangle::new(
                [corner(-1.0), corner(1.0)],
                WHITE.filled(),
            )))?;
            chart.draw_series(std::iter::once(Rectangle::new(
                [corner(-1.0), corner(1.0)],
                BLACK.stroke_width(2),
            )))?;
        }
        if b > MAX_JOINT_LABELS {
            continue;
        }
        let at = place_label(p.0 + 0.02 * span, p.1 - 0.03 * span);
        chart.draw_series(std::iter::once(Text::new(
            model.joints()[b].name().to_string(),
            at,
            ("sans-serif", 12),
        )))?;
    }
    // Centres of mass.
    for (_, c) in &coms {
        chart.draw_series(std::iter::once(Circle::new(
            pr(c),
            5,
            RGBColor(255, 140, 0).filled(),
        )))?;
    }
    // The tip frame.
    if let Some((f, frame)) = model
        .link_frames()
        .find(|(_, fr)| fr.name == "tool")
        .or_else(|| model.link_frames().last())
    {
        let p = pr(&data.world_x_frame()[f].translation);
        let at = place_label(p.0 + 0.02 * span, p.1 + 0.04 * span);
        chart.draw_series(std::iter::once(Text::new(
            frame.name.clone(),
            at,
            ("sans-serif", 14).into_font().color(&BLUE),
        )))?;
    }
    root.present()?;
    Ok(())
}
