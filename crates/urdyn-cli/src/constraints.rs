//! Constraint declarations in JSON: the `"contacts"` key of `eval` input and the
//! `--constraints FILE` of `eval` and `simulate` (URDF cannot express closed loops).
//!
//! A constraints file is `{"constraints": [ENTRY, …], "proximal"?: {"mu", "max_iter",
//! "tolerance"}}`; an `ENTRY` is
//!
//! ```text
//! {"frame": NAME, "type": "3d" | "6d", "reference"?: "local" | "world" | "local_world_aligned",
//!  "name"?: NAME, "placement"?: {"xyz": [x,y,z], "rpy": [r,p,y]},
//!  "frame2"?: NAME, "placement2"?: {"xyz", "rpy"}, "anchor"?: {"xyz", "rpy"},
//!  "kp"?: NUMBER, "kd"?: NUMBER}
//! ```
//!
//! `frame2` makes a loop closure (c₂ = frame2 · placement2); without it the frame is in
//! contact with the world, and `anchor` (world placement of c₂) enables the Baumgarte
//! position term. Defaults: reference `local`, identity placements, no anchor, `kp = kd = 0`.

use crate::error::CliError;
use serde::Deserialize;
use urdyn::{
    ConstraintKind, ConstraintSet, ConstraintSpec, JacobianConvention, Model, ProximalSettings,
    Transform,
};

/// Largest constraints file read, bytes.
pub const MAX_CONSTRAINTS_FILE_BYTES: u64 = 16 << 20;
/// Most constraints in one set (and at most `urdyn::constraint::MAX_CONSTRAINT_ROWS` rows).
pub const MAX_CONSTRAINTS: usize = 1024;

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct PlacementIn {
    #[serde(default)]
    xyz: Option<[f64; 3]>,
    #[serde(default)]
    rpy: Option<[f64; 3]>,
}

/// One constraint as written in JSON.
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct ConstraintIn {
    frame: String,
    #[serde(rename = "type")]
    kind: String,
    #[serde(default)]
    reference: Option<String>,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    placement: Option<PlacementIn>,
    #[serde(default)]
    frame2: Option<String>,
    #[serde(default)]
    placement2: Option<PlacementIn>,
    #[serde(default)]
    anchor: Option<PlacementIn>,
    #[serde(default)]
    kp: Option<f64>,
    #[serde(default)]
    kd: Option<f64>,
}

/// Proximal settings as written in JSON.
#[derive(Deserialize, Debug, Clone, Default)]
#[serde(deny_unknown_fields)]
pub struct ProximalIn {
    #[serde(default)]
    mu: Option<f64>,
    #[serde(default)]
    max_iter: Option<usize>,
    #[serde(default)]
    tolerance: Option<f64>,
}

