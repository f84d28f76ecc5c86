//! Reading joint vectors from the command line: `0.3,-1.2` in model order, or
//! `shoulder=0.3,elbow=-1.2` by joint name (unnamed joints take their neutral value).

use crate::error::CliError;
use urdyn::JointModel;
use urdyn::Model;

/// Which space a vector lives in.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Space {
    /// Configuration, length nq.
    Configuration,
    /// Velocity-like (q̇, q̈, τ), length nv.
    Velocity,
}

/// Parses comma- or space-separated finite numbers.
pub fn parse_numbers(s: &str) -> Result<Vec<f64>, String> {
    s.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| match t.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(format!("'{t}' is not finite")),
            Err(_) => Err(format!("'{t}' is not a number")),
        })
        .collect()
}

/// Parses a joint vector given on the command line as `flag` (for messages).
pub fn parse_vector(
    model: &Model,
    flag: &str,
    text: Option<&str>,
    space: Space,
) -> Result<Vec<f64>, CliError> {
    let mut out = match space {
        Space::Configuration => model.neutral_configuration(),
        Space::Velocity => vec![0.0; model.nv()],
    };
    let Some(text) = text else { return Ok(out) };
    let expected = out.len();
    let names = model.coordinate_names().join(",");
    if text.contains('=') {
        let mut given: Vec<&str> = Vec::new();
        for item in text.split(',').filter(|t| !t.trim().is_empty()) {
            let (name, value) = item.split_once('=').ok_or_else(|| {
                CliError::new(format!("{flag}: '{item}' is not NAME=VALUE"))
                    .hint("mix no plain numbers with NAME=VALUE pairs")
            })?;
            let (_, joint) = model.coordinate_joint(name.trim()).ok_or_else(|| {
                CliError::new(format!("{flag}: unknown joint '{}'", name.trim()))
                    .hint(format!("the joints with coordinates are: {names}"))
            })?;
            if given.contains(&name.trim()) {
                return Err(CliError::new(format!(
                    "{flag}: joint '{}' is given twice",
                    name.trim()
                )));
            }
            given.push(name.trim());
            if !joint.kind().is_scalar() {
                return Err(CliError::new(format!(
                    "{flag}: joint '{}' has several coordinates; give the whole vector in model order",
                    joint.name()
                )));
            }
            let v = parse_numbers(value).map_err(|e| CliError::new(format!("{flag}: {e}")))?;
            if v.len() != 1 {
                return Err(CliError::new(format!(
                    "{flag}: joint '{}' takes one value",
                    joint.name()
                )));
            }
            let idx = if space == Space::Configuration {
                joint.idx_q()
            } else {
                joint.idx_v()
            };
            out[idx] = v[0];
        }
        return Ok(out);
    }
    let v = parse_numbers(text).map_err(|e| CliError::new(format!("{flag}: {e}")))?;
    if v.len() != expected {
        return Err(CliError::new(format!(
            "{flag} has {} values, the model needs {expected}",
            v.len()
        ))
        .hint(format!("model order: {names} (or give NAME=VALUE pairs)")));
    }
    Ok(v)
}

/// The frame `name` for `--frame`, warning on standard error when a link and a joint share
/// the name (the link's frame is used).
pub fn frame_arg(model: &Model, name: &str) -> Result<usize, CliError> {
    let f = model
        .frame_id(name)
        .map_err(|e| CliError::new(e.to_string()).hint("`urdyn inspect` lists the frames"))?;
    let kinds = model.frames().iter().filter(|fr| fr.name == name).count();
    if kinds > 1 {
        errln!(
            "warning: '{name}' names both a link and a joint; using the link's frame (they coincide for a joint's child link)"
        );
    }
    Ok(f)
}
