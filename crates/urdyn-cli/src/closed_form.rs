//! `urdyn derive` and `urdyn compare`: the closed-form planar model of a URDF.

use crate::error::CliError;
use crate::load::ModelArgs;
use clap::Args;
use urdyn_reference::{
    EmitOptions, Language, NotPlanar, PlanarSystem, RenderOptions, Style, compare, derive, emit,
};

const PLANAR_HELP: &str = "A model is planar when every moving joint keeps the bodies in one plane: revolute and\ncontinuous axes parallel to one world direction n (either sign), prismatic axes perpendicular\nto n, URDF planar joints with their axis along n (a planar joint moves in the plane normal to\nits axis); fixed mounts and frames of any orientation, trees and mimic joints (follow mode,\ninteger multipliers for revolute ones) allowed; within 1e-9 rad. Equations are in the plane frame P: the\nworld axes when the plane is a world coordinate plane ((x, z) for a vertical arm about y),\nangles about n = e1 x e2. Gravity: the URDF default (0, 0, -9.81) unless --gravity; its\ncomponent along n does no work. A model that is not planar is refused (exit 2) naming the\nfirst joint that leaves the plane. Limit: at most 24 coordinates (the equations grow like\nn^5: 2.6 MB of text at n = 12).";

/// Most coordinates `derive` and `compare` accept.
const MAX_CLOSED_FORM_DOF: usize = 24;

/// Print the closed-form equations of a planar model, or write them as code.
#[derive(Args, Debug)]
#[command(
    after_help = format!("{PLANAR_HELP}\n\n{EMIT_HELP}\n\nExamples:\n  urdyn derive robots/planar_2r.urdf --symbolic\n  urdyn derive robots/planar_3r.urdf --symbolic --latex\n  urdyn derive my_planar_arm.urdf            # numeric coefficients from the URDF\n  urdyn derive robots/planar_3r.urdf --symbolic --emit python -o planar_3r_dynamics.py\n  urdyn derive robots/planar_2r.urdf --emit c -o planar_2r.c   # also writes planar_2r.h")
)]
pub struct DeriveArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Render LaTeX (one align* environment) instead of plain text.
    #[arg(long, conflicts_with = "emit")]
    pub latex: bool,
    /// Use symbols (mᵢ masses, Lᵢ lengths, dᵢ joint offsets on branching bodies, rᵢ centres of
    /// mass, Iᵢ inertias, g) instead of numbers; subscripts are body numbers.
    #[arg(long)]
    pub symbolic: bool,
    /// Significant digits of numeric coefficients and values in the text and LaTeX output, 1 to
    /// 17 [default: every digit, the shortest decimal that reads back as the same f64].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=17), conflicts_with = "emit")]
    pub digits: Option<u32>,
    /// The link frame whose pose and task Jacobian are derived [default: `tool`, else the last
    /// link frame].
    #[arg(long, value_name = "LINK")]
    pub frame: Option<String>,
    /// Write the equations as code instead of text.
    #[arg(long, value_name = "LANG", value_parser = ["python", "rust", "c", "sympy", "json"])]
    pub emit: Option<String>,
    /// Write to FILE instead of standard output (`-`); for `--emit c` FILE and, next to it,
    /// the header FILE with the extension .h. Nothing is written when anything fails; never
    /// onto the URDF.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<std::path::PathBuf>,
}

const EMIT_HELP: &str = "--emit writes functions mass_matrix(q), coriolis(q, qd), gravity(q), nle(q, qd),\nkinetic_energy(q, qd), potential_energy(q), fk(q) and jacobian(q) (the --frame's pose (a, b, φ)\nin the plane frame and its 3 x n task Jacobian): python (numpy arrays, nested lists without\nnumpy), rust (a dependency-free module on [f64; N]), c (C99 header + source on double\narrays, row-major; prefix = the robot name; without -o one file with both), sympy (a module\nbuilding the sympy matrices) or json (expression trees; grammar in docs/planar.md). With\n--symbolic the parameters are arguments with the URDF's values as defaults. The equations\nare in the coordinates and their rates (for a planar joint: the rates of its x, y, θ).";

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
    let urdf = args.model.urdf.as_path();
    // `-o -` is standard output, as no -o.
    let output = args.output.as_ref().filter(|o| o.as_os_str() != "-");
    // Where the result goes, checked before any work: never onto the URDF.
    let outputs: Vec<std::path::PathBuf> = match output {
        None => Vec::new(),
        Some(o) if args.emit.as_deref() == Some("c") => vec![o.clone(), o.with_extension("h")],
        Some(o) => vec![o.clone()],
    };
    if outputs.len() == 2 && outputs[0] == outputs[1] {
        return Err(CliError::new(format!(
            "--output {}: the C source needs a name other than its header's (.h)",
            outputs[0].display()
        )));
    }
    for o in &outputs {
        crate::output::check_not_input("--output", &o.to_string_lossy(), &[("the URDF", urdf)])?;
    }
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
    if let Some(f) = &args.frame
        && cf.frame(Some(f)).is_none()
    {
        return Err(CliError::new(format!(
            "--frame: '{}' is not a link frame of '{}'",
            urdyn_urdf::one_line(f),
            urdyn_urdf::one_line(model.name())
        ))
        .hint("`urdyn inspect` lists the links"));
    }
    let source = urdf.display().to_string();
    let files: Vec<(std::path::PathBuf, String)> = match args.emit.as_deref() {
        Some(lang) => {
            let lang: Language = lang.parse().map_err(CliError::new)?;
            // The C source includes its header by the name it is written under.
            let c_header = output.and_then(|o| {
                o.with_extension("h")
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
            });
            let e = emit(
                &cf,
                lang,
                &EmitOptions {
                    frame: args.frame.as_deref(),
                    robot: model.name(),
                    source: &source,
                    c_header: c_header.as_deref(),
                },
            )
            .map_err(|e| CliError::new(format!("--emit {}: {e}", lang.name())))?;
            match (output, &e.header) {
                (Some(o), Some(h)) => vec![(o.clone(), e.main), (o.with_extension("h"), h.clone())],
                (o, _) => vec![(o.cloned().unwrap_or_else(|| "-".into()), e.single_file())],
            }
        }
        None => {
            let g = model.gravity();
            let style = if args.latex {
                Style::Latex
            } else {
                Style::Text
            };
            let num = |x: f64| urdyn_reference::render::format_number(x, Style::Text, args.digits);
            let mut title = vec![format!(
                "closed form of '{}' (gravity [{} {} {}] m/s²{})",
                urdyn_urdf::one_line(model.name()),
                num(g.x),
                num(g.y),
                num(g.z),
                match args.digits {
                    Some(d) => format!("; numbers to {d} significant digits"),
                    None => String::new(),
                }
            )];
            title.extend(deviation_note(&system));
            let out = cf.render_with(&RenderOptions {
                style,
                digits: args.digits,
                frame: args.frame.as_deref(),
                title: &title,
            });
            vec![(output.cloned().unwrap_or_else(|| "-".into()), out)]
        }
    };
    if output.is_none() {
        return crate::format::print(&files[0].1);
    }
    let mut opened = Vec::with_capacity(files.len());
    for (path, text) in &files {
        let mut out = crate::output::Output::open(
            "--output",
            &path.to_string_lossy(),
            &[("the URDF", urdf)],
        )?;
        out.put(text.as_bytes())?;
        opened.push(out);
    }
    for out in opened {
        out.commit()?;
    }
    Ok(())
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
