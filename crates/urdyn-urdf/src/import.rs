//! From URDF text to a [`Model`] and an [`ImportReport`].

use crate::error::{Position, UrdfError};
use crate::report::ImportReport;
use crate::scan::{Scan, scan};
use nalgebra::{Matrix3, Vector3};
use urdyn_model::{
    BuildOptions, Coupling, JointLimits, JointSpec, JointType, MimicMode, MimicSpec, Model,
    ModelBuilder, ModelError, Owner,
};
use urdyn_spatial::{SpatialInertia, Transform, rpy_to_matrix};

/// A model together with what the importer did to build it.
#[derive(Clone, Debug)]
pub struct Import {
    /// The model.
    pub model: Model,
    /// Merged, assumed, ignored and suspicious items.
    pub report: ImportReport,
}

/// Reads a URDF file (see [`model_from_str`]).
///
/// Only regular files of at most [`MAX_URDF_BYTES`](crate::MAX_URDF_BYTES) are read (a device,
/// a fifo or a directory is refused before anything is read). The text may be UTF-8 (with or
/// without a byte-order mark), UTF-16 with a byte-order mark, or — when it is not valid UTF-8 —
/// ISO-8859-1 (Latin-1), as urdfdom reads such bytes; the import report says which.
pub fn model_from_file(
    path: impl AsRef<std::path::Path>,
    options: &BuildOptions,
) -> Result<Import, UrdfError> {
    let path = path.as_ref();
    let (text, note) = read_text(path)?;
    let mut import = model_from_str(&text, options)?;
    if let Some(n) = note {
        import.report.assumed.insert(0, n);
    }
    Ok(import)
}

/// Reads a URDF file as text, with the checks and decodings of [`model_from_file`] (regular
/// file, size limit, UTF-8/UTF-16/Latin-1): for callers that keep the text (e.g. to rebuild the
/// model elsewhere with [`model_from_str`]).
pub fn read_urdf_text(path: impl AsRef<std::path::Path>) -> Result<String, UrdfError> {
    read_text(path.as_ref()).map(|(text, _)| text)
}

/// Reads a regular file of bounded size as text, decoding UTF-16 (byte-order mark) and
/// Latin-1 (not UTF-8); returns the text and a note when it was not plain UTF-8.
pub(crate) fn read_text(path: &std::path::Path) -> Result<(String, Option<String>), UrdfError> {
    use std::io::Read;
    let io = |source: std::io::Error| UrdfError::Io {
        path: path.display().to_string(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(io(std::io::Error::other(
            "not a regular file (devices, fifos and directories are not read)",
        )));
    }
    let limit = crate::MAX_URDF_BYTES as u64;
    if meta.len() > limit {
        return Err(UrdfError::TooLarge {
            what: format!("{} bytes", meta.len()),
            limit: format!("{limit} bytes"),
        });
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    std::fs::File::open(path)
        .map_err(io)?
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(UrdfError::TooLarge {
            what: "more bytes than the limit".into(),
            limit: format!("{limit} bytes"),
        });
    }
    let enc_err = |message: String| UrdfError::Encoding {
        path: path.display().to_string(),
        message,
    };
    let utf16 = |le: bool| -> Result<String, UrdfError> {
        if bytes.len() % 2 != 0 {
            return Err(enc_err(
                "UTF-16 text (byte-order mark) with an odd number of bytes".into(),
            ));
        }
        let units = bytes[2..].chunks_exact(2).map(|c| {
            if le {
                u16::from_le_bytes([c[0], c[1]])
            } else {
                u16::from_be_bytes([c[0], c[1]])
            }
        });
        char::decode_utf16(units)
            .collect::<Result<String, _>>()
            .map_err(|e| enc_err(format!("invalid UTF-16 text: {e}")))
    };
    match bytes.as_slice() {
        [0xFF, 0xFE, ..] => Ok((
            utf16(true)?,
            Some("the file is UTF-16 (little endian): decoded".into()),
        )),
        [0xFE, 0xFF, ..] => Ok((
            utf16(false)?,
            Some("the file is UTF-16 (big endian): decoded".into()),
        )),
        [0xEF, 0xBB, 0xBF, rest @ ..] => String::from_utf8(rest.to_vec())
            .map(|s| (s, None))
            .map_err(|e| {
                enc_err(format!(
                    "the file starts with a UTF-8 byte-order mark but is not valid UTF-8 ({e})"
                ))
            }),
        _ => match String::from_utf8(bytes) {
            Ok(s) => Ok((s, None)),
            Err(e) => {
                let bytes = e.into_bytes();
                if bytes.contains(&0) {
                    return Err(enc_err(
                        "binary data (NUL bytes), not text in UTF-8, UTF-16 or ISO-8859-1".into(),
                    ));
                }
                // ISO-8859-1: every byte is the code point of the same value.
                let s: String = bytes.iter().map(|&b| b as char).collect();
                Ok((s, Some("the file is not UTF-8: read as ISO-8859-1 (Latin-1), as urdfdom keeps such bytes".into())))
            }
        },
    }
}

fn pose(p: &urdf_rs::Pose) -> Transform {
    Transform::new(
        rpy_to_matrix(p.rpy[0], p.rpy[1], p.rpy[2]),
        Vector3::new(p.xyz[0], p.xyz[1], p.xyz[2]),
    )
}

fn link_inertia(i: &urdf_rs::Inertial) -> SpatialInertia {
    let x = pose(&i.origin);
    let t = &i.inertia;
    let ic = Matrix3::new(
        t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
    );
    SpatialInertia::from_mass_com_inertia(
        i.mass.value,
        x.translation,
        x.rotation * ic * x.rotation.transpose(),
    )
}

fn axis(j: &urdf_rs::Joint) -> Vector3<f64> {
    Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2])
}

