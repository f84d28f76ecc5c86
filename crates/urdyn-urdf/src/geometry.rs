//! The shapes of a URDF's links (`<visual>`, `<collision>`, `<material>`), for drawing.
//!
//! The dynamics never read geometry ([`model_from_str`](crate::model_from_str) lists it as
//! ignored); viewers do. [`geometry_from_str`] validates the document as the import does
//! (the same limits) and then reads every link's shapes. A malformed shape does not fail:
//! it is left out and described in [`RobotGeometry::warnings`], so a robot whose dynamics
//! load can always be shown.

use crate::error::UrdfError;
use crate::scan::{blank_late_declaration, children, numbers, parse_document, plain_name, scan};
use roxmltree::{Document, Node};
use std::collections::HashMap;

/// Whether a shape is drawn (`<visual>`) or used for contact (`<collision>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A `<visual>` element.
    Visual,
    /// A `<collision>` element.
    Collision,
}

/// A URDF `<geometry>`, in metres, about the shape's origin.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// `<box size="x y z">`, centred.
    Box {
        /// Edge lengths.
        size: [f64; 3],
    },
    /// `<cylinder radius length>` along the shape's z axis, centred.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Length along z.
        length: f64,
    },
    /// `<capsule radius length>` (URDF 1.x extension): a cylinder of `length` with
    /// hemispherical caps, along z.
    Capsule {
        /// Radius.
        radius: f64,
        /// Length of the cylindrical part.
        length: f64,
    },
    /// `<sphere radius>`.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// `<mesh filename scale>`: the file name as written (`package://…`, `file://…`, or a
    /// path relative to the URDF's folder).
    Mesh {
        /// The `filename` attribute.
        filename: String,
        /// Scale along x, y, z (default 1 1 1).
        scale: [f64; 3],
    },
}

/// A `<material>`: its own colour and texture, or those of the robot-level material of the
/// same name.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Material {
    /// The `name` attribute.
    pub name: Option<String>,
    /// `<color rgba>`, each in [0, 1].
    pub rgba: Option<[f64; 4]>,
    /// `<texture filename>`.
    pub texture: Option<String>,
}

/// One `<visual>` or `<collision>` of a link.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// The link it belongs to.
    pub link: String,
    /// Visual or collision.
    pub role: Role,
    /// The element's `name` attribute.
    pub name: Option<String>,
    /// `<origin xyz>` in the link frame.
    pub xyz: [f64; 3],
    /// `<origin rpy>` (roll, pitch, yaw about fixed x, y, z).
    pub rpy: [f64; 3],
    /// The geometry.
    pub geometry: Geometry,
    /// The material (visuals only; `None` when none is given).
    pub material: Option<Material>,
}

/// Every shape of a URDF, in document order, and what was left out.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RobotGeometry {
    /// The shapes.
    pub shapes: Vec<Shape>,
    /// One line per shape left out (malformed or missing geometry), naming the link.
    pub warnings: Vec<String>,
}

/// Reads the shapes of every link of the URDF `text` (validated as by
/// [`model_from_str`](crate::model_from_str), with the same size limits).
pub fn geometry_from_str(text: &str) -> Result<RobotGeometry, UrdfError> {
    scan(text)?;
    let blanked = blank_late_declaration(text);
    let text = blanked.as_deref().unwrap_or(text);
    let doc = parse_document(text)?;
    let robot = doc.root_element();
    let mut out = RobotGeometry::default();
    // Robot-level materials, by name: a link's `<material name="x"/>` refers to them.
    let mut named: HashMap<String, Material> = HashMap::new();
    for m in children(robot, "material") {
        match material(&doc, m, "the robot") {
            Ok(mat) => {
                if let Some(n) = &mat.name {
                    named.entry(n.clone()).or_insert(mat);
                }
            }
            Err(e) => out.warnings.push(e),
        }
    }
    for link in children(robot, "link") {
        let Some(name) = link.attribute("name") else {
            continue; // the scan refuses such a link
        };
        for (tag, role) in [("visual", Role::Visual), ("collision", Role::Collision)] {
            for (k, element) in children(link, tag).enumerate() {
                let owner = format!("<{tag}> {} of link '{name}'", k + 1);
                match shape(&doc, element, name, role, &owner, &named) {
                    Ok(s) => out.shapes.push(s),
                    Err(e) => out.warnings.push(e),
                }
            }
        }
    }
    Ok(out)
}

