//! `urdyn`: rigid-body dynamics of any URDF from the terminal.

use clap::{Parser, Subcommand};
use urdyn_cli::error::CliError;
use urdyn_cli::{
    bench, check, closed_form, codegen, draw, dynamics, eval, inspect, simulate, view,
};

/// URDF-driven rigid-body dynamics: kinematics, Jacobians, M, C, g, h, inverse and forward
/// dynamics of any URDF.
#[derive(Parser)]
#[command(
    name = "urdyn",
    version,
    about,
    after_help = "Run `urdyn <command> --help` for the options and examples of each command.\n\nLimits: URDF files up to 64 MiB (4 Mi XML nodes, 256 levels, 1024 attributes per element),\nregular files only; dynamics, eval, simulate, bench and compare form nv x nv matrices and take\nnv <= 5000 (fk, jacobian and draw have no such limit); derive and compare at most 24\ncoordinates. Errors: one line and a hint, exit status 2 (1 for a failed compare or check)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the kinematic tree (bodies, joints, frames, masses) and the import report.
    Inspect(inspect::InspectArgs),
    /// Print M, C, g, h and τ = RNEA(q, q̇, q̈) at one state, labelled by joint.
    Dynamics(dynamics::DynamicsArgs),
    /// Print the world placement of every link frame (or of the frames named).
    Fk(dynamics::FkArgs),
    /// Print the Jacobian of a frame in a chosen convention.
    Jacobian(dynamics::JacobianArgs),
    /// Evaluate many states from a JSON file: M, C, g, h, τ, q̈, energies, FK, Jacobians.
    Eval(eval::EvalArgs),
    /// Print the closed-form equations (FK, J, M, C, g) of a planar model, or write them as code.
    Derive(closed_form::DeriveArgs),
    /// Compare the closed form with the recursive algorithms at random states.
    Compare(closed_form::CompareArgs),
    /// Write straight-line code for this robot: a Rust crate or a C99 .c/.h pair.
    Codegen(codegen::CodegenArgs),
    /// Time every algorithm (median and min ns per call) on random states.
    Bench(bench::BenchArgs),
    /// Integrate the forward dynamics (ABA) and write a CSV trajectory (and an SVG plot).
    Simulate(simulate::SimulateArgs),
    /// Draw the robot at a configuration as an SVG picture.
    Draw(draw::DrawArgs),
    /// Lint a URDF: load errors, suspicious inertias, limits and units.
    Check(check::CheckArgs),
    /// Show the robot in 3-D in a web browser, with its dynamics (a local server).
    View(view::ViewArgs),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Inspect(a) => inspect::run(&a),
        Command::Dynamics(a) => dynamics::run_dynamics(&a),
        Command::Fk(a) => dynamics::run_fk(&a),
        Command::Jacobian(a) => dynamics::run_jacobian(&a),
        Command::Eval(a) => eval::run(&a),
        Command::Derive(a) => closed_form::run_derive(&a),
        Command::Compare(a) => closed_form::run_compare(&a),
        Command::Bench(a) => bench::run(&a),
        Command::Codegen(a) => codegen::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Draw(a) => draw::run(&a),
        Command::Check(a) => check::run(&a),
        Command::View(a) => view::run(&a),
    };
    if let Err(e) = result {
        report(&e);
        std::process::exit(e.exit_code());
    }
}

fn report(e: &CliError) {
    urdyn_cli::errln!("error: {}", shown(&e.message));
    if let Some(h) = &e.hint {
        urdyn_cli::errln!("  hint: {}", shown(h));
    }
}

/// Longest error message printed, characters.
const MAX_MESSAGE_CHARS: usize = 2000;

/// A message as printed: one line (control and bidirectional-override characters escaped by
/// `urdyn_urdf::one_line`) truncated to [`MAX_MESSAGE_CHARS`].
fn shown(message: &str) -> String {
    let total = message.chars().count();
    let kept: String = message.chars().take(MAX_MESSAGE_CHARS).collect();
    let mut s = urdyn_urdf::one_line(&kept).into_owned();
    if total > MAX_MESSAGE_CHARS {
        s.push_str(&format!(
            "… ({} more characters)",
            total - MAX_MESSAGE_CHARS
        ));
    }
    s
}
