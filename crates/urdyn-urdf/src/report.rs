//! The import report: what the importer merged, assumed, ignored, or found suspicious.

use std::fmt;
use urdyn_model::{FrameKind, Model, one_line};

/// What happened while importing a URDF. `Display` renders it as an indented text report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ImportReport {
    /// Robot name.
    pub robot: String,
    /// Summary line (links, joints, bodies, dofs, mass).
    pub summary: String,
    /// Fixed joints whose child link was merged into a body (its frame and inertia kept).
    pub merged: Vec<String>,
    /// Defaults the importer had to assume (no `<inertial>`, no `<axis>`, mimic handling).
    pub assumed: Vec<String>,
    /// Elements that play no part in dynamics and were skipped.
    pub ignored: Vec<String>,
    /// Values that load but look physically wrong.
    pub suspicious: Vec<String>,
    /// The items of `assumed` and `ignored` that change the physics (a joint without `<axis>`
    /// moving about x, a `<mimic>` naming no joint leaving an independent joint): `urdyn check`
    /// reports them as warnings, with the lint's findings.
    pub warnings: Vec<crate::lint::Finding>,
}

impl ImportReport {
    pub(crate) fn fill_from_model(&mut self, model: &Model, robot: &urdf_rs::Robot) {
        let nfixed = robot
            .joints
            .iter()
            .filter(|j| j.joint_type == urdf_rs::JointType::Fixed)
            .count();
        self.summary = format!(
            "{} links, {} joints ({} fixed), {} moving bodies, nq = {}, nv = {}, total mass {:.6} kg{}",
            robot.links.len(),
            robot.joints.len(),
            nfixed,
            model.nbodies() - 1,
            model.nq(),
            model.nv(),
            model.total_mass(),
            if model.fixed_mass() > 0.0 {
                format!(
                    " moving (+ {:.6} kg welded to the world)",
                    model.fixed_mass()
                )
            } else {
                String::new()
            }
        );
        if model.floating_base() {
            self.assumed.push(format!(
                "root link '{}' attached to the world by floating joint 'root_joint'",
                model.root_link()
            ));
        }
        // Link frames by name: one pass, not a search per fixed joint.
        let link_frames: std::collections::HashMap<&str, &urdyn_model::Frame> = model
            .frames()
            .iter()
            .filter(|f| f.kind == FrameKind::Link)
            .map(|f| (f.name.as_str(), f))
            .collect();
        for j in robot
            .joints
            .iter()
            .filter(|j| j.joint_type == urdf_rs::JointType::Fixed)
        {
            if let Some(f) = link_frames.get(j.child.link.as_str()) {
                self.merged.push(format!(
                    "fixed joint '{}': link '{}' merged into body '{}'",
                    j.name,
                    j.child.link,
                    model.body_names()[f.body]
                ));
            }
        }
        self.suspicious = crate::lint::lint(model)
            .into_iter()
            .map(|f| f.to_string())
            .collect();
    }
}

impl fmt::Display for ImportReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "import report for '{}'", one_line(&self.robot))?;
        writeln!(f, "  {}", one_line(&self.summary))?;
        for (title, items) in [
            ("merged", &self.merged),
            ("assumed", &self.assumed),
            ("ignored", &self.ignored),
            ("suspicious", &self.suspicious),
        ] {
            if items.is_empty() {
                writeln!(f, "  {title}: none")?;
            } else {
                writeln!(f, "  {title}:")?;
                for i in items {
                    writeln!(f, "    - {}", one_line(i))?;
                }
            }
        }
        Ok(())
    }
}
