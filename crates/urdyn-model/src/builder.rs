//! Building a [`Model`] from links and joints given in any order (as a URDF lists them).

use crate::ModelError;
use crate::joint::{Axis, Coupling, Joint, JointKind, JointLimits, MimicOf};
use crate::model::{BuildOptions, Frame, FrameKind, MimicMode, Model};
use nalgebra::Vector3;
use std::collections::HashMap;
use urdyn_spatial::{SpatialInertia, Transform};

/// A link: name and inertia in the link frame (`None` = no `<inertial>`: massless).
#[derive(Clone, Debug, PartialEq)]
pub struct LinkSpec {
    /// Link name.
    pub name: String,
    /// Inertia in the link frame.
    pub inertia: Option<SpatialInertia>,
}

/// The type of a joint as written in a URDF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointType {
    /// Welds the child to the parent.
    Fixed,
    /// Rotation about `axis` (any non-zero vector, normalised on build) within limits.
    Revolute {
        /// Axis in the joint frame.
        axis: Vector3<f64>,
        /// Limits.
        limits: JointLimits,
    },
    /// Unlimited rotation about `axis`.
    Continuous {
        /// Axis in the joint frame.
        axis: Vector3<f64>,
    },
    /// Translation along `axis`.
    Prismatic {
        /// Axis in the joint frame.
        axis: Vector3<f64>,
        /// Limits.
        limits: JointLimits,
    },
    /// Planar motion; the plane normal `axis` must be ±z of the joint frame.
    Planar {
        /// Plane normal in the joint frame.
        axis: Vector3<f64>,
    },
    /// Free 6-DoF motion.
    Floating,
}

/// A joint: parent → child link, placement of the joint frame in the parent link frame.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Joint name.
    pub name: String,
    /// Parent link name.
    pub parent: String,
    /// Child link name.
    pub child: String,
    /// URDF `<origin>`: joint frame in the parent link frame.
    pub origin: Transform,
    /// Type, axis and limits.
    pub joint_type: JointType,
    /// `<mimic joint multiplier offset>`.
    pub mimic: Option<MimicSpec>,
}

/// A `<mimic>` tag.
#[derive(Clone, Debug, PartialEq)]
pub struct MimicSpec {
    /// The followed joint.
    pub joint: String,
    /// `q = multiplier · q_master + offset`.
    pub coupling: Coupling,
}

/// Collects links and joints, then [`ModelBuilder::build`]s the tree.
#[derive(Clone, Debug, Default)]
pub struct ModelBuilder {
    /// Robot name.
    pub name: String,
    /// Links in the order given.
    pub links: Vec<LinkSpec>,
    /// Joints in the order given.
    pub joints: Vec<JointSpec>,
}

fn finite_transform(t: &Transform) -> bool {
    t.rotation
        .iter()
        .chain(t.translation.iter())
        .all(|x| x.is_finite())
}

fn check_inertia(link: &LinkSpec) -> Result<(), ModelError> {
    if let Some(i) = &link.inertia {
        let finite = i.mass.is_finite()
            && i.first_moment.iter().all(|x| x.is_finite())
            && i.rotational.iter().all(|x| x.is_finite());
        if !finite {
            return Err(ModelError::NonFinite {
                owner: format!("link '{}'", link.name),
                what: "inertial",
            });
        }
        if i.mass < 0.0 {
            return Err(ModelError::NegativeMass {
                link: link.name.clone(),
                mass: i.mass,
            });
        }
    }
    Ok(())
}

fn unit_axis(joint: &str, axis: &Vector3<f64>) -> Result<Vector3<f64>, ModelError> {
    let n = axis.norm();
    if !n.is_finite() || n == 0.0 {
        return Err(ModelError::BadAxis(joint.to_string()));
    }
    Ok(axis / n)
}