/// Finds where the element a model error names was defined.
fn locate(scan: &Scan, text: &str, e: &ModelError) -> Option<Position> {
    let joint = |n: &str| scan.joints.get(n).map(|j| scan.position(text, j.offset));
    let link = |n: &str| scan.links.get(n).map(|l| scan.position(text, l.offset));
    match e {
        ModelError::DuplicateLink(l) | ModelError::Cycle(l) => link(l),
        ModelError::DuplicateJoint(j) | ModelError::BadAxis(j) | ModelError::MimicCycle(j) => {
            joint(j)
        }
        ModelError::MissingLink { joint: j, .. }
        | ModelError::MimicMissingMaster { joint: j, .. } => joint(j),
        ModelError::MimicInvalid { joint: j, .. } | ModelError::Unsupported { joint: j, .. } => {
            joint(j)
        }
        ModelError::TwoParents { second, .. } => joint(second),
        ModelError::NegativeMass { link: l, .. } | ModelError::Subnormal { link: l, .. } => link(l),
        ModelError::NonFinite { owner, .. } | ModelError::NotARotation { owner, .. } => match owner
        {
            Owner::Joint(name) => joint(name),
            Owner::Link(name) => link(name),
            Owner::Options => None,
        },
        ModelError::BodyIndex { .. } | ModelError::ParameterCount { .. } => None,
        ModelError::MultipleRoots(roots) => roots.get(1).and_then(|r| link(r)),
        ModelError::Empty => None,
    }
}