impl ProximalIn {
    /// The settings (defaults where absent), checked.
    pub fn settings(&self, what: &str) -> Result<ProximalSettings, CliError> {
        let d = ProximalSettings::default();
        let s = ProximalSettings {
            mu: self.mu.unwrap_or(d.mu),
            max_iter: self.max_iter.unwrap_or(d.max_iter),
            tolerance: self.tolerance.unwrap_or(d.tolerance),
        };
        s.check()
            .map_err(|e| CliError::new(format!("{what}: {e}")))?;
        Ok(s)
    }
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct FileIn {
    constraints: Vec<ConstraintIn>,
    #[serde(default)]
    proximal: Option<ProximalIn>,
}

fn placement(what: &str, p: &Option<PlacementIn>) -> Result<Option<Transform>, CliError> {
    let Some(p) = p else { return Ok(None) };
    let xyz = p.xyz.unwrap_or([0.0; 3]);
    let rpy = p.rpy.unwrap_or([0.0; 3]);
    if let Some(v) = xyz.iter().chain(&rpy).find(|v| !v.is_finite()) {
        return Err(CliError::new(format!("{what}: {v} is not a finite number")));
    }
    Ok(Some(Transform::new(
        urdyn::spatial::rpy_to_matrix(rpy[0], rpy[1], rpy[2]),
        xyz.into(),
    )))
}

/// Parses the constraint kind `"3d"`/`"6d"`.
pub fn kind(what: &str, s: &str) -> Result<ConstraintKind, CliError> {
    match s {
        "3d" => Ok(ConstraintKind::Point),
        "6d" => Ok(ConstraintKind::Frame),
        other => Err(CliError::new(format!(
            "{what}: type '{other}' is not one of \"3d\", \"6d\""
        ))),
    }
}

/// Parses a reference `"local"`, `"world"`, `"local_world_aligned"`.
pub fn reference(what: &str, s: &str) -> Result<JacobianConvention, CliError> {
    match s {
        "local" => Ok(JacobianConvention::Local),
        "world" => Ok(JacobianConvention::World),
        "local_world_aligned" => Ok(JacobianConvention::WorldAligned),
        other => Err(CliError::new(format!(
            "{what}: reference '{other}' is not one of \"local\", \"world\", \"local_world_aligned\""
        ))),
    }
}

/// The specs of JSON entries (`what` prefixes the messages: "contacts", the file name).
pub fn specs(what: &str, entries: &[ConstraintIn]) -> Result<Vec<ConstraintSpec>, CliError> {
    if entries.len() > MAX_CONSTRAINTS {
        return Err(CliError::new(format!(
            "{what}: {} constraints, more than the limit of {MAX_CONSTRAINTS}",
            entries.len()
        )));
    }
    entries
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let at = format!("{what}[{i}]");
            let kind = kind(&at, &e.kind)?;
            let reference = reference(&at, e.reference.as_deref().unwrap_or("local"))?;
            if e.frame2.is_some() && e.anchor.is_some() {
                return Err(CliError::new(format!(
                    "{at}: 'anchor' is for contacts with the world; a loop closure places c2 with 'placement2'"
                )));
            }
            if e.frame2.is_none() && e.placement2.is_some() {
                return Err(CliError::new(format!(
                    "{at}: 'placement2' needs 'frame2' (for a contact's world placement use 'anchor')"
                )));
            }
            Ok(ConstraintSpec {
                name: e.name.clone(),
                kind,
                frame1: e.frame.clone(),
                placement1: placement(&format!("{at}.placement"), &e.placement)?.unwrap_or_default(),
                frame2: e.frame2.clone(),
                placement2: if e.frame2.is_some() {
                    placement(&format!("{at}.placement2"), &e.placement2)?
                } else {
                    placement(&format!("{at}.anchor"), &e.anchor)?
                },
                reference,
                kp: e.kp.unwrap_or(0.0),
                kd: e.kd.unwrap_or(0.0),
            })
        })
        .collect()
}

/// The validated set of `specs` on `model`.
pub fn set(what: &str, model: &Model, specs: &[ConstraintSpec]) -> Result<ConstraintSet, CliError> {
    ConstraintSet::new(model, specs).map_err(|e| {
        let msg = format!("{what}: {e}");
        match e {
            urdyn::ConstraintError::UnknownFrame { .. } => {
                CliError::new(msg).hint("`urdyn inspect ROBOT.urdf` lists the frames")
            }
            _ => CliError::new(msg),
        }
    })
}

/// Reads a constraints file: its entries and proximal settings.
pub fn read_file(
    path: &std::path::Path,
) -> Result<(Vec<ConstraintSpec>, ProximalSettings), CliError> {
    let name = path.display().to_string();
    let meta =
        std::fs::metadata(path).map_err(|e| CliError::new(format!("cannot read {name}: {e}")))?;
    if !meta.is_file() {
        return Err(CliError::new(format!(
            "cannot read {name}: not a regular file (devices, fifos and directories are not read)"
        )));
    }
    if meta.len() > MAX_CONSTRAINTS_FILE_BYTES {
        return Err(CliError::new(format!(
            "{name}: {} bytes, more than the {MAX_CONSTRAINTS_FILE_BYTES}-byte limit of a constraints file",
            meta.len()
        )));
    }
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("cannot read {name}: {e}")))?;
    parse_file(&name, &text)
}

/// Parses the text of a constraints file named `name`.
pub fn parse_file(
    name: &str,
    text: &str,
) -> Result<(Vec<ConstraintSpec>, ProximalSettings), CliError> {
    let file: FileIn = serde_json::from_str(text).map_err(|e| {
        CliError::new(format!("{name}: invalid constraints JSON: {e}"))
            .hint("see `urdyn eval --help` for the constraints file format")
    })?;
    let specs = specs(name, &file.constraints)?;
    let settings = file
        .proximal
        .unwrap_or_default()
        .settings(&format!("{name}: proximal"))?;
    Ok((specs, settings))
}
