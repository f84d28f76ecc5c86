//! Random planar models shared by the closed-form tests.

#![allow(dead_code)]

use nalgebra::{Matrix3, Vector3};
use urdyn_model::{BuildOptions, JointLimits, JointSpec, JointType, ModelBuilder, SplitMix64};
use urdyn_spatial::{SpatialInertia, Transform, rotation_about_axis};

/// A planar chain or tree in the world (x, y)-plane: 1–8 links, random lengths, masses,
/// centre-of-mass offsets (along and across the link), joint angle and position offsets,
/// revolute (±z) and prismatic (in-plane) joints, gravity in the plane.
pub fn random_planar(seed: u64, n: usize, branch: bool) -> urdyn_model::Model {
    let mut r = SplitMix64(seed);
    let mut b = ModelBuilder::new("random_planar");
    b.link("base", None);
    for i in 1..=n {
        let parent = if branch && i > 1 {
            format!("l{}", (r.next_f64() * i as f64) as usize).replace("l0", "base")
        } else if i == 1 {
            "base".into()
        } else {
            format!("l{}", i - 1)
        };
        let mass = r.uniform(0.1, 3.0);
        let com = Vector3::new(
            r.uniform(-0.5, 1.0),
            r.uniform(-0.3, 0.3),
            r.uniform(-0.1, 0.1),
        );
        let izz = r.uniform(0.0, 0.2);
        let ic = Matrix3::new(
            izz + 0.01,
            0.0,
            0.002,
            0.0,
            izz + 0.02,
            0.0,
            0.002,
            0.0,
            izz,
        );
        b.link(
            format!("l{i}"),
            Some(SpatialInertia::from_mass_com_inertia(mass, com, ic)),
        );
        let origin = Transform::new(
            rotation_about_axis(&Vector3::z(), r.uniform(-3.0, 3.0)),
            Vector3::new(
                r.uniform(-1.0, 1.0),
                r.uniform(-1.0, 1.0),
                r.uniform(-0.2, 0.2),
            ),
        );
        let limits = JointLimits {
            lower: -2.0,
            upper: 2.0,
            effort: 1.0,
            velocity: 1.0,
        };
        let joint_type = if r.next_f64() < 0.25 {
            let a = r.uniform(0.0, 6.28);
            JointType::Prismatic {
                axis: Vector3::new(a.cos(), a.sin(), 0.0),
                limits,
            }
        } else {
            let sign = if r.next_f64() < 0.3 { -1.0 } else { 1.0 };
            JointType::Revolute {
                axis: Vector3::new(0.0, 0.0, sign),
                limits,
            }
        };
        b.joint(JointSpec {
            name: format!("j{i}"),
            parent,
            child: format!("l{i}"),
            origin,
            joint_type,
            mimic: None,
        });
    }
    b.link("tool", None);
    b.joint(JointSpec {
        name: "tool_joint".into(),
        parent: format!("l{n}"),
        child: "tool".into(),
        origin: Transform::new(
            rotation_about_axis(&Vector3::z(), 0.4),
            Vector3::new(0.3, 0.1, 0.0),
        ),
        joint_type: JointType::Fixed,
        mimic: None,
    });
    let ga = r.uniform(0.0, 6.28);
    let opts = BuildOptions {
        gravity: Vector3::new(9.81 * ga.cos(), 9.81 * ga.sin(), -1.0),
        ..BuildOptions::default()
    };
    b.build(&opts).unwrap()
}

/// A random rotation (uniform enough for a test: Euler angles of random size).
fn random_rotation(r: &mut SplitMix64) -> Matrix3<f64> {
    let axis = Vector3::new(
        r.uniform(-1.0, 1.0),
        r.uniform(-1.0, 1.0),
        r.uniform(-1.0, 1.0),
    );
    rotation_about_axis(&axis.normalize(), r.uniform(-3.1, 3.1))
}

/// A planar chain or tree as a user writes it in any plane: the abstract planar model of
/// [`random_planar`] is embedded by a random world rotation (a fixed `mount` joint), every
/// link frame is turned by a random rotation so joint axes lie along random local axes (for
/// half the URDF planar joints a rotation about the plane normal, so the normal is the joint's
/// z, as Pinocchio reads them), some links are welded on by fixed joints with random frames and masses, bodies
/// sit at random offsets along the normal, gravity points anywhere, and some revolute joints
/// mimic others with integer multipliers.
pub fn random_embedded_planar(
    seed: u64,
    n: usize,
    branch: bool,
    mimic: bool,
) -> urdyn_model::Model {
    random_embedded_planar_on(seed, n, branch, mimic, false)
}

