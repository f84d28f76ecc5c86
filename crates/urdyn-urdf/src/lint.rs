//! Physical validation of a loaded model: what loads (as in Pinocchio) but looks wrong.
//!
//! The importer refuses what cannot be computed with (malformed numbers, broken trees,
//! negative masses, NaN); [`lint`] reports what is merely suspicious: inertias that are not
//! positive semi-definite or violate the triangle inequality, massless subtrees that make the
//! mass matrix singular, inverted joint limits, and magnitudes that suggest a unit mistake
//! (millimetres for metres, grams for kilograms).

use nalgebra::SymmetricEigen;
use std::fmt;
use urdyn_model::{JointModel, Model};

/// How serious a finding is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    /// Loads and computes, but is probably a modelling mistake.
    Warning,
    /// Computes, but some results are undefined (e.g. forward dynamics with a singular M).
    Error,
}

/// One finding about one link or joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Finding {
    /// Severity.
    pub level: Level,
    /// `link 'x'` or `joint 'y'`.
    pub subject: String,
    /// What is wrong, with the numbers.
    pub message: String,
}

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.subject, self.message)
    }
}

/// The principal moments about the centre of mass (ascending) and the round-off scale of
/// their computation (`I_c` comes from `Ī + m[c]²`, so `m|c|²` bounds its cancellation).
fn principal_moments(i: &urdyn_spatial::SpatialInertia) -> ([f64; 3], f64) {
    let eig = SymmetricEigen::new(i.inertia_about_com()).eigenvalues;
    let mut e = [eig[0], eig[1], eig[2]];
    e.sort_by(f64::total_cmp);
    let scale = e[2]
        .abs()
        .max(i.mass * i.com().map_or(0.0, |c| c.norm_squared()))
        .max(f64::MIN_POSITIVE);
    (e, scale)
}

/// Why `inertia` is one no body can have (rotational inertia about the centre of mass not
/// positive semi-definite beyond round-off, or a negative mass), or `None`.
pub fn impossible_inertia(inertia: &urdyn_spatial::SpatialInertia) -> Option<String> {
    if inertia.mass < 0.0 {
        return Some(format!(
            "inertia is physically impossible: negative mass {:e} kg",
            inertia.mass
        ));
    }
    let (e, scale) = principal_moments(inertia);
    (e[0] < -1e-9 * scale).then(|| {
        format!(
            "inertia is physically impossible: not positive semi-definite (principal moments {:.3e}, {:.3e}, {:.3e} kg·m²); the mass matrix may be indefinite and forward dynamics meaningless",
            e[0], e[1], e[2]
        )
    })
}

/// The first moving body of `model` whose inertia — its links' merged, as the dynamics use
/// it — is physically impossible (see [`impossible_inertia`]), as a finding naming it: with
/// one, kinetic energy can be negative and M indefinite. A link whose own inertia is
/// impossible but whose body's is not (a tiny antenna fixed to a heavy base, as in TIAGo's
/// URDF) is only a `check` error: the dynamics are those of a physical body.
pub fn first_impossible_inertia(model: &Model) -> Option<Finding> {
    (1..model.nbodies()).find_map(|b| {
        let message = impossible_inertia(&model.inertias()[b])?;
        Some(Finding {
            level: Level::Error,
            subject: format!("body '{}'", model.body_names()[b]),
            message,
        })
    })
}

/// Lints `model` (see the module documentation). Findings are in model order.
pub fn lint(model: &Model) -> Vec<Finding> {
    let mut out = Vec::new();
    let mut push = |level, subject: String, message: String| {
        out.push(Finding {
            level,
            subject,
            message,
        })
    };
    for (_, f) in model.link_frames() {
        let Some(i) = &f.inertia else { continue };
        let subject = format!("link '{}'", f.name);
        let ic = i.inertia_about_com();
        let (e, scale) = principal_moments(i);
        if let Some(message) = impossible_inertia(i) {
            push(Level::Error, subject.clone(), message);
        } else if e[0] + e[1] < e[2] - 1e-6 * scale {
            push(
                Level::Warning,
                subject.clone(),
                format!(
                    "principal moments {:.3e}, {:.3e}, {:.3e} kg·m² violate the triangle inequality (no rigid body has them)",
                    e[0], e[1], e[2]
                ),
            );
        }
        if i.mass == 0.0 && ic.norm() > 0.0 {
            push(
                Level::Warning,
                subject.clone(),
                "zero mass but non-zero rotational inertia".into(),
            );
        }
        if i.mass > 1e4 {
            push(
                Level::Warning,
                subject.clone(),
                format!(
                    "mass {} kg is huge for a robot link (grams for kilograms?)",
                    i.mass
                ),
            );
        } else if i.mass > 0.0 && i.mass < 1e-6 {
            push(
                Level::Warning,
                subject.clone(),
                format!("mass {:e} kg is tiny (kilograms for grams?)", i.mass),
            );
        }
        if let Some(c) = i.com() {
            if c.norm() > 10.0 {
                push(
                    Level::Warning,
                    subject.clone(),
                    format!(
                        "centre of mass {:.3} m from the link frame (millimetres for metres?)",
                        c.norm()
                    ),
                );
            }
            if i.mass > 0.0 && e[2] > i.mass * 100.0 {
                push(
                    Level::Warning,
                    subject.clone(),
                    format!(
                        "inertia {:.3e} kg·m² means a radius of gyration over 10 m (g·mm² or kg·mm²?)",
                        e[2]
                    ),
                );
            }
        }
    }
    for b in 1..model.nbodies() {
        let j = &model.joints()[b];
        let subject = format!("joint '{}'", j.name());
        if j.placement().translation.norm() > 10.0 {
            push(
                Level::Warning,
                subject.clone(),
                format!(
                    "origin {:.3} m from its parent frame (millimetres for metres?)",
                    j.placement().translation.norm()
                ),
            );
        }
        if j.kind().is_scalar() && j.limits().lower > j.limits().upper {
            push(
                Level::Warning,
                subject.clone(),
                format!(
                    "lower limit {} > upper limit {}",
                    j.limits().lower,
                    j.limits().upper
                ),
            );
        }
        if j.limits().effort < 0.0 {
            push(
                Level::Warning,
                subject.clone(),
                format!(
                    "negative effort limit {} (a magnitude is meant)",
                    j.limits().effort
                ),
            );
        }
        if j.limits().velocity < 0.0 {
            push(
                Level::Warning,
                subject.clone(),
                format!(
                    "negative velocity limit {} (a magnitude is meant)",
                    j.limits().velocity
                ),
            );
        }
    }
    // Bodies whose whole subtree is massless make M singular.
    let n = model.nbodies();
    let (mut mass, mut rot) = (vec![0.0f64; n], vec![0.0f64; n]);
    for b in (1..n).rev() {
        mass[b] += model.inertias()[b].mass;
        rot[b] += model.inertias()[b].rotational.norm();
        let p = model.parents()[b];
        mass[p] += mass[b];
        rot[p] += rot[b];
    }
    for b in 1..n {
        if mass[b] == 0.0 && rot[b] == 0.0 && model.joints()[b].mimic().is_none() {
            push(
                Level::Error,
                format!("joint '{}'", model.joints()[b].name()),
                format!(
                    "moves only massless links (body '{}' and its subtree): the mass matrix is singular and forward dynamics is undefined",
                    model.body_names()[b]
                ),
            );
        }
    }
    out
}
