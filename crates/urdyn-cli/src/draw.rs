//! `urdyn draw`: an SVG picture of the robot at a configuration: links, joints, link frames,
//! centres of mass and the tip frame. Planar models are drawn in their plane (top view);
//! spatial ones as an isometric stick figure.

use crate::error::CliError;
use crate::load::ModelArgs;
use crate::state::{Space, parse_vector};
use clap::Args;
use plotters::prelude::*;
use urdyn::{Data, Model};

/// Draw the robot at a configuration.
#[derive(Args, Debug)]
#[command(
    after_help = "Legend: grey lines = links, circles = joints, orange dots = centres of mass,\nred/green/blue = x/y/z axes of the link frames, the tip frame is labelled.\n\nExamples:\n  urdyn draw robots/planar_3r.urdf --q 0.6,-0.9,0.5 -o arm.svg\n  urdyn draw robots/branched.urdf -o branched.svg"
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
    /// Picture size in pixels.
    #[arg(long, default_value_t = 700)]
    pub size: u32,
}

type P3 = nalgebra::Vector3<f64>;

pub fn run(args: &DrawArgs) -> Result<(), CliError> {
    let model = args.model.load()?.model;
    let q = parse_vector(&model, "--q", args.q.as_deref(), Space::Configuration)?;
    let mut data = Data::new(&model);
    urdyn::forward_kinematics(&model, &mut data, &q)?;
    let planar = urdyn_reference::PlanarSystem::numeric(&model).is_ok();
    draw(&args.output, &model, &data, planar, args.size, &q)
        .map_err(|e| CliError::new(format!("cannot draw {}: {e}", args.output.display())))?;
    println!(
        "wrote {} ({} view of '{}')",
        args.output.display(),
        if planar { "planar top" } else { "isometric" },
        model.name
    );
    Ok(())
}

fn draw(
    path: &std::path::Path,
    model: &Model,
    data: &Data,
    planar: bool,
    size: u32,
    q: &[f64],
) -> Result<(), Box<dyn std::error::Error>> {
    let project = |p: &P3| -> (f64, f64) {
        if planar {
            (p.x, p.y)
        } else {
            let s2 = std::f64::consts::SQRT_2;
            let s6 = 6f64.sqrt();
            ((p.y - p.x) / s2, (2.0 * p.z - p.x - p.y) / s6)
        }
    };
    // Points of interest and the drawing scale.
    let mut pts: Vec<P3> = vec![P3::zeros()];
    pts.extend(data.world_x_body.iter().map(|x| x.translation));
    pts.extend(data.world_x_frame.iter().map(|x| x.translation));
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
    let span = (x1 - x0).max(y1 - y0).max(0.1);
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let half = 0.6 * span;
    let axis_len = 0.08 * span;
    let root = SVGBackend::new(path, (size, size)).into_drawing_area();
    root.fill(&WHITE)?;
    let title = format!(
        "{} at q = [{}]",
        model.name,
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
    if planar {
        chart
            .configure_mesh()
            .x_desc("x [m]")
            .y_desc("y [m]")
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
        let a = data.world_x_body[model.parents[b]].translation;
        let c = data.world_x_body[b].translation;
        chart.draw_series(LineSeries::new([pr(&a), pr(&c)], link_style))?;
    }
    for (f, frame) in model.link_frames() {
        let a = data.world_x_body[frame.body].translation;
        let c = data.world_x_frame[f].translation;
        if (a - c).norm() > 1e-9 {
            chart.draw_series(LineSeries::new([pr(&a), pr(&c)], link_style))?;
        }
    }
    // Frames: x red, y green, z blue.
    for (f, _) in model.link_frames() {
        let x = &data.world_x_frame[f];
        for (k, color) in [(0, RED), (1, GREEN), (2, BLUE)] {
            if planar && k == 2 {
                continue;
            }
            let tip = x.translation + x.rotation.column(k) * axis_len;
            chart.draw_series(LineSeries::new(
                [pr(&x.translation), pr(&tip)],
                color.stroke_width(2),
            ))?;
        }
    }
    // Joints and their names.
    for b in 1..model.nbodies() {
        let p = pr(&data.world_x_body[b].translation);
        chart.draw_series(std::iter::once(Circle::new(p, 7, WHITE.filled())))?;
        chart.draw_series(std::iter::once(Circle::new(p, 7, BLACK.stroke_width(2))))?;
        chart.draw_series(std::iter::once(Text::new(
            model.joints[b].name.clone(),
            (p.0 + 0.02 * span, p.1 - 0.03 * span),
            ("sans-serif", 12),
        )))?;
    }
    // Centres of mass.
    for b in 1..model.nbodies() {
        if let Some(c) = model.inertias[b].com() {
            let w = data.world_x_body[b].act_point(&c);
            chart.draw_series(std::iter::once(Circle::new(
                pr(&w),
                5,
                RGBColor(255, 140, 0).filled(),
            )))?;
        }
    }
    // The tip frame.
    if let Some((f, frame)) = model
        .link_frames()
        .find(|(_, fr)| fr.name == "tool")
        .or_else(|| model.link_frames().last())
    {
        let p = pr(&data.world_x_frame[f].translation);
        chart.draw_series(std::iter::once(Text::new(
            frame.name.clone(),
            (p.0 + 0.02 * span, p.1 + 0.04 * span),
            ("sans-serif", 14).into_font().color(&BLUE),
        )))?;
    }
    root.present()?;
    Ok(())
}
