//! The validation pass: walks the XML with roxmltree, checks structure and every number
//! strictly (with line and column), records what is ignored, and writes a reduced document
//! holding only what dynamics needs (links with their `<inertial>`, joints) for urdf-rs.
//!
//! It exists because urdf-rs alone rejects valid files (a `<texture/>` without `filename`, a
//! `<material>` inside `<geometry>`), silently drops malformed numbers (`xyz="0.1 abc 0.2"`
//! reads as two numbers, then fails or not depending on the count), cannot tell a missing
//! `<inertial>` from an explicit zero, and reports no positions.

use crate::error::{Position, UrdfError};
use roxmltree::{Document, Node};
use std::collections::HashMap;
use std::fmt::Write;

/// What the scan learned about one link.
#[derive(Clone, Debug)]
pub(crate) struct LinkInfo {
    /// Byte offset of the element (see [`Scan::position`]).
    pub offset: usize,
    pub has_inertial: bool,
}

/// What the scan learned about one joint.
#[derive(Clone, Debug)]
pub(crate) struct JointInfo {
    /// Byte offset of the element (see [`Scan::position`]).
    pub offset: usize,
    pub has_axis: bool,
}

/// Result of the scan.
pub(crate) struct Scan {
    pub reduced_xml: String,
    pub links: HashMap<String, LinkInfo>,
    pub joints: HashMap<String, JointInfo>,
    pub ignored: Vec<String>,
    /// Byte offset of the start of every line.
    line_starts: Vec<usize>,
}

impl Scan {
    /// Line and column (in characters, 1-based) of byte `offset` of `text`.
    pub fn position(&self, text: &str, offset: usize) -> Position {
        let line = self.line_starts.partition_point(|&s| s <= offset).max(1);
        let start = self.line_starts[line - 1];
        Position {
            line: line as u32,
            column: text[start..offset].chars().count() as u32 + 1,
        }
    }
}

/// Position of a node; scans the text from its start, so only for error messages.
fn pos(doc: &Document, node: Node) -> Position {
    pos_at(doc, node.range().start)
}

fn pos_at(doc: &Document, offset: usize) -> Position {
    let p = doc.text_pos_at(offset);
    Position {
        line: p.row,
        column: p.col,
    }
}

fn invalid(doc: &Document, node: Node, message: String) -> UrdfError {
    UrdfError::Invalid {
        position: pos(doc, node),
        message,
    }
}

/// Describes `node` for messages: `<joint name="j1">` style context.
fn describe(node: Node, owner: &str) -> String {
    format!("<{}> of {}", node.tag_name().name(), owner)
}

/// Strictly parses `expected` whitespace-separated finite numbers from attribute `attr`.
fn numbers(
    doc: &Document,
    node: Node,
    attr: &str,
    expected: usize,
    owner: &str,
) -> Result<Option<Vec<f64>>, UrdfError> {
    let Some(text) = node.attribute(attr) else {
        return Ok(None);
    };
    let mut out = Vec::with_capacity(expected);
    for tok in text.split_whitespace() {
        match tok.parse::<f64>() {
            Ok(x) if x.is_finite() => out.push(x),
            Ok(_) => {
                return Err(invalid(
                    doc,
                    node,
                    format!(
                        "{} attribute {attr}=\"{text}\": '{tok}' is not a finite number",
                        describe(node, owner)
                    ),
                ));
            }
            Err(_) => {
                return Err(invalid(
                    doc,
                    node,
                    format!(
                        "{} attribute {attr}=\"{text}\": '{tok}' is not a number",
                        describe(node, owner)
                    ),
                ));
            }
        }
    }
    if out.len() != expected {
        return Err(invalid(
            doc,
            node,
            format!(
                "{} attribute {attr}=\"{text}\" must hold {expected} number{}, found {}",
                describe(node, owner),
                if expected == 1 { "" } else { "s" },
                out.len()
            ),
        ));
    }
    Ok(Some(out))
}

fn required_number(doc: &Document, node: Node, attr: &str, owner: &str) -> Result<f64, UrdfError> {
    numbers(doc, node, attr, 1, owner)?
        .map(|v| v[0])
        .ok_or_else(|| {
            invalid(
                doc,
                node,
                format!("{} needs a '{attr}' attribute", describe(node, owner)),
            )
        })
}

