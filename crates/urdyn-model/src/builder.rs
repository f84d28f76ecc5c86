//! Building a [`Model`] from links and joints given in any order (as a URDF lists them).

use crate::error::Owner;
use crate::joint::{Axis, Coupling, Joint, JointKind, JointLimits, JointModel, MimicOf};
use crate::model::{BuildOptions, Frame, FrameKind, MimicMode, Model, next_model_id};
use crate::{MimicMap, ModelError};
use nalgebra::{Matrix3, Vector3};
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
    /// Planar motion in the plane normal to `axis` (see [`planar_joint_frame`]).
    Planar {
        /// Plane normal in the joint frame.
        axis: Vector3<f64>,
    },
    /// Free 6-DoF motion.
    Floating,
    /// Screw motion about `axis`: rotation `q` rad with translation `pitch · q` m along it
    /// (SDF `screw`; not a URDF type).
    Helical {
        /// Axis in the joint frame.
        axis: Vector3<f64>,
        /// m/rad.
        pitch: f64,
        /// Limits (rad).
        limits: JointLimits,
    },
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

fn finite_inertia(i: &SpatialInertia) -> bool {
    i.mass.is_finite()
        && i.first_moment.iter().all(|x| x.is_finite())
        && i.rotational.iter().all(|x| x.is_finite())
}

fn check_inertia(link: &LinkSpec) -> Result<(), ModelError> {
    if let Some(i) = &link.inertia {
        if !finite_inertia(i) {
            return Err(ModelError::NonFinite {
                owner: Owner::Link(link.name.clone()),
                what: "inertial",
            });
        }
        if i.mass < 0.0 {
            return Err(ModelError::NegativeMass {
                link: link.name.clone(),
                mass: i.mass,
            });
        }
        subnormal_entry(
            &link.name,
            i.mass,
            i.first_moment.as_slice(),
            i.rotational.as_slice(),
        )?;
    }
    Ok(())
}