fn shape(
    doc: &Document,
    element: Node,
    link: &str,
    role: Role,
    owner: &str,
    named: &HashMap<String, Material>,
) -> Result<Shape, String> {
    let (mut xyz, mut rpy) = ([0.0; 3], [0.0; 3]);
    if let Some(origin) = children(element, "origin").next() {
        xyz = triple(doc, origin, "xyz", owner)?.unwrap_or(xyz);
        rpy = triple(doc, origin, "rpy", owner)?.unwrap_or(rpy);
    }
    let g = children(element, "geometry")
        .next()
        .ok_or_else(|| format!("{owner} has no <geometry>: not drawn"))?;
    let shape = g
        .children()
        .find(|c| c.is_element())
        .ok_or_else(|| format!("{owner}: an empty <geometry>: not drawn"))?;
    let length = |attr: &str| -> Result<f64, String> {
        let v = numbers(doc, shape, attr, 1, owner)
            .map_err(|e| e.to_string())?
            .ok_or_else(|| format!("{owner}: <{}> needs '{attr}': not drawn", tag(shape)))?[0];
        if v < 0.0 {
            return Err(format!(
                "{owner}: <{}> {attr} = {v} is negative: not drawn",
                tag(shape)
            ));
        }
        Ok(v)
    };
    let geometry = match plain_name(shape) {
        Some("box") => {
            let size = triple(doc, shape, "size", owner)?
                .ok_or_else(|| format!("{owner}: <box> needs 'size': not drawn"))?;
            if size.iter().any(|&s| s < 0.0) {
                return Err(format!("{owner}: <box> has a negative size: not drawn"));
            }
            Geometry::Box { size }
        }
        Some("cylinder") => Geometry::Cylinder {
            radius: length("radius")?,
            length: length("length")?,
        },
        Some("capsule") => Geometry::Capsule {
            radius: length("radius")?,
            length: length("length")?,
        },
        Some("sphere") => Geometry::Sphere {
            radius: length("radius")?,
        },
        Some("mesh") => {
            let filename = shape
                .attribute("filename")
                .filter(|f| !f.trim().is_empty())
                .ok_or_else(|| format!("{owner}: <mesh> without a filename: not drawn"))?;
            let scale = match numbers(doc, shape, "scale", 3, owner) {
                Ok(Some(v)) => [v[0], v[1], v[2]],
                Ok(None) => [1.0; 3],
                // urdfdom also accepts one number for all three axes.
                Err(e) => match numbers(doc, shape, "scale", 1, owner) {
                    Ok(Some(v)) => [v[0]; 3],
                    _ => return Err(e.to_string()),
                },
            };
            Geometry::Mesh {
                filename: filename.trim().to_string(),
                scale,
            }
        }
        _ => {
            return Err(format!(
                "{owner}: unknown geometry <{}>: not drawn",
                tag(shape)
            ));
        }
    };
    let material = if role == Role::Visual {
        match children(element, "material").next() {
            None => None,
            Some(m) => {
                let own = material(doc, m, owner)?;
                let base = own.name.as_ref().and_then(|n| named.get(n));
                Some(Material {
                    name: own.name.clone(),
                    rgba: own.rgba.or(base.and_then(|b| b.rgba)),
                    texture: own.texture.clone().or(base.and_then(|b| b.texture.clone())),
                })
            }
        }
    } else {
        None
    };
    Ok(Shape {
        link: link.to_string(),
        role,
        name: element.attribute("name").map(str::to_string),
        xyz,
        rpy,
        geometry,
        material,
    })
}

fn material(doc: &Document, m: Node, owner: &str) -> Result<Material, String> {
    let mut out = Material {
        name: m.attribute("name").map(str::to_string),
        ..Default::default()
    };
    if let Some(c) = children(m, "color").next() {
        let v = numbers(doc, c, "rgba", 4, owner).map_err(|e| e.to_string())?;
        if let Some(v) = v {
            out.rgba = Some([v[0], v[1], v[2], v[3]].map(|x| x.clamp(0.0, 1.0)));
        }
    }
    if let Some(t) = children(m, "texture").next() {
        out.texture = t
            .attribute("filename")
            .filter(|f| !f.trim().is_empty())
            .map(|f| f.trim().to_string());
    }
    Ok(out)
}

fn triple(doc: &Document, node: Node, attr: &str, owner: &str) -> Result<Option<[f64; 3]>, String> {
    Ok(numbers(doc, node, attr, 3, owner)
        .map_err(|e| e.to_string())?
        .map(|v| [v[0], v[1], v[2]]))
}

fn tag(node: Node) -> String {
    node.tag_name().name().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    const URDF: &str = r#"<robot name="r">
      <material name="blue"><color rgba="0 0 1 1"/></material>
      <link name="a">
        <visual><origin xyz="1 2 3" rpy="0 0 1.5"/><geometry><box size="0.1 0.2 0.3"/></geometry>
          <material name="blue"/></visual>
        <visual><geometry><mesh filename="package://p/m.stl" scale="2"/></geometry></visual>
        <collision><geometry><cylinder radius="0.5" length="2"/></geometry></collision>
        <visual><geometry><sphere radius="x"/></geometry></visual>
        <visual><geometry><cone radius="1"/></geometry></visual>
      </link>
      <link name="b"/>
      <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
    </robot>"#;

    #[test]
    fn shapes_materials_and_warnings() {
        let g = geometry_from_str(URDF).unwrap();
        assert_eq!(g.shapes.len(), 3, "{g:?}");
        let s = &g.shapes[0];
        assert_eq!((s.link.as_str(), s.role), ("a", Role::Visual));
        assert_eq!((s.xyz, s.rpy), ([1.0, 2.0, 3.0], [0.0, 0.0, 1.5]));
        assert_eq!(
            s.geometry,
            Geometry::Box {
                size: [0.1, 0.2, 0.3]
            }
        );
        // The robot-level colour of the named material.
        assert_eq!(
            s.material.as_ref().unwrap().rgba,
            Some([0.0, 0.0, 1.0, 1.0])
        );
        assert_eq!(
            g.shapes[1].geometry,
            Geometry::Mesh {
                filename: "package://p/m.stl".into(),
                scale: [2.0; 3]
            }
        );
        assert_eq!(g.shapes[2].role, Role::Collision);
        assert_eq!(g.warnings.len(), 2, "{:?}", g.warnings);
        assert!(
            g.warnings[0].contains("link 'a'") && g.warnings[0].contains("'x' is not a number")
        );
        assert!(g.warnings[1].contains("unknown geometry <cone>"));
    }

    #[test]
    fn an_invalid_document_is_refused_as_by_the_import() {
        assert!(geometry_from_str("<robot name='r'><link name='a'>").is_err());
        assert!(geometry_from_str("<notarobot/>").is_err());
    }
}