fn children<'a, 'i>(node: Node<'a, 'i>, tag: &'a str) -> impl Iterator<Item = Node<'a, 'i>> + 'a {
    node.children()
        .filter(move |c| c.is_element() && c.tag_name().name() == tag)
}

fn single<'a, 'i>(
    doc: &Document,
    node: Node<'a, 'i>,
    tag: &'a str,
    owner: &str,
) -> Result<Option<Node<'a, 'i>>, UrdfError> {
    let mut it = children(node, tag);
    let first = it.next();
    if let Some(second) = it.next() {
        return Err(invalid(
            doc,
            second,
            format!("{owner} has more than one <{tag}>"),
        ));
    }
    Ok(first)
}

fn check_origin(doc: &Document, origin: Node, owner: &str) -> Result<(), UrdfError> {
    numbers(doc, origin, "xyz", 3, owner)?;
    numbers(doc, origin, "rpy", 3, owner)?;
    numbers(doc, origin, "quat_xyzw", 4, owner)?;
    Ok(())
}

fn check_inertial(doc: &Document, inertial: Node, owner: &str) -> Result<(), UrdfError> {
    if let Some(o) = single(doc, inertial, "origin", owner)? {
        check_origin(doc, o, owner)?;
    }
    let mass = single(doc, inertial, "mass", owner)?.ok_or_else(|| {
        invalid(
            doc,
            inertial,
            format!("<inertial> of {owner} has no <mass>"),
        )
    })?;
    required_number(doc, mass, "value", owner)?;
    let inertia = single(doc, inertial, "inertia", owner)?.ok_or_else(|| {
        invalid(
            doc,
            inertial,
            format!("<inertial> of {owner} has no <inertia>"),
        )
    })?;
    for a in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"] {
        required_number(doc, inertia, a, owner)?;
    }
    Ok(())
}

const JOINT_TYPES: [&str; 6] = [
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
];

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;")
}

