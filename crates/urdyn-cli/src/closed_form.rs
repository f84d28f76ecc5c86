//! `urdyn derive` and `urdyn compare`: the closed-form planar model of a URDF.

use crate::error::CliError;
use crate::load::ModelArgs;
use clap::Args;
use urdyn_reference::{PlanarSystem, Style, compare, derive};

/// Print the closed-form equations of a planar model.
#[derive(Args, Debug)]
#[command(
    after_help = "Gravity defaults to (0, -9.81, 0) here, in the plane of an xy-planar arm.\n\nExamples:\n  urdyn derive robots/planar_2r.urdf --symbolic\n  urdyn derive robots/planar_3r.urdf --symbolic --latex\n  urdyn derive my_planar_arm.urdf            # numeric coefficients from the URDF"
)]
pub struct DeriveArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Render LaTeX instead of plain text.
    #[arg(long)]
    pub latex: bool,
    /// Use the paper's symbols (Lᵢ, mᵢ, g, …) instead of numbers (serial arms along x).
    #[arg(long)]
    pub symbolic: bool,
}

/// Compare the closed form with the recursive algorithms at seeded random states.
#[derive(Args, Debug)]
#[command(
    after_help = "Exit status 1 if any quantity differs by more than the tolerance.\nGravity defaults to (0, -9.81, 0) here.\n\nExamples:\n  urdyn compare robots/planar_2r.urdf\n  urdyn compare robots/planar_3r.urdf --states 1000 --seed 7"
)]
pub struct CompareArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Number of random states.
    #[arg(long, default_value_t = 100)]
    pub states: usize,
    /// Seed of the random states.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Compare the symbolic form (paper's parameters) instead of the numeric one.
    #[arg(long)]
    pub symbolic: bool,
    /// Relative tolerance.
    #[arg(long, default_value_t = 1e-12)]
    pub tolerance: f64,
}

fn load_planar(args: &ModelArgs) -> Result<urdyn::Model, CliError> {
    let mut a = args.clone();
    if a.gravity.is_none() {
        a.gravity = Some("0,-9.81,0".into());
    }
    Ok(a.load()?.model)
}

fn system(model: &urdyn::Model, symbolic: bool) -> Result<PlanarSystem, CliError> {
    let s = if symbolic {
        PlanarSystem::symbolic(model)
    } else {
        PlanarSystem::numeric(model)
    };
    s.map_err(|e| CliError::new(e.to_string()).hint("closed forms exist for models moving in the world xy-plane: revolute joints about ±z, prismatic joints in the plane"))
}

pub fn run_derive(args: &DeriveArgs) -> Result<(), CliError> {
    let model = load_planar(&args.model)?;
    let cf = derive(&system(&model, args.symbolic)?, !args.symbolic);
    let g = model.gravity;
    println!(
        "closed form of '{}' (gravity [{} {} {}] m/s², q = [{}])",
        model.name,
        g.x,
        g.y,
        g.z,
        model.coordinate_names().join(", ")
    );
    print!(
        "{}",
        cf.render(if args.latex {
            Style::Latex
        } else {
            Style::Text
        })
    );
    Ok(())
}

pub fn run_compare(args: &CompareArgs) -> Result<(), CliError> {
    let model = load_planar(&args.model)?;
    let cf = derive(&system(&model, args.symbolic)?, !args.symbolic);
    let c = compare(&model, &cf, args.states, args.seed);
    println!(
        "closed form vs recursive for '{}': {} states, seed {}, tolerance {:e} (relative)",
        model.name, c.states, args.seed, args.tolerance
    );
    println!(
        "  {:<8} {:>12} {:>12}  status",
        "quantity", "max abs", "max rel"
    );
    for q in &c.quantities {
        let ok = q.max_rel <= args.tolerance || q.max_abs <= 1e-14;
        println!(
            "  {:<8} {:>12.3e} {:>12.3e}  {}",
            q.name,
            q.max_abs,
            q.max_rel,
            if ok { "ok" } else { "FAIL" }
        );
    }
    if c.passed(args.tolerance) {
        println!("agree");
        Ok(())
    } else {
        Err(CliError {
            message: "closed form and recursive algorithms disagree".into(),
            hint: None,
            code: 1,
        })
    }
}