impl ModelBuilder {
    /// An empty builder for a robot called `name`.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            ..Self::default()
        }
    }

    /// Adds a link.
    pub fn link(&mut self, name: impl Into<String>, inertia: Option<SpatialInertia>) -> &mut Self {
        self.links.push(LinkSpec {
            name: name.into(),
            inertia,
        });
        self
    }

    /// Adds a joint.
    pub fn joint(&mut self, spec: JointSpec) -> &mut Self {
        self.joints.push(spec);
        self
    }

    /// Validates the tree and builds the model: orders bodies depth-first from the root
    /// (siblings by joint name), merges fixed joints into their parent body (keeping a frame
    /// and the inertia of every link), resolves mimic chains and assigns coordinates.
    pub fn build(&self, options: &BuildOptions) -> Result<Model, ModelError> {
        if self.links.is_empty() {
            return Err(ModelError::Empty);
        }
        let mut link_index: HashMap<&str, usize> = HashMap::new();
        for (i, l) in self.links.iter().enumerate() {
            if link_index.insert(l.name.as_str(), i).is_some() {
                return Err(ModelError::DuplicateLink(l.name.clone()));
            }
            check_inertia(l)?;
        }
        let mut joint_index: HashMap<&str, usize> = HashMap::new();
        for (i, j) in self.joints.iter().enumerate() {
            if joint_index.insert(j.name.as_str(), i).is_some() {
                return Err(ModelError::DuplicateJoint(j.name.clone()));
            }
            if !finite_transform(&j.origin) {
                return Err(ModelError::NonFinite {
                    owner: format!("joint '{}'", j.name),
                    what: "origin",
                });
            }
        }

        // Parent/child structure.
        let mut parent_joint: Vec<Option<usize>> = vec![None; self.links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); self.links.len()];
        for (ji, j) in self.joints.iter().enumerate() {
            let p = *link_index
                .get(j.parent.as_str())
                .ok_or_else(|| ModelError::MissingLink {
                    joint: j.name.clone(),
                    role: "parent",
                    link: j.parent.clone(),
                })?;
            let c = *link_index
                .get(j.child.as_str())
                .ok_or_else(|| ModelError::MissingLink {
                    joint: j.name.clone(),
                    role: "child",
                    link: j.child.clone(),
                })?;
            if p == c {
                return Err(ModelError::Cycle(j.child.clone()));
            }
            if let Some(prev) = parent_joint[c] {
                return Err(ModelError::TwoParents {
                    link: j.child.clone(),
                    first: self.joints[prev].name.clone(),
                    second: j.name.clone(),
                });
            }
            parent_joint[c] = Some(ji);
            children[p].push(ji);
        }
        for ch in &mut children {
            ch.sort_by(|&a, &b| self.joints[a].name.cmp(&self.joints[b].name));
        }
        let roots: Vec<usize> = (0..self.links.len())
            .filter(|&l| parent_joint[l].is_none())
            .collect();
        match roots.len() {
            0 => return Err(ModelError::Cycle(self.links[0].name.clone())),
            1 => {}
            _ => {
                return Err(ModelError::MultipleRoots(
                    roots.iter().map(|&r| self.links[r].name.clone()).collect(),
                ));
            }
        }
        let root = roots[0];

        // Depth-first order of joints (pre-order, siblings by name).
        let mut order: Vec<usize> = Vec::with_capacity(self.joints.len());
        let mut stack: Vec<usize> = children[root].iter().rev().copied().collect();
        while let Some(ji) = stack.pop() {
            order.push(ji);
            let c = link_index[self.joints[ji].child.as_str()];
            stack.extend(children[c].iter().rev());
        }
        if order.len() != self.joints.len() {
            let unreached = (0..self.joints.len())
                .find(|ji| !order.contains(ji))
                .unwrap_or(0);
            return Err(ModelError::Cycle(self.joints[unreached].child.clone()));
        }

        // Joint kinds.
        let mut kinds: Vec<Option<(JointKind, JointLimits, &'static str)>> =
            Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            let k = match j.joint_type {
                JointType::Fixed => None,
                JointType::Revolute { axis, limits } => Some((
                    JointKind::Revolute(Axis::from_unit(unit_axis(&j.name, &axis)?)),
                    limits,
                    "revolute",
                )),
                JointType::Continuous { axis } => Some((
                    JointKind::Revolute(Axis::from_unit(unit_axis(&j.name, &axis)?)),
                    JointLimits::UNBOUNDED,
                    "continuous",
                )),
                JointType::Prismatic { axis, limits } => Some((
                    JointKind::Prismatic(Axis::from_unit(unit_axis(&j.name, &axis)?)),
                    limits,
                    "prismatic",
                )),
                JointType::Planar { axis } => {
                    let a = unit_axis(&j.name, &axis)?;
                    if (a.z.abs() - 1.0).abs() > 1e-12 {
                        return Err(ModelError::Unsupported {
                            joint: j.name.clone(),
                            reason: format!(
                                "planar joints must have their plane normal along the joint frame's z axis (axis is [{} {} {}]); rotate the joint <origin> instead",
                                axis.x, axis.y, axis.z
                            ),
                        });
                    }
                    Some((JointKind::Planar, JointLimits::UNBOUNDED, "planar"))
                }
                JointType::Floating => {
                    Some((JointKind::Floating, JointLimits::UNBOUNDED, "floating"))
                }
            };
            if let Some((_, lim, _)) = &k
                && (lim.lower.is_nan()
                    || lim.upper.is_nan()
                    || lim.effort.is_nan()
                    || lim.velocity.is_nan())
            {
                return Err(ModelError::NonFinite {
                    owner: format!("joint '{}'", j.name),
                    what: "limit",
                });
            }
            kinds.push(k);
        }

        // Mimic resolution: the ultimate master and composed coupling of each mimic joint.
        let mut mimic_of: Vec<Option<(usize, Coupling)>> = vec![None; self.joints.len()];
        if options.mimic == MimicMode::Follow {
            for (ji, j) in self.joints.iter().enumerate() {
                let Some(spec) = &j.mimic else { continue };
                if kinds[ji].is_none() {
                    // A <mimic> on a fixed joint has nothing to couple (urdfdom and Pinocchio
                    // ignore it too); the importer reports it.
                    continue;
                }
                if !spec.coupling.multiplier.is_finite() || !spec.coupling.offset.is_finite() {
                    return Err(ModelError::NonFinite {
                        owner: format!("joint '{}'", j.name),
                        what: "mimic coefficients",
                    });
                }
                let one_dof = |k: &Option<(JointKind, JointLimits, &'static str)>| {
                    matches!(
                        k,
                        Some((JointKind::Revolute(_) | JointKind::Prismatic(_), _, _))
                    )
                };
                if !one_dof(&kinds[ji]) {
                    return Err(ModelError::MimicInvalid {
                        joint: j.name.clone(),
                        reason: "only revolute, continuous and prismatic joints can mimic".into(),
                    });
                }
                let mut coupling = spec.coupling;
                let mut master_name = &spec.joint;
                let mut steps = 0;
                let master = loop {
                    let m = *joint_index.get(master_name.as_str()).ok_or_else(|| {
                        ModelError::MimicMissingMaster {
                            joint: j.name.clone(),
                            master: master_name.clone(),
                        }
                    })?;
                    if m == ji {
                        return Err(ModelError::MimicCycle(j.name.clone()));
                    }
                    if !one_dof(&kinds[m]) {
                        return Err(ModelError::MimicInvalid {
                            joint: j.name.clone(),
                            reason: format!(
                                "its master '{}' is not a revolute, continuous or prismatic joint",
                                master_name
                            ),
                        });
                    }
                    match &self.joints[m].mimic {
                        Some(next) => {
                            // q = k1 (k2 q' + b2) + b1
                            coupling = Coupling {
                                multiplier: coupling.multiplier * next.coupling.multiplier,
                                offset: coupling.multiplier * next.coupling.offset
                                    + coupling.offset,
                            };
                            master_name = &next.joint;
                            steps += 1;
                            if steps > self.joints.len() {
                                return Err(ModelError::MimicCycle(j.name.clone()));
                            }
                        }
                        None => break m,
                    }
                };
                if !coupling.multiplier.is_finite() || !coupling.offset.is_finite() {
                    return Err(ModelError::NonFinite {
                        owner: format!("joint '{}'", j.name),
                        what: "the mimic coupling composed along its mimic chain (the multipliers' product overflows)",
                    });
                }
                mimic_of[ji] = Some((master, coupling));
            }
        }

        // Bodies.
        let mut parents = vec![0usize];
        let mut joints = vec![Joint::new(
            "universe",
            JointKind::Floating,
            Transform::identity(),
            JointLimits::UNBOUNDED,
            "universe",
        )];
        let mut inertias = vec![SpatialInertia::zero()];
        let mut body_names = vec![if options.floating_base {
            "universe".to_string()
        } else {
            self.links[root].name.clone()
        }];
        let mut frames: Vec<Frame> = Vec::new();
        // (body, placement of the link frame in the body frame) per link.
        let mut link_body: Vec<(usize, Transform)> =
            vec![(0, Transform::identity()); self.links.len()];
        // Body per joint (for mimic index lookup), usize::MAX for fixed joints.
        let mut joint_body = vec![usize::MAX; self.joints.len()];
        if options.floating_base {
            parents.push(0);
            joints.push(Joint::new(
                "root_joint",
                JointKind::Floating,
                Transform::identity(),
                JointLimits::UNBOUNDED,
                "floating",
            ));
            inertias.push(SpatialInertia::zero());
            body_names.push(self.links[root].name.clone());
            link_body[root] = (1, Transform::identity());
        }
        let add_link_frame = |frames: &mut Vec<Frame>,
                              inertias: &mut Vec<SpatialInertia>,
                              l: usize,
                              body: usize,
                              placement: Transform| {
            let inertia = self.links[l].inertia;
            if let Some(i) = &inertia {
                inertias[body] += i.transformed(&placement);
            }
            frames.push(Frame {
                name: self.links[l].name.clone(),
                kind: FrameKind::Link,
                body,
                placement,
                inertia,
            });
        };
        let (rb, rp) = link_body[root];
        add_link_frame(&mut frames, &mut inertias, root, rb, rp);
        for &ji in &order {
            let j = &self.joints[ji];
            let p = link_index[j.parent.as_str()];
            let c = link_index[j.child.as_str()];
            let (pb, pp) = link_body[p];
            let placement = pp * j.origin;
            match kinds[ji] {
                None => link_body[c] = (pb, placement),
                Some((kind, limits, source_type)) => {
                    let b = parents.len();
                    parents.push(pb);
                    joints.push(Joint::new(&j.name, kind, placement, limits, source_type));
                    inertias.push(SpatialInertia::zero());
                    body_names.push(j.child.clone());
                    link_body[c] = (b, Transform::identity());
                    joint_body[ji] = b;
                }
            }
            let (cb, cp) = link_body[c];
            frames.push(Frame {
                name: j.name.clone(),
                kind: FrameKind::Joint,
                body: cb,
                placement: cp,
                inertia: None,
            });
            add_link_frame(&mut frames, &mut inertias, c, cb, cp);
        }

        // Coordinates: independent joints in body order, then mimic joints point at masters.
        let (mut nq, mut nv, mut nv_tree) = (0, 0, 0);
        let mut coordinate_bodies = Vec::new();
        let body_joint: HashMap<usize, usize> = joint_body
            .iter()
            .enumerate()
            .filter(|(_, b)| **b != usize::MAX)
            .map(|(j, b)| (*b, j))
            .collect();
        for (b, jt) in joints.iter_mut().enumerate().skip(1) {
            jt.idx_tree_v = nv_tree;
            nv_tree += jt.kind.nv();
            let is_mimic = body_joint.get(&b).is_some_and(|&ji| mimic_of[ji].is_some());
            if !is_mimic {
                jt.idx_q = nq;
                jt.idx_v = nv;
                nq += jt.kind.nq();
                nv += jt.kind.nv();
                coordinate_bodies.push(b);
            }
        }
        for (ji, m) in mimic_of.iter().enumerate() {
            if let Some((master, coupling)) = m {
                let mb = joint_body[*master];
                let (iq, iv) = (joints[mb].idx_q, joints[mb].idx_v);
                let name = joints[mb].name.clone();
                let jt = &mut joints[joint_body[ji]];
                jt.idx_q = iq;
                jt.idx_v = iv;
                jt.mimic = Some(MimicOf {
                    master: name,
                    coupling: *coupling,
                });
            }
        }

        // Numbers that overflow only once fixed joints are merged (origins of 1e155 m square to
        // infinity in the merged inertia) are refused here, naming the body.
        for b in 1..joints.len() {
            if !finite_transform(&joints[b].placement) {
                return Err(ModelError::NonFinite {
                    owner: format!("joint '{}'", joints[b].name),
                    what: "the placement composed with the fixed joints above it (it overflows)",
                });
            }
        }
        for (b, i) in inertias.iter().enumerate() {
            let finite = i.mass.is_finite()
                && i.first_moment.iter().all(|x| x.is_finite())
                && i.rotational.iter().all(|x| x.is_finite());
            if !finite {
                return Err(ModelError::NonFinite {
                    owner: format!("link '{}'", body_names[b]),
                    what: "the inertia merged from the links welded to it (it overflows)",
                });
            }
        }
        if let Some(f) = frames.iter().find(|f| !finite_transform(&f.placement)) {
            return Err(ModelError::NonFinite {
                owner: format!("link '{}'", f.name),
                what: "the frame placement composed with its fixed joints (it overflows)",
            });
        }
        if !options.gravity.iter().all(|x| x.is_finite()) {
            return Err(ModelError::NonFinite {
                owner: "the build options".into(),
                what: "gravity",
            });
        }
        let quaternion_indices = coordinate_bodies
            .iter()
            .filter(|&&b| joints[b].kind == JointKind::Floating)
            .map(|&b| joints[b].idx_q + 3)
            .collect();
        let mut nv_subtree: Vec<usize> = joints.iter().map(|j| j.kind.nv()).collect();
        nv_subtree[0] = 0;
        for b in (1..parents.len()).rev() {
            nv_subtree[parents[b]] += nv_subtree[b];
        }
        Ok(Model {
            nv_subtree,
            quaternion_indices,
            name: self.name.clone(),
            nq,
            nv,
            nv_tree,
            gravity: options.gravity,
            parents,
            joints,
            body_names,
            inertias,
            frames,
            coordinate_bodies,
            floating_base: options.floating_base,
            root_link: self.links[root].name.clone(),
        })
    }
}