/// Runs the scan over `text`.
pub(crate) fn scan(text: &str) -> Result<Scan, UrdfError> {
    let doc = Document::parse(text).map_err(|e| {
        let p = e.pos();
        UrdfError::Xml {
            position: Position {
                line: p.row,
                column: p.col,
            },
            message: e.to_string(),
        }
    })?;
    let robot = doc.root_element();
    if robot.tag_name().name() != "robot" {
        return Err(invalid(
            &doc,
            robot,
            format!(
                "the root element is <{}>, expected <robot>",
                robot.tag_name().name()
            ),
        ));
    }
    if robot.attribute("name").is_none() {
        return Err(invalid(&doc, robot, "<robot> has no 'name' attribute (urdfdom, and so ROS and Pinocchio, reject such a file)".into()));
    }
    let version = robot.attribute("version").unwrap_or("1.0");
    let limits_optional = version
        .trim()
        .split_once('.')
        .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)))
        .is_some_and(|v| v >= (1, 2));

    let mut out = String::with_capacity(text.len() / 2);
    out.push_str("<robot");
    for ns in robot.namespaces() {
        match ns.name() {
            Some(prefix) => write!(out, " xmlns:{}=\"{}\"", prefix, escape(ns.uri())).unwrap(),
            None => write!(out, " xmlns=\"{}\"", escape(ns.uri())).unwrap(),
        }
    }
    for a in ["name", "version"] {
        if let Some(v) = robot.attribute(a) {
            write!(out, " {a}=\"{}\"", escape(v)).unwrap();
        }
    }
    out.push_str(">\n");

    let mut links = HashMap::new();
    let mut joints = HashMap::new();
    let mut ignored_counts: Vec<(String, usize)> = Vec::new();
    let mut ignore = |what: String| match ignored_counts.iter_mut().find(|(w, _)| *w == what) {
        Some((_, n)) => *n += 1,
        None => ignored_counts.push((what, 1)),
    };
    for node in robot.children().filter(|n| n.is_element()) {
        match node.tag_name().name() {
            "link" => {
                let name = node.attribute("name").ok_or_else(|| {
                    invalid(&doc, node, "<link> without a 'name' attribute".into())
                })?;
                let owner = format!("link '{name}'");
                if let Some(prev) = links.get(name).map(|l: &LinkInfo| pos_at(&doc, l.offset)) {
                    return Err(invalid(
                        &doc,
                        node,
                        format!("duplicate link name '{name}' (first defined at {prev})"),
                    ));
                }
                let inertial = single(&doc, node, "inertial", &owner)?;
                write!(out, "<link name=\"{}\">", escape(name)).unwrap();
                if let Some(i) = inertial {
                    check_inertial(&doc, i, &owner)?;
                    out.push_str(&text[i.range()]);
                }
                out.push_str("</link>\n");
                for c in node.children().filter(|c| c.is_element()) {
                    match c.tag_name().name() {
                        "inertial" => {}
                        "visual" | "collision" => ignore(format!(
                            "<{}> (geometry is not needed for dynamics; meshes are never loaded)",
                            c.tag_name().name()
                        )),
                        other => ignore(format!("<{other}> inside <link>")),
                    }
                }
                links.insert(
                    name.to_string(),
                    LinkInfo {
                        offset: node.range().start,
                        has_inertial: inertial.is_some(),
                    },
                );
            }
            "joint" => {
                let name = node.attribute("name").ok_or_else(|| {
                    invalid(&doc, node, "<joint> without a 'name' attribute".into())
                })?;
                let owner = format!("joint '{name}'");
                if let Some(prev) = joints.get(name).map(|j: &JointInfo| pos_at(&doc, j.offset)) {
                    return Err(invalid(
                        &doc,
                        node,
                        format!("duplicate joint name '{name}' (first defined at {prev})"),
                    ));
                }
                let ty = node.attribute("type").ok_or_else(|| {
                    invalid(&doc, node, format!("{owner} has no 'type' attribute"))
                })?;
                if !JOINT_TYPES.contains(&ty) {
                    return Err(invalid(
                        &doc,
                        node,
                        format!(
                            "{owner} has unknown type '{ty}' (expected one of {})",
                            JOINT_TYPES.join(", ")
                        ),
                    ));
                }
                for role in ["parent", "child"] {
                    let el = single(&doc, node, role, &owner)?
                        .ok_or_else(|| invalid(&doc, node, format!("{owner} has no <{role}>")))?;
                    if el.attribute("link").is_none() {
                        return Err(invalid(
                            &doc,
                            el,
                            format!("<{role}> of {owner} has no 'link' attribute"),
                        ));
                    }
                }
                if let Some(o) = single(&doc, node, "origin", &owner)? {
                    check_origin(&doc, o, &owner)?;
                }
                let axis = single(&doc, node, "axis", &owner)?;
                if let Some(a) = axis {
                    let v = numbers(&doc, a, "xyz", 3, &owner)?;
                    if let Some(v) = v
                        && v.iter().all(|x| *x == 0.0)
                        && ty != "fixed"
                        && ty != "floating"
                    {
                        return Err(invalid(&doc, a, format!("{owner} has a zero axis")));
                    }
                }
                let limit = single(&doc, node, "limit", &owner)?;
                if let Some(l) = limit {
                    for a in [
                        "lower",
                        "upper",
                        "effort",
                        "velocity",
                        "acceleration",
                        "deceleration",
                        "jerk",
                    ] {
                        numbers(&doc, l, a, 1, &owner)?;
                    }
                } else if (ty == "revolute" || ty == "prismatic") && !limits_optional {
                    return Err(invalid(
                        &doc,
                        node,
                        format!(
                            "{owner} is of type {ty} but has no <limit> (required before URDF 1.2; use type=\"continuous\" for an unlimited revolute joint)"
                        ),
                    ));
                }
                if let Some(m) = single(&doc, node, "mimic", &owner)? {
                    if m.attribute("joint").is_none() {
                        return Err(invalid(
                            &doc,
                            m,
                            format!("<mimic> of {owner} has no 'joint' attribute"),
                        ));
                    }
                    numbers(&doc, m, "multiplier", 1, &owner)?;
                    numbers(&doc, m, "offset", 1, &owner)?;
                }
                if let Some(d) = single(&doc, node, "dynamics", &owner)? {
                    numbers(&doc, d, "damping", 1, &owner)?;
                    numbers(&doc, d, "friction", 1, &owner)?;
                    ignore(
                        "<dynamics> damping/friction (the algorithms model rigid bodies only)"
                            .into(),
                    );
                }
                for c in node.children().filter(|c| c.is_element()) {
                    let t = c.tag_name().name();
                    if !matches!(
                        t,
                        "parent" | "child" | "origin" | "axis" | "limit" | "mimic" | "dynamics"
                    ) {
                        ignore(format!("<{t}> inside <joint>"));
                    }
                }
                // The joint minus any unknown children, as urdf-rs may choke on them.
                write!(out, "<joint name=\"{}\" type=\"{}\">", escape(name), ty).unwrap();
                for c in node.children().filter(|c| c.is_element()) {
                    if matches!(
                        c.tag_name().name(),
                        "parent" | "child" | "origin" | "axis" | "limit" | "mimic"
                    ) {
                        out.push_str(&text[c.range()]);
                    }
                }
                out.push_str("</joint>\n");
                joints.insert(
                    name.to_string(),
                    JointInfo {
                        offset: node.range().start,
                        has_axis: axis.is_some(),
                    },
                );
            }
            other => ignore(format!("<{other}>")),
        }
    }
    out.push_str("</robot>\n");
    let ignored = ignored_counts
        .into_iter()
        .map(|(w, n)| if n == 1 { w } else { format!("{n} × {w}") })
        .collect();
    let line_starts = std::iter::once(0)
        .chain(text.match_indices('\n').map(|(i, _)| i + 1))
        .collect();
    Ok(Scan {
        reduced_xml: out,
        links,
        joints,
        ignored,
        line_starts,
    })
}
