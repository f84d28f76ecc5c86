//! `urdyn check`: lint a URDF (load errors, then physical warnings and errors).

use crate::error::CliError;
use crate::load::ModelArgs;
use clap::Args;
use serde_json::json;
use urdyn_urdf::{Level, lint};

/// Lint a URDF: what cannot be loaded, and what loads but looks physically wrong.
#[derive(Args, Debug)]
#[command(
    after_help = "Exit status: 0 clean (or warnings only), 1 errors found (or warnings with --strict), 2 the file does not load.\n\nExamples:\n  urdyn check robots/planar_3r.urdf\n  urdyn check robot.urdf --json --strict"
)]
pub struct CheckArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Machine-readable output: {"robot", "loaded", "error"?, "findings": [{"level", "subject", "message"}]}.
    #[arg(long)]
    pub json: bool,
    /// Fail (exit 1) on warnings too.
    #[arg(long)]
    pub strict: bool,
}

pub fn run(args: &CheckArgs) -> Result<(), CliError> {
    let path = args.model.urdf.display().to_string();
    let import = match args.model.load() {
        Ok(i) => i,
        Err(e) if args.json => {
            outln!(
                "{}",
                serde_json::to_string_pretty(
                    &json!({"robot": path, "loaded": false, "error": e.message, "findings": []})
                )?
            );
            return Err(CliError {
                message: format!("{path} does not load"),
                hint: None,
                code: 2,
            });
        }
        Err(e) => return Err(e),
    };
    // What the import had to assume or ignore that changes the physics, then the lint.
    let mut findings = import.report.warnings.clone();
    findings.extend(lint(&import.model));
    let errors = findings.iter().filter(|f| f.level == Level::Error).count();
    let warnings = findings.len() - errors;
    if args.json {
        let list: Vec<_> = findings
            .iter()
            .map(|f| json!({"level": if f.level == Level::Error { "error" } else { "warning" }, "subject": f.subject, "message": f.message}))
            .collect();
        outln!(
            "{}",
            serde_json::to_string_pretty(
                &json!({"robot": path, "loaded": true, "findings": list})
            )?
        );
    } else {
        for f in &findings {
            outln!(
                "{}: {}",
                if f.level == Level::Error {
                    "error"
                } else {
                    "warning"
                },
                urdyn_urdf::one_line(&f.to_string())
            );
        }
        outln!(
            "{}: loads; {errors} error(s), {warnings} warning(s)",
            urdyn_urdf::one_line(&path)
        );
    }
    if errors > 0 || (args.strict && warnings > 0) {
        return Err(CliError {
            message: format!("{path}: {errors} error(s), {warnings} warning(s)"),
            hint: None,
            code: 1,
        });
    }
    Ok(())
}