/// [`random_embedded_planar`], with `planar_root` the first joint a URDF planar joint (a
/// hopper or a biped on a planar root).
pub fn random_embedded_planar_on(
    seed: u64,
    n: usize,
    branch: bool,
    mimic: bool,
    planar_root: bool,
) -> urdyn_model::Model {
    let mut r = SplitMix64(seed ^ 0x9e37_79b9_7f4a_7c15);
    let mut b = ModelBuilder::new("random_embedded_planar");
    let world_r = random_rotation(&mut r);
    b.link("world", None);
    b.link("base", None);
    b.joint(JointSpec {
        name: "mount".into(),
        parent: "world".into(),
        child: "base".into(),
        origin: Transform::new(
            world_r,
            Vector3::new(
                r.uniform(-2.0, 2.0),
                r.uniform(-2.0, 2.0),
                r.uniform(-2.0, 2.0),
            ),
        ),
        joint_type: JointType::Fixed,
        mimic: None,
    });
    // Rotation of each link frame relative to its plane frame (plane frame: z = normal).
    let mut frame_rot: Vec<(String, Matrix3<f64>)> = vec![("base".into(), Matrix3::identity())];
    let limits = JointLimits {
        lower: -2.0,
        upper: 2.0,
        effort: 1.0,
        velocity: 1.0,
    };
    let mut revolute: Vec<String> = Vec::new();
    for i in 1..=n {
        let parent_idx = if branch && i > 1 {
            (r.next_f64() * frame_rot.len() as f64) as usize
        } else {
            frame_rot.len() - 1
        };
        let (mut parent, mut qp) = frame_rot[parent_idx].clone();
        // Sometimes a welded link in between, with its own frame and mass.
        if r.next_f64() < 0.3 {
            let qf = random_rotation(&mut r);
            let name = format!("w{i}");
            let com = Vector3::new(
                r.uniform(-0.3, 0.3),
                r.uniform(-0.3, 0.3),
                r.uniform(-0.1, 0.1),
            );
            b.link(
                name.clone(),
                Some(SpatialInertia::from_mass_com_inertia(
                    r.uniform(0.1, 1.0),
                    qf.transpose() * com,
                    qf.transpose() * Matrix3::from_diagonal(&Vector3::new(0.02, 0.03, 0.04)) * qf,
                )),
            );
            b.joint(JointSpec {
                name: format!("weld{i}"),
                parent: parent.clone(),
                child: name.clone(),
                origin: Transform::new(
                    qp.transpose() * rotation_about_axis(&Vector3::z(), r.uniform(-3.0, 3.0)) * qf,
                    qp.transpose()
                        * Vector3::new(
                            r.uniform(-0.5, 0.5),
                            r.uniform(-0.5, 0.5),
                            r.uniform(-0.3, 0.3),
                        ),
                ),
                joint_type: JointType::Fixed,
                mimic: None,
            });
            parent = name;
            qp = qf;
        }
        let u = r.next_f64();
        let kind = if planar_root && i == 1 {
            2 // planar
        } else if u < 0.2 {
            1 // prismatic
        } else if u < 0.3 && !mimic {
            2 // planar
        } else {
            0 // revolute
        };
        // Half the planar joints have their normal along the joint's z (turned about it, or
        // flipped), the others along whatever axis the random link frame gives.
        let planar_z = kind == 2 && r.next_f64() < 0.5;
        let qj = if planar_z {
            let flip = if r.next_f64() < 0.5 {
                Matrix3::identity()
            } else {
                rotation_about_axis(&Vector3::x(), std::f64::consts::PI)
            };
            rotation_about_axis(&Vector3::z(), r.uniform(-3.0, 3.0)) * flip
        } else {
            random_rotation(&mut r)
        };
        let mass = r.uniform(0.1, 3.0);
        let com = Vector3::new(
            r.uniform(-0.5, 1.0),
            r.uniform(-0.3, 0.3),
            r.uniform(-0.1, 0.1),
        );
        let ic = Matrix3::new(
            0.03,
            0.004,
            0.002,
            0.004,
            0.05,
            -0.003,
            0.002,
            -0.003,
            r.uniform(0.01, 0.2),
        );
        let name = format!("l{i}");
        b.link(
            name.clone(),
            Some(SpatialInertia::from_mass_com_inertia(
                mass,
                qj.transpose() * com,
                qj.transpose() * ic * qj,
            )),
        );
        let origin = Transform::new(
            qp.transpose() * rotation_about_axis(&Vector3::z(), r.uniform(-3.0, 3.0)) * qj,
            qp.transpose()
                * Vector3::new(
                    r.uniform(-1.0, 1.0),
                    r.uniform(-1.0, 1.0),
                    r.uniform(-0.2, 0.2),
                ),
        );
        let joint_type = match kind {
            1 => {
                let a = r.uniform(0.0, 6.28);
                JointType::Prismatic {
                    axis: qj.transpose() * Vector3::new(a.cos(), a.sin(), 0.0),
                    limits,
                }
            }
            2 => JointType::Planar {
                axis: qj.transpose() * Vector3::z(),
            },
            _ => {
                let sign = if r.next_f64() < 0.4 { -1.0 } else { 1.0 };
                JointType::Revolute {
                    axis: qj.transpose() * Vector3::new(0.0, 0.0, sign),
                    limits,
                }
            }
        };
        let mimic_spec =
            (mimic && kind == 0 && !revolute.is_empty() && r.next_f64() < 0.4).then(|| {
                let master = revolute[(r.next_f64() * revolute.len() as f64) as usize].clone();
                let k = [1.0, -1.0, 2.0][(r.next_f64() * 3.0) as usize];
                urdyn_model::MimicSpec {
                    joint: master,
                    coupling: urdyn_model::Coupling {
                        multiplier: k,
                        offset: r.uniform(-0.5, 0.5),
                    },
                }
            });
        if kind == 0 && mimic_spec.is_none() {
            revolute.push(format!("j{i}"));
        }
        b.joint(JointSpec {
            name: format!("j{i}"),
            parent,
            child: name.clone(),
            origin,
            joint_type,
            mimic: mimic_spec,
        });
        frame_rot.push((name, qj));
    }
    let (last, ql) = frame_rot.last().unwrap().clone();
    b.link("tool", None);
    b.joint(JointSpec {
        name: "tool_joint".into(),
        parent: last,
        child: "tool".into(),
        origin: Transform::new(
            random_rotation(&mut r),
            ql.transpose() * Vector3::new(0.3, 0.1, 0.05),
        ),
        joint_type: JointType::Fixed,
        mimic: None,
    });
    let g = Vector3::new(
        r.uniform(-1.0, 1.0),
        r.uniform(-1.0, 1.0),
        r.uniform(-1.0, 1.0),
    );
    let opts = BuildOptions {
        gravity: g.normalize() * 9.81,
        ..BuildOptions::default()
    };
    b.build(&opts).unwrap()
}
