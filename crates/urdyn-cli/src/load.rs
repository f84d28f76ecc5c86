//! Loading a model from the command line's shared options.

use crate::error::CliError;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use urdyn::{BuildOptions, Import, MimicMode};

/// Mimic-joint handling on the command line.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum MimicArg {
    /// A mimic joint follows its master (reduced coordinates).
    Follow,
    /// Every joint is an independent DoF (Pinocchio's default).
    Independent,
}

/// Options shared by every command that loads a URDF.
#[derive(Args, Debug, Clone)]
pub struct ModelArgs {
    /// The URDF file: a regular file of at most 64 MiB (4 Mi XML nodes, 256 levels of
    /// nesting, 1024 attributes per element), UTF-8, UTF-16 with a byte-order mark, or Latin-1.
    pub urdf: PathBuf,
    /// Gravity in the world frame, m/s² [default: 0,0,-9.81].
    #[arg(long, value_name = "GX,GY,GZ", allow_hyphen_values = true)]
    pub gravity: Option<String>,
    /// Attach the root link to the world with a 6-DoF floating joint `root_joint`
    /// (q = [x, y, z, qx, qy, qz, qw], v = body-frame [v; ω]).
    #[arg(long)]
    pub floating_base: bool,
    /// How to treat `<mimic>` joints.
    #[arg(long, value_enum, default_value_t = MimicArg::Follow)]
    pub mimic: MimicArg,
    /// Compute dynamics even when a moving body's inertia (its links' merged, as the dynamics
    /// use it) is physically impossible (not positive semi-definite, negative mass): results
    /// such as a negative kinetic energy are then meaningless. Without it dynamics, eval,
    /// simulate, derive, compare and bench refuse such a model (exit 2, naming the body); a
    /// link whose own inertia is impossible inside a physical body (a tiny antenna fixed to a
    /// heavy base) is not refused. `urdyn check` lists every such link.
    #[arg(long)]
    pub allow_impossible_inertia: bool,
}

/// Parses `gx,gy,gz`.
pub fn parse_gravity(s: &str) -> Result<[f64; 3], CliError> {
    let v: Vec<f64> = crate::state::parse_numbers(s).map_err(|e| {
        CliError::new(format!("--gravity: {e}"))
            .hint("write three comma-separated numbers, e.g. --gravity 0,0,-9.81")
    })?;
    match v.as_slice() {
        [x, y, z] => Ok([*x, *y, *z]),
        _ => Err(
            CliError::new(format!("--gravity needs 3 numbers, got {}", v.len()))
                .hint("e.g. --gravity 0,0,-9.81"),
        ),
    }
}

impl ModelArgs {
    /// Loads the URDF with these options.
    pub fn load(&self) -> Result<Import, CliError> {
        let mut options = BuildOptions {
            floating_base: self.floating_base,
            mimic: match self.mimic {
                MimicArg::Follow => MimicMode::Follow,
                MimicArg::Independent => MimicMode::Independent,
            },
            ..BuildOptions::default()
        };
        if let Some(g) = &self.gravity {
            options.gravity = parse_gravity(g)?.into();
        }
        urdyn::model_from_file(&self.urdf, &options).map_err(|e| {
            let (message, hint) = match e {
                // These name the path themselves.
                urdyn::UrdfError::Io { .. } => (e.to_string(), "check the path"),
                urdyn::UrdfError::Encoding { .. } => (
                    e.to_string(),
                    "save the file as UTF-8 (or declare its encoding)",
                ),
                _ => (
                    format!("{}: {e}", self.urdf.display()),
                    "fix the URDF at the position given; `urdyn inspect` lists what loads",
                ),
            };
            CliError::new(message).hint(hint)
        })
    }
}

impl ModelArgs {
    /// [`ModelArgs::load`] for the commands that compute dynamics: a model with a physically
    /// impossible body inertia is refused, naming the body, unless `--allow-impossible-inertia`.
    pub fn load_dynamics(&self) -> Result<Import, CliError> {
        let import = self.load()?;
        if !self.allow_impossible_inertia
            && let Some(f) = urdyn_urdf::lint::first_impossible_inertia(&import.model)
        {
            return Err(CliError::new(format!("{}: {f}", self.urdf.display())).hint(
                "fix the <inertia> (`urdyn check` lists every such link), or pass \
                 --allow-impossible-inertia to compute anyway",
            ));
        }
        Ok(import)
    }
}

/// Most velocity coordinates for the commands that form dense `nv × nv` matrices (M, C, their
/// factor; `urdyn::Data::dynamics`): 16·nv² bytes, 400 MB at the limit (48·nv² with mimic
/// joints). The derivatives and M⁻¹ stop at `urdyn::DERIVATIVES_NV_LIMIT`. `fk`, `jacobian` and `draw` have no such limit.
pub const MAX_DENSE_NV: usize = 5000;

/// A [`urdyn::Data`] with the dense matrices but not the derivatives
/// (`urdyn::Data::dynamics`), refused above [`MAX_DENSE_NV`].
pub fn dense_data(model: &urdyn::Model) -> Result<urdyn::Data, CliError> {
    if model.nv() > MAX_DENSE_NV {
        return Err(CliError::new(format!(
            "'{}' has nv = {}: this command forms nv × nv matrices, limited to nv ≤ {MAX_DENSE_NV} ({} MB here)",
            model.name(),
            model.nv(),
            16 * model.nv() * model.nv() / 1_000_000
        ))
        .hint("fk, jacobian and draw work on models of any size"));
    }
    Ok(urdyn::Data::dynamics(model))
}
