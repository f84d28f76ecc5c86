//! `urdyn derive` and `urdyn compare`: the closed-form planar model of a URDF.

use crate::error::CliError;
use crate::load::ModelArgs;
use clap::Args;
use urdyn_reference::{NotPlanar, PlanarSystem, Style, compare, derive};

const PLANAR_HELP: &str = "A model is planar when every moving joint keeps the bodies in one plane: revolute and\ncontinuous axes parallel to one world direction n (either sign), prismatic axes perpendicular\nto n, URDF planar joints with normal n; fixed mounts and frames of any orientation, trees and\nmimic joints (follow mode) allowed; within 1e-9 rad. Equations are in the plane frame P: the\nworld axes when the plane is a world coordinate plane ((x, z) for a vertical arm about y),\nangles about n = e1 x e2. Gravity: the URDF default (0, 0, -9.81) unless --gravity; its\ncomponent along n does no work. A model that is not planar is refused (exit 2) naming the\nfirst joint that leaves the plane. Limit: at most 24 coordinates (the equations grow like\nn^5: 2.6 MB of text at n = 12).";

/// Most coordinates `derive` and `compare` accept.
const MAX_CLOSED_FORM_DOF: usize = 24;

/// Print the closed-form equations of a planar model.
#[derive(Args, Debug)]
#[command(
    after_help = format!("{PLANAR_HELP}\n\nExamples:\n  urdyn derive robots/planar_2r.urdf --symbolic\n  urdyn derive robots/planar_3r.urdf --symbolic --latex\n  urdyn derive my_planar_arm.urdf            # numeric coefficients from the URDF")
)]
pub struct DeriveArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Render LaTeX (one align* environment) instead of plain text.
    #[arg(long)]
    pub latex: bool,
    /// Use symbols (mᵢ, Lᵢ, rᵢ, Iᵢ, g) instead of numbers (serial chains).
    #[arg(long)]
    pub symbolic: bool,
}

/// Compare the closed form with the recursive algorithms at seeded random states.
#[derive(Args, Debug)]
#[command(
    after_help = format!("Exit status 1 if any quantity differs by more than the tolerance, 2 if the model is not planar.\n\n{PLANAR_HELP}\n\nExamples:\n  urdyn compare robots/planar_2r.urdf\n  urdyn compare robots/planar_3r.urdf --states 1000 --seed 7")
)]
pub struct CompareArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Number of random states (at most 1000000).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    pub states: u64,
    /// Seed of the random states.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Compare the symbolic form instead of the numeric one.
    #[arg(long)]
    pub symbolic: bool,
    /// Relative tolerance [default: 1e-12].
    #[arg(long, default_value = "1e-12", hide_default_value = true)]
    pub tolerance: f64,
}

fn system(model: &urdyn::Model, symbolic: bool) -> Result<PlanarSystem, CliError> {
    let s = if symbolic {
        PlanarSystem::symbolic(model)
    } else {
        PlanarSystem::numeric(model)
    };
    s.map_err(|e| {
        let hint = match e {
            NotPlanar::Motion(_) => {
                "closed forms exist for planar models; see `urdyn derive --help` for the definition"
            }
            NotPlanar::Structure(_) => {
                "use --mimic independent to give the mimic joint its own coordinate"
            }
            NotPlanar::Symbolic(_) => "drop --symbolic for the numeric closed form",
        };
        CliError::new(e.to_string()).hint(hint)
    })
    .and_then(|s| {
        // Planarity first (cheap, and the better reason), then the size of the derivation.
        if model.nv() > MAX_CLOSED_FORM_DOF {
            return Err(CliError::new(format!(
                "'{}' has {} coordinates; closed forms are derived for at most {MAX_CLOSED_FORM_DOF} (their size grows like n^5)",
                model.name(), model.nv()
            )));
        }
        Ok(s)
    })
}

fn deviation_note(s: &PlanarSystem) -> Option<String> {
    (s.plane.deviation > 1e-14).then(|| {
        format!(
            "note: the joints deviate from exact planarity by up to {:.1e} rad; the closed form idealises them",
            s.plane.deviation
        )
    })
}

pub fn run_derive(args: &DeriveArgs) -> Result<(), CliError> {
    let model = args.model.load_dynamics()?.model;
    let system = system(&model, args.symbolic)?;
    let cf = derive(&system, !args.symbolic);
    if let Some(what) = cf.non_finite() {
        return Err(CliError::new(format!(
            "'{}': the closed form overflows ({what} has a coefficient that is not finite)",
            model.name()
        ))
        .hint("the model's lengths or masses are too large for f64; --symbolic prints the equations with the parameters as symbols"));
    }
    let g = model.gravity();
    let mut title = vec![format!(
        "closed form of '{}' (gravity [{} {} {}] m/s², q = [{}])",
        urdyn_urdf::one_line(model.name()),
        g.x,
        g.y,
        g.z,
        urdyn_urdf::one_line(&model.coordinate_names().join(", "))
    )];
    title.extend(deviation_note(&system));
    let style = if args.latex {
        Style::Latex
    } else {
        Style::Text
    };
    let out = cf.render_titled(style, &title);
    crate::format::print(&out)
}

pub fn run_compare(args: &CompareArgs) -> Result<(), CliError> {
    if !(args.tolerance.is_finite() && args.tolerance > 0.0) {
        return Err(CliError::new(format!(
            "--tolerance must be a positive number, got {}",
            args.tolerance
        )));
    }
    let model = args.model.load_dynamics()?.model;
    let system = system(&model, args.symbolic)?;
    let cf = derive(&system, !args.symbolic);
    let c = compare(&model, &cf, args.states as usize, args.seed)?;
    // An idealised (nearly planar) model differs from its closed form at the level of its
    // deviation; the tolerance used says so.
    let tol = args.tolerance.max(100.0 * system.plane.deviation);
    let mut out = format!(
        "closed form vs recursive for '{}' in {}: {} states, seed {}, tolerance {:e} (relative)\n",
        urdyn_urdf::one_line(model.name()),
        system.plane.describe(),
        c.states,
        args.seed,
        tol
    );
    if let Some(note) = deviation_note(&system) {
        out += &format!("{note}; tolerance at least 100× that\n");
    }
    out += &format!(
        "  {:<8} {:>12} {:>12}  status\n",
        "quantity", "max abs", "max rel"
    );
    for q in &c.quantities {
        let status = if q.non_finite > 0 {
            format!("FAIL: {} non-finite value(s)", q.non_finite)
        } else if q.compared == 0 {
            format!(
                "not compared: {}",
                q.skipped.as_deref().unwrap_or("no state")
            )
        } else if q.passed(tol) {
            match (&q.skipped, q.compared < c.states) {
                (Some(why), true) => format!(
                    "ok at {} of {} states; not compared at the others: {why}",
                    q.compared, c.states
                ),
                _ => "ok".into(),
            }
        } else {
            "FAIL".into()
        };
        if q.compared == 0 {
            out += &format!("  {:<8} {:>12} {:>12}  {status}\n", q.name, "-", "-");
        } else {
            out += &format!(
                "  {:<8} {:>12.3e} {:>12.3e}  {status}\n",
                q.name, q.max_abs, q.max_rel
            );
        }
    }
    let passed = c.passed(tol);
    if passed && c.complete() {
        out += "agree\n";
    } else if passed {
        out += "agree on every quantity compared (see 'not compared' above)\n";
    }
    crate::format::print(&out)?;
    if passed {
        Ok(())
    } else {
        Err(CliError {
            message: "closed form and recursive algorithms disagree".into(),
            hint: None,
            code: 1,
        })
    }
}