/// Imports a URDF document.
///
/// Geometry (`<visual>`, `<collision>`, meshes, `package://` paths), `<material>`,
/// `<gazebo>` and `<transmission>` are never resolved and never cause a failure; they are
/// listed in the report as ignored. Errors carry the line and column of the element.
///
/// ```
/// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
///   <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#;
/// let import = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap();
/// assert_eq!(import.model.nv(), 1);
/// assert!(import.report.to_string().contains("no <axis>"));
/// ```
pub fn model_from_str(text: &str, options: &BuildOptions) -> Result<Import, UrdfError> {
    let scan = scan(text)?;
    let robot = urdf_rs::read_from_string(&scan.reduced_xml)
        // The reduced document holds validated attributes only, in the shape urdf-rs reads;
        // should urdf-rs still refuse it, the file is refused with urdf-rs's reason.
        .map_err(|e| UrdfError::Invalid {
            position: Position { line: 1, column: 1 },
            message: format!("urdf-rs cannot read the document: {e}"),
        })?;
    let mut builder = ModelBuilder::new(robot.name.clone());
    let mut report = ImportReport {
        robot: robot.name.clone(),
        ..Default::default()
    };
    for l in &robot.links {
        let has_inertial = scan.links.get(&l.name).is_some_and(|i| i.has_inertial);
        let inertia = has_inertial.then(|| link_inertia(&l.inertial));
        if !has_inertial {
            report
                .assumed
                .push(format!("link '{}' has no <inertial>: massless", l.name));
        }
        builder.link(l.name.clone(), inertia);
    }
    let joint_names: std::collections::HashSet<&str> =
        robot.joints.iter().map(|j| j.name.as_str()).collect();
    for j in &robot.joints {
        let limits = JointLimits {
            lower: j.limit.lower,
            upper: j.limit.upper,
            effort: j.limit.effort,
            velocity: j.limit.velocity,
        };
        use urdf_rs::JointType as U;
        let joint_type = match j.joint_type {
            U::Fixed => JointType::Fixed,
            U::Revolute => JointType::Revolute {
                axis: axis(j),
                limits,
            },
            U::Continuous => JointType::Continuous { axis: axis(j) },
            U::Prismatic => JointType::Prismatic {
                axis: axis(j),
                limits,
            },
            U::Planar => JointType::Planar { axis: axis(j) },
            U::Floating => JointType::Floating,
            U::Spherical => {
                return Err(UrdfError::Model {
                    position: scan
                        .joints
                        .get(&j.name)
                        .map(|i| scan.position(text, i.offset)),
                    source: ModelError::Unsupported {
                        joint: j.name.clone(),
                        reason: "spherical joints are not part of URDF and not supported".into(),
                    },
                });
            }
        };
        let moving_1dof = matches!(j.joint_type, U::Revolute | U::Continuous | U::Prismatic);
        if moving_1dof && !scan.joints.get(&j.name).is_some_and(|i| i.has_axis) {
            report.assumed.push(format!(
                "joint '{}' has no <axis>: assumed (1, 0, 0)",
                j.name
            ));
            report.warnings.push(crate::lint::Finding {
                level: crate::lint::Level::Warning,
                subject: format!("joint '{}'", j.name),
                message: "has no <axis>, so it moves along/about x (1, 0, 0), the URDF default; \
                          state the axis if that is meant"
                    .into(),
            });
        }
        // urdfdom does not check mimic targets: a mimic naming no joint leaves an independent
        // joint (reported).
        let mimic_target_exists = j
            .mimic
            .as_ref()
            .is_none_or(|m| joint_names.contains(m.joint.as_str()));
        if let (false, Some(m)) = (mimic_target_exists, &j.mimic) {
            report.ignored.push(format!(
                "<mimic joint=\"{}\"> on joint '{}': no joint is called '{}', so '{}' is an independent joint",
                m.joint, j.name, m.joint, j.name
            ));
            report.warnings.push(crate::lint::Finding {
                level: crate::lint::Level::Warning,
                subject: format!("joint '{}'", j.name),
                message: format!(
                    "<mimic joint=\"{}\"> names no joint of the model: the mimic is ignored and '{}' moves independently",
                    m.joint, j.name
                ),
            });
        }
        let mimic = j
            .mimic
            .as_ref()
            .filter(|_| mimic_target_exists)
            .map(|m| MimicSpec {
                joint: m.joint.clone(),
                coupling: Coupling {
                    multiplier: m.multiplier.unwrap_or(1.0),
                    offset: m.offset.unwrap_or(0.0),
                },
            });
        if let (Some(m), U::Fixed) = (&mimic, &j.joint_type) {
            report.ignored.push(format!(
                "<mimic joint=\"{}\"> on fixed joint '{}' (a fixed joint has nothing to couple)",
                m.joint, j.name
            ));
        } else if let Some(m) = &mimic {
            let how = match options.mimic {
                MimicMode::Follow => "follows it (no coordinate of its own)",
                MimicMode::Independent => "treated as an independent DoF (--mimic independent)",
            };
            report.assumed.push(format!(
                "joint '{}' mimics '{}' (q = {}·q_{} + {}): {how}",
                j.name, m.joint, m.coupling.multiplier, m.joint, m.coupling.offset
            ));
        }
        builder.joint(JointSpec {
            name: j.name.clone(),
            parent: j.parent.link.clone(),
            child: j.child.link.clone(),
            origin: pose(&j.origin),
            joint_type,
            mimic,
        });
    }
    let model = builder.build(options).map_err(|source| UrdfError::Model {
        position: locate(&scan, text, &source),
        source,
    })?;
    report.ignored.splice(0..0, scan.ignored.iter().cloned());
    report.fill_from_model(&model, &robot);
    Ok(Import { model, report })
}
