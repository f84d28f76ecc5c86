//! `urdyn inspect`: tree, joints, frames, masses and the import report.

use crate::error::CliError;
use crate::format::num;
use crate::load::ModelArgs;
use clap::Args;
use serde_json::json;
use std::fmt::Write;
use urdyn::{FrameKind, JointKind, JointModel, Model, MotionGeometry};
use urdyn_urdf::one_line;

/// Deepest level drawn by indentation in the tree listing.
const MAX_INDENT: usize = 16;

/// Print the kinematic tree and the import report.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  urdyn inspect robots/planar_3r.urdf\n  urdyn inspect robot.urdf --floating-base --mimic independent"
)]
pub struct InspectArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Machine-readable output: {"robot", "nq", "nv", "gravity", "floating_base", "root_link",
    /// "bodies": [{"name", "parent", "joint", "type", "axis", "idx_q", "nq", "idx_v", "nv",
    /// "mimic", "mass", "com"}], "frames": [{"name", "kind", "body", "p", "R"}], "report"}.
    #[arg(long)]
    pub json: bool,
}

fn axis_text(kind: &JointKind) -> String {
    kind.describe(&num)
}

/// Renders the inspection text.
pub fn render(model: &Model, report: &urdyn::ImportReport) -> String {
    let mut s = String::new();
    writeln!(
        s,
        "robot '{}': nq = {}, nv = {}, {} moving bodies, {} frames ({} link, {} joint)",
        one_line(model.name()),
        model.nq(),
        model.nv(),
        model.nbodies() - 1,
        model.frames().len(),
        model.link_frames().count(),
        model.frames().len() - model.link_frames().count()
    )
    .unwrap();
    writeln!(
        s,
        "gravity [{} {} {}] m/s², {} base, root link '{}'",
        num(model.gravity().x),
        num(model.gravity().y),
        num(model.gravity().z),
        if model.floating_base() {
            "floating"
        } else {
            "fixed"
        },
        one_line(model.root_link())
    )
    .unwrap();
    writeln!(s, "\ntree (body ← joint, in coordinate order):").unwrap();
    // Depth from parents.
    let mut depth = vec![0usize; model.nbodies()];
    for b in 1..model.nbodies() {
        depth[b] = depth[model.parents()[b]] + 1;
    }
    writeln!(
        s,
        "  {} (world{})",
        one_line(&model.body_names()[0]),
        if model.floating_base() {
            ""
        } else {
            ", fixed root"
        }
    )
    .unwrap();
    for b in 1..model.nbodies() {
        let j = &model.joints()[b];
        let coords = match &j.mimic() {
            Some(m) => format!(
                "mimics {} (×{} + {})",
                one_line(&m.master),
                num(m.coupling.multiplier),
                num(m.coupling.offset)
            ),
            None => format!(
                "q[{}..{}] v[{}..{}]",
                j.idx_q(),
                j.idx_q() + j.nq(),
                j.idx_v(),
                j.idx_v() + j.nv()
            ),
        };
        let i = &model.inertias()[b];
        // Indentation shows the depth up to 16 levels, then the depth is written out, so the
        // output stays linear in the number of bodies for deep chains.
        let indent = if depth[b] <= MAX_INDENT {
            "  ".repeat(depth[b])
        } else {
            format!("{}[depth {}] ", "  ".repeat(MAX_INDENT), depth[b])
        };
        writeln!(
            s,
            "  {}{} ← {} [{}, {}] {} — mass {} kg",
            indent,
            one_line(&model.body_names()[b]),
            one_line(j.name()),
            j.source_type(),
            axis_text(j.kind()),
            coords,
            num(i.mass)
        )
        .unwrap();
    }
    writeln!(s, "\nframes (link frames with their own inertia):").unwrap();
    for f in model.frames() {
        if f.kind != FrameKind::Link {
            continue;
        }
        let p = f.placement.translation;
        let mass = f.inertia.map_or("no <inertial>".to_string(), |i| {
            format!("mass {} kg", num(i.mass))
        });
        writeln!(
            s,
            "  {} on body '{}' at [{} {} {}]: {}",
            one_line(&f.name),
            one_line(&model.body_names()[f.body]),
            num(p.x),
            num(p.y),
            num(p.z),
            mass
        )
        .unwrap();
    }
    writeln!(s, "\n{report}").unwrap();
    s
}

/// The inspection as JSON (see `--json`).
pub fn render_json(model: &Model, report: &urdyn::ImportReport) -> serde_json::Value {
    let bodies: Vec<serde_json::Value> = (1..model.nbodies())
        .map(|b| {
            let j = &model.joints()[b];
            let axis = match j.kind().geometry() {
                MotionGeometry::Rotation(v)
                | MotionGeometry::Translation(v)
                | MotionGeometry::Screw { axis: v, .. } => json!([v.x, v.y, v.z]),
                MotionGeometry::Plane { .. } | MotionGeometry::Free => serde_json::Value::Null,
            };
            let i = &model.inertias()[b];
            json!({
                "name": model.body_names()[b],
                "parent": model.body_names()[model.parents()[b]],
                "joint": j.name(),
                "type": j.source_type(),
                "axis": axis,
                "idx_q": j.idx_q(),
                "nq": if j.mimic().is_some() { 0 } else { j.nq() },
                "idx_v": j.idx_v(),
                "nv": if j.mimic().is_some() { 0 } else { j.nv() },
                "mimic": j.mimic().map(|m| json!({"master": m.master, "multiplier": m.coupling.multiplier, "offset": m.coupling.offset})),
                "mass": i.mass,
                "com": i.com().map(|c| json!([c.x, c.y, c.z])),
            })
        })
        .collect();
    let frames: Vec<serde_json::Value> = model
        .frames()
        .iter()
        .map(|f| {
            let (p, r) = (f.placement.translation, f.placement.rotation);
            json!({
                "name": f.name,
                "kind": if f.kind == FrameKind::Link { "link" } else { "joint" },
                "body": model.body_names()[f.body],
                "p": [p.x, p.y, p.z],
                "R": (0..3).map(|i| (0..3).map(|k| r[(i, k)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
            })
        })
        .collect();
    json!({
        "robot": model.name(),
        "nq": model.nq(),
        "nv": model.nv(),
        "gravity": [model.gravity().x, model.gravity().y, model.gravity().z],
        "floating_base": model.floating_base(),
        "root_link": model.root_link(),
        "bodies": bodies,
        "frames": frames,
        "report": {
            "summary": report.summary,
            "merged": report.merged,
            "assumed": report.assumed,
            "ignored": report.ignored,
            "suspicious": report.suspicious,
        },
    })
}

pub fn run(args: &InspectArgs) -> Result<(), CliError> {
    let import = args.model.load()?;
    if args.json {
        let text = serde_json::to_string_pretty(&render_json(&import.model, &import.report))
            .map_err(|e| CliError::new(format!("cannot serialise: {e}")))?;
        outln!("{text}");
    } else {
        out!("{}", render(&import.model, &import.report));
    }
    Ok(())
}