/// Refuses a subnormal entry of an inertia (in the order mass, first moment, rotational).
pub(crate) fn subnormal_entry(
    link: &str,
    mass: f64,
    first_moment: &[f64],
    rotational: &[f64],
) -> Result<(), ModelError> {
    let parts: [(&'static str, &[f64]); 3] = [
        ("mass", std::slice::from_ref(&mass)),
        ("first moment", first_moment),
        ("rotational inertia", rotational),
    ];
    for (what, xs) in parts {
        if let Some(&value) = xs.iter().find(|x| x.is_subnormal()) {
            return Err(ModelError::Subnormal {
                link: link.to_string(),
                what,
                value,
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

/// Stage 1: names, parent/child structure, the root and the depth-first joint order.
struct Topology<'a> {
    link_index: HashMap<&'a str, usize>,
    joint_index: HashMap<&'a str, usize>,
    root: usize,
    /// Joints in depth-first pre-order from the root, siblings by name.
    order: Vec<usize>,
    /// Parent and child link of each joint.
    ends: Vec<(usize, usize)>,
}

/// Stage 2: what each joint moves (`None`: fixed).
#[derive(Clone, Copy)]
struct Moving {
    kind: JointKind,
    limits: JointLimits,
    source_type: &'static str,
    /// For a planar joint whose axis is not ±z: the rotation from the joint frame to the
    /// frame the joint moves in (see [`planar_joint_frame`]).
    joint_frame: Option<Matrix3<f64>>,
}

/// The frame a URDF planar joint moves in, as a rotation `R` from the joint frame: the joint
/// moves in the xy-plane of `R` (`q = [x, y, θ]` along `R`'s x and y axes, θ about `R`'s z).
///
/// * axis `±z` (within 1e-12): `None`, the joint frame itself — its xy-plane, θ about +z, as
///   Pinocchio and the ROS tools read a planar joint (they ignore the axis);
/// * any other axis `a`: the smallest rotation taking z onto `a` (about `z × a`), so the plane
///   is the one normal to `a` and θ turns about `+a`.
///
/// The child link keeps its URDF frame: the body frame of the joint is the link frame turned
/// by `R`, and the link frame sits in it at `Rᵀ`, so at `q = 0` the link is where the URDF
/// puts it.
pub fn planar_joint_frame(axis: &Vector3<f64>) -> Option<Matrix3<f64>> {
    let a = axis.normalize();
    if (a.z.abs() - 1.0).abs() <= 1e-12 {
        return None;
    }
    nalgebra::Rotation3::rotation_between(&Vector3::z(), &a).map(|r| r.into_inner())
}

/// Stage 3: the bodies (fixed joints merged), their inertias and all frames.
struct Bodies {
    parents: Vec<usize>,
    joints: Vec<Joint>,
    inertias: Vec<SpatialInertia>,
    body_names: Vec<String>,
    frames: Vec<Frame>,
    /// Body of each joint of the spec (`None` for fixed joints).
    joint_body: Vec<Option<usize>>,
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

    /// Validates the tree and builds the model, in stages: topology (depth-first from the
    /// root, siblings by joint name), joint kinds, mimic resolution, bodies (fixed joints
    /// merged into their parent body, keeping a frame and the inertia of every link), then
    /// coordinates and the mimic map.
    pub fn build(&self, options: &BuildOptions) -> Result<Model, ModelError> {
        if !options.gravity.iter().all(|x| x.is_finite()) {
            return Err(ModelError::NonFinite {
                owner: Owner::Options,
                what: "gravity",
            });
        }
        let topology = self.topology()?;
        let moving = self.joint_kinds()?;
        let mimic = match options.mimic {
            MimicMode::Follow => self.resolve_mimic(&topology, &moving)?,
            MimicMode::Independent => vec![None; self.joints.len()],
        };
        let bodies = self.bodies(&topology, &moving, options);
        check_merged(&bodies)?;
        Ok(self.assemble(bodies, &mimic, &topology, options))
    }

    fn topology(&self) -> Result<Topology<'_>, ModelError> {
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
                    owner: Owner::Joint(j.name.clone()),
                    what: "origin",
                });
            }
        }
        let mut parent_joint: Vec<Option<usize>> = vec![None; self.links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); self.links.len()];
        let mut ends = Vec::with_capacity(self.joints.len());
        for (ji, j) in self.joints.iter().enumerate() {
            let find = |role: &'static str, link: &String| {
                link_index
                    .get(link.as_str())
                    .copied()
                    .ok_or_else(|| ModelError::MissingLink {
                        joint: j.name.clone(),
                        role,
                        link: link.clone(),
                    })
            };
            let (p, c) = (find("parent", &j.parent)?, find("child", &j.child)?);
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
            ends.push((p, c));
        }
        for ch in &mut children {
            ch.sort_by(|&a, &b| self.joints[a].name.cmp(&self.joints[b].name));
        }
        let roots: Vec<usize> = (0..self.links.len())
            .filter(|&l| parent_joint[l].is_none())
            .collect();
        let root = match roots.as_slice() {
            [] => return Err(ModelError::Cycle(self.links[0].name.clone())),
            [r] => *r,
            _ => {
                return Err(ModelError::MultipleRoots(
                    roots.iter().map(|&r| self.links[r].name.clone()).collect(),
                ));
            }
        };
        let mut order: Vec<usize> = Vec::with_capacity(self.joints.len());
        let mut stack: Vec<usize> = children[root].iter().rev().copied().collect();
        while let Some(ji) = stack.pop() {
            order.push(ji);
            stack.extend(children[ends[ji].1].iter().rev());
        }
        if order.len() != self.joints.len() {
            let mut reached = vec![false; self.joints.len()];
            for &ji in &order {
                reached[ji] = true;
            }
            let unreached = reached.iter().position(|r| !r).unwrap_or(0);
            return Err(ModelError::Cycle(self.joints[unreached].child.clone()));
        }
        Ok(Topology {
            link_index,
            joint_index,
            root,
            order,
            ends,
        })
    }

    fn joint_kinds(&self) -> Result<Vec<Option<Moving>>, ModelError> {
        let mut out = Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            let moving = |kind, limits, source_type| {
                Some(Moving {
                    kind,
                    limits,
                    source_type,
                    joint_frame: None,
                })
            };
            let axis = |a: &Vector3<f64>| unit_axis(&j.name, a).map(Axis::from_unit);
            let m = match &j.joint_type {
                JointType::Fixed => None,
                JointType::Revolute { axis: a, limits } => {
                    moving(JointKind::revolute(axis(a)?), *limits, "revolute")
                }
                JointType::Continuous { axis: a } => moving(
                    JointKind::revolute(axis(a)?),
                    JointLimits::UNBOUNDED,
                    "continuous",
                ),
                JointType::Prismatic { axis: a, limits } => {
                    moving(JointKind::prismatic(axis(a)?), *limits, "prismatic")
                }
                JointType::Helical {
                    axis: a,
                    pitch,
                    limits,
                } => {
                    if !pitch.is_finite() {
                        return Err(ModelError::NonFinite {
                            owner: Owner::Joint(j.name.clone()),
                            what: "pitch",
                        });
                    }
                    moving(JointKind::helical(axis(a)?, *pitch), *limits, "helical")
                }
                JointType::Planar { axis: a } => {
                    let a = unit_axis(&j.name, a)?;
                    Some(Moving {
                        kind: JointKind::PLANAR,
                        limits: JointLimits::UNBOUNDED,
                        source_type: "planar",
                        joint_frame: planar_joint_frame(&a),
                    })
                }
                JointType::Floating => {
                    moving(JointKind::FLOATING, JointLimits::UNBOUNDED, "floating")
                }
            };
            if let Some(Moving { limits: l, .. }) = &m
                && (l.lower.is_nan()
                    || l.upper.is_nan()
                    || l.effort.is_nan()
                    || l.velocity.is_nan())
            {
                return Err(ModelError::NonFinite {
                    owner: Owner::Joint(j.name.clone()),
                    what: "limit",
                });
            }
            out.push(m);
        }
        Ok(out)
    }

    /// The ultimate master and composed coupling of each mimic joint (follow mode).
    fn resolve_mimic(
        &self,
        topology: &Topology<'_>,
        moving: &[Option<Moving>],
    ) -> Result<Vec<Option<(usize, Coupling)>>, ModelError> {
        let mut out = vec![None; self.joints.len()];
        let scalar = |ji: usize| moving[ji].is_some_and(|m| m.kind.is_scalar());
        for (ji, j) in self.joints.iter().enumerate() {
            let Some(spec) = &j.mimic else { continue };
            if moving[ji].is_none() {
                // A <mimic> on a fixed joint has nothing to couple (urdfdom and Pinocchio
                // ignore it too); the importer reports it.
                continue;
            }
            if !spec.coupling.multiplier.is_finite() || !spec.coupling.offset.is_finite() {
                return Err(ModelError::NonFinite {
                    owner: Owner::Joint(j.name.clone()),
                    what: "mimic coefficients",
                });
            }
            if !scalar(ji) {
                return Err(ModelError::MimicInvalid {
                    joint: j.name.clone(),
                    reason: "only one-coordinate joints (revolute, continuous, prismatic, helical) can mimic".into(),
                });
            }
            let mut coupling = spec.coupling;
            let mut master_name = &spec.joint;
            let mut steps = 0;
            let master = loop {
                let m = *topology
                    .joint_index
                    .get(master_name.as_str())
                    .ok_or_else(|| ModelError::MimicMissingMaster {
                        joint: j.name.clone(),
                        master: master_name.clone(),
                    })?;
                if m == ji {
                    return Err(ModelError::MimicCycle(j.name.clone()));
                }
                if !scalar(m) {
                    return Err(ModelError::MimicInvalid {
                        joint: j.name.clone(),
                        reason: format!(
                            "its master '{master_name}' is not a one-coordinate moving joint"
                        ),
                    });
                }
                match &self.joints[m].mimic {
                    Some(next) => {
                        // q = k1 (k2 q' + b2) + b1
                        coupling = Coupling {
                            multiplier: coupling.multiplier * next.coupling.multiplier,
                            offset: coupling.multiplier * next.coupling.offset + coupling.offset,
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
                    owner: Owner::Joint(j.name.clone()),
                    what: "the mimic coupling composed along its mimic chain (the multipliers' product overflows)",
                });
            }
            out[ji] = Some((master, coupling));
        }
        Ok(out)
    }

    fn bodies(
        &self,
        topology: &Topology<'_>,
        moving: &[Option<Moving>],
        options: &BuildOptions,
    ) -> Bodies {
        let root = topology.root;
        let world_joint = Joint::new(
            "universe",
            JointKind::FLOATING,
            Transform::identity(),
            JointLimits::UNBOUNDED,
            "universe",
        );
        let mut b = Bodies {
            parents: vec![0],
            joints: vec![world_joint],
            inertias: vec![SpatialInertia::zero()],
            body_names: vec![if options.floating_base {
                "universe".to_string()
            } else {
                self.links[root].name.clone()
            }],
            frames: Vec::new(),
            joint_body: vec![None; self.joints.len()],
        };
        // (body, placement of the link frame in the body frame) per link.
        let mut link_body: Vec<(usize, Transform)> =
            vec![(0, Transform::identity()); self.links.len()];
        if options.floating_base {
            b.parents.push(0);
            b.joints.push(Joint::new(
                "root_joint",
                JointKind::FLOATING,
                Transform::identity(),
                JointLimits::UNBOUNDED,
                "floating",
            ));
            b.inertias.push(SpatialInertia::zero());
            b.body_names.push(self.links[root].name.clone());
            link_body[root] = (1, Transform::identity());
        }
        let add_link_frame = |b: &mut Bodies, l: usize, body: usize, placement: Transform| {
            let inertia = self.links[l].inertia;
            if let Some(i) = &inertia {
                b.inertias[body] += i.transformed(&placement);
            }
            b.frames.push(Frame {
                name: self.links[l].name.clone(),
                kind: FrameKind::Link,
                body,
                placement,
                inertia,
            });
        };
        let (rb, rp) = link_body[root];
        add_link_frame(&mut b, root, rb, rp);
        for &ji in &topology.order {
            let j = &self.joints[ji];
            let (p, c) = topology.ends[ji];
            let (pb, pp) = link_body[p];
            let placement = pp * j.origin;
            match moving[ji] {
                None => link_body[c] = (pb, placement),
                Some(m) => {
                    let body = b.parents.len();
                    b.parents.push(pb);
                    let turn = |r: Matrix3<f64>| Transform::new(r, Vector3::zeros());
                    let (placement, link) = match m.joint_frame {
                        None => (placement, Transform::identity()),
                        Some(r) => (placement * turn(r), turn(r.transpose())),
                    };
                    b.joints.push(Joint::new(
                        &j.name,
                        m.kind,
                        placement,
                        m.limits,
                        m.source_type,
                    ));
                    b.inertias.push(SpatialInertia::zero());
                    b.body_names.push(j.child.clone());
                    link_body[c] = (body, link);
                    b.joint_body[ji] = Some(body);
                }
            }
            let (cb, cp) = link_body[c];
            b.frames.push(Frame {
                name: j.name.clone(),
                kind: FrameKind::Joint,
                body: cb,
                placement: cp,
                inertia: None,
            });
            add_link_frame(&mut b, c, cb, cp);
        }
        debug_assert_eq!(topology.link_index.len(), self.links.len());
        b
    }

    /// Stage 5: coordinates (tree and model), the mimic map, the derived caches.
    fn assemble(
        &self,
        mut b: Bodies,
        mimic: &[Option<(usize, Coupling)>],
        topology: &Topology<'_>,
        options: &BuildOptions,
    ) -> Model {
        let nb = b.parents.len();
        // Mimic coupling per body.
        let mut body_mimic: Vec<Option<(usize, Coupling)>> = vec![None; nb];
        for (ji, m) in mimic.iter().enumerate() {
            if let Some((master, coupling)) = m
                && let (Some(body), Some(master_body)) = (b.joint_body[ji], b.joint_body[*master])
            {
                body_mimic[body] = Some((master_body, *coupling));
            }
        }
        let (mut nq, mut nv, mut nq_tree, mut nv_tree) = (0, 0, 0, 0);
        let mut coordinate_bodies = Vec::new();
        for body in 1..nb {
            let jt = &mut b.joints[body];
            jt.set_tree_indices(nq_tree, nv_tree);
            nq_tree += jt.nq();
            nv_tree += jt.nv();
            if body_mimic[body].is_none() {
                jt.set_indices(nq, nv);
                nq += jt.nq();
                nv += jt.nv();
                coordinate_bodies.push(body);
            }
        }
        let mut q_source = Vec::with_capacity(nq_tree);
        let mut v_source = Vec::with_capacity(nv_tree);
        for body in 1..nb {
            match body_mimic[body] {
                Some((mb, coupling)) => {
                    let (iq, iv) = (b.joints[mb].idx_q(), b.joints[mb].idx_v());
                    let master = b.joints[mb].name().to_string();
                    let jt = &mut b.joints[body];
                    jt.set_indices(iq, iv);
                    jt.set_mimic(MimicOf { master, coupling });
                    q_source.push((iq, coupling.multiplier, coupling.offset));
                    v_source.push((iv, coupling.multiplier));
                }
                None => {
                    let jt = &b.joints[body];
                    q_source.extend((0..jt.nq()).map(|k| (jt.idx_q() + k, 1.0, 0.0)));
                    v_source.extend((0..jt.nv()).map(|k| (jt.idx_v() + k, 1.0)));
                }
            }
        }
        let quaternions = coordinate_bodies
            .iter()
            .filter_map(|&body| {
                let j = &b.joints[body];
                j.kind().unit_quaternion().map(|o| (j.idx_q() + o, body))
            })
            .collect();
        let mut nv_subtree: Vec<usize> = b.joints.iter().map(|j| j.nv()).collect();
        nv_subtree[0] = 0;
        for body in (1..nb).rev() {
            nv_subtree[b.parents[body]] += nv_subtree[body];
        }
        let mut parent_columns = vec![crate::model::NO_COLUMN; nv_tree];
        for body in 1..nb {
            let j = &b.joints[body];
            let mut above = b.parents[body];
            while above != 0 && b.joints[above].nv() == 0 {
                above = b.parents[above];
            }
            let mut prev = if above == 0 {
                crate::model::NO_COLUMN
            } else {
                let a = &b.joints[above];
                a.idx_v_tree() + a.nv() - 1
            };
            for c in j.idx_v_tree()..j.idx_v_tree() + j.nv() {
                parent_columns[c] = prev;
                prev = c;
            }
        }
        Model {
            id: next_model_id(),
            name: self.name.clone(),
            nq,
            nv,
            nq_tree,
            nv_tree,
            gravity: options.gravity,
            parents: b.parents,
            joints: b.joints,
            body_names: b.body_names,
            inertias: b.inertias,
            frames: b.frames,
            coordinate_bodies,
            floating_base: options.floating_base,
            root_link: self.links[topology.root].name.clone(),
            quaternions,
            nv_subtree,
            parent_columns,
            mimic: MimicMap::new(q_source, v_source, nq, nv),
        }
    }
}

/// Numbers that overflow only once fixed joints are merged (origins of 1e155 m square to
/// infinity in the merged inertia) are refused, naming the body.
fn check_merged(b: &Bodies) -> Result<(), ModelError> {
    for j in &b.joints[1..] {
        if !finite_transform(j.placement()) {
            return Err(ModelError::NonFinite {
                owner: Owner::Joint(j.name().to_string()),
                what: "the placement composed with the fixed joints above it (it overflows)",
            });
        }
    }
    for (body, i) in b.inertias.iter().enumerate() {
        if !finite_inertia(i) {
            return Err(ModelError::NonFinite {
                owner: Owner::Link(b.body_names[body].clone()),
                what: "the inertia merged from the links welded to it (it overflows)",
            });
        }
    }
    if let Some(f) = b.frames.iter().find(|f| !finite_transform(&f.placement)) {
        return Err(ModelError::NonFinite {
            owner: Owner::Link(f.name.clone()),
            what: "the frame placement composed with its fixed joints (it overflows)",
        });
    }
    Ok(())
}
