//! The import report: what the importer merged, assumed, ignored, or found suspicious.

use nalgebra::SymmetricEigen;
use std::fmt;
use urdyn_model::{FrameKind, Model};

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
}

impl ImportReport {
    pub(crate) fn fill_from_model(&mut self, model: &Model, robot: &urdf_rs::Robot) {
        let nfixed = robot
            .joints
            .iter()
            .filter(|j| j.joint_type == urdf_rs::JointType::Fixed)
            .count();
        self.summary = format!(
            "{} links, {} joints ({} fixed), {} moving bodies, nq = {}, nv = {}, total mass {:.6} kg",
            robot.links.len(),
            robot.joints.len(),
            nfixed,
            model.nbodies() - 1,
            model.nq,
            model.nv,
            model.total_mass()
        );
        if model.floating_base {
            self.assumed.push(format!(
                "root link '{}' attached to the world by floating joint 'root_joint'",
                model.root_link
            ));
        }
        for j in robot
            .joints
            .iter()
            .filter(|j| j.joint_type == urdf_rs::JointType::Fixed)
        {
            if let Some(f) = model
                .frames
                .iter()
                .find(|f| f.kind == FrameKind::Link && f.name == j.child.link)
            {
                self.merged.push(format!(
                    "fixed joint '{}': link '{}' merged into body '{}'",
                    j.name, j.child.link, model.body_names[f.body]
                ));
            }
        }
        for (_, f) in model.link_frames() {
            let Some(i) = &f.inertia else { continue };
            let ic = i.inertia_about_com();
            let eig = SymmetricEigen::new(ic).eigenvalues;
            let mut e = [eig[0], eig[1], eig[2]];
            e.sort_by(f64::total_cmp);
            let scale = e[2].abs().max(f64::MIN_POSITIVE);
            if e[0] < -1e-9 * scale {
                self.suspicious.push(format!("link '{}': inertia is not positive semi-definite (principal moments {:.3e}, {:.3e}, {:.3e} kg·m²)", f.name, e[0], e[1], e[2]));
            } else if e[0] + e[1] < e[2] * (1.0 - 1e-6) {
                self.suspicious.push(format!("link '{}': principal moments {:.3e}, {:.3e}, {:.3e} kg·m² violate the triangle inequality", f.name, e[0], e[1], e[2]));
            }
            if i.mass == 0.0 && ic.norm() > 0.0 {
                self.suspicious.push(format!(
                    "link '{}': zero mass but non-zero rotational inertia",
                    f.name
                ));
            }
        }
        // Bodies whose whole subtree is massless make M singular.
        let mut subtree = vec![0.0f64; model.nbodies()];
        let mut subtree_inertia = vec![0.0f64; model.nbodies()];
        for b in (1..model.nbodies()).rev() {
            subtree[b] += model.inertias[b].mass;
            subtree_inertia[b] += model.inertias[b].rotational.norm();
            let p = model.parents[b];
            subtree[p] += subtree[b];
            subtree_inertia[p] += subtree_inertia[b];
        }
        for b in 1..model.nbodies() {
            if subtree[b] == 0.0 && subtree_inertia[b] == 0.0 && model.joints[b].mimic.is_none() {
                self.suspicious.push(format!(
                    "joint '{}' moves only massless links (body '{}' and its subtree): the mass matrix is singular and forward dynamics will fail",
                    model.joints[b].name, model.body_names[b]
                ));
            }
        }
    }
}

impl fmt::Display for ImportReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "import report for '{}'", self.robot)?;
        writeln!(f, "  {}", self.summary)?;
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
                    writeln!(f, "    - {i}")?;
                }
            }
        }
        Ok(())
    }
}
