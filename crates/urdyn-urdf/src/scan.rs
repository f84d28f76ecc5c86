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

/// An attribute value as quoted in a message: at most 40 characters.
fn quoted(v: &str) -> String {
    let n = v.chars().count();
    if n <= 40 {
        v.to_string()
    } else {
        format!(
            "{}… ({n} characters)",
            v.chars().take(40).collect::<String>()
        )
    }
}

/// Strictly parses `expected` whitespace-separated finite numbers from attribute `attr`.
pub(crate) fn numbers(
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
                        "{} attribute {attr}=\"{}\": '{}' is not a finite number",
                        describe(node, owner),
                        quoted(text),
                        quoted(tok)
                    ),
                ));
            }
            Err(_) => {
                return Err(invalid(
                    doc,
                    node,
                    format!(
                        "{} attribute {attr}=\"{}\": '{}' is not a number",
                        describe(node, owner),
                        quoted(text),
                        quoted(tok)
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
                "{} attribute {attr}=\"{}\" must hold {expected} number{}, found {}",
                describe(node, owner),
                quoted(text),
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

/// The element's name as urdfdom matches it: `<xacro:link>` (a prefixed name) is not
/// `<link>` for urdfdom's XML parser, which compares whole names, so it is `None` here;
/// an unprefixed name in a default namespace is the plain name.
pub(crate) fn plain_name<'a>(node: Node<'a, '_>) -> Option<&'a str> {
    let tag = node.tag_name();
    match tag.namespace() {
        Some(uri) if node.lookup_prefix(uri).is_some_and(|p| !p.is_empty()) => None,
        _ => Some(tag.name()),
    }
}

/// The element's name as written (`xacro:link`), for messages.
fn written_name(node: Node<'_, '_>) -> String {
    let tag = node.tag_name();
    match tag.namespace().and_then(|uri| node.lookup_prefix(uri)) {
        Some(prefix) if !prefix.is_empty() => format!("{prefix}:{}", tag.name()),
        _ => tag.name().to_string(),
    }
}

pub(crate) fn children<'a, 'i>(
    node: Node<'a, 'i>,
    tag: &'a str,
) -> impl Iterator<Item = Node<'a, 'i>> + 'a {
    node.children()
        .filter(move |c| c.is_element() && plain_name(*c) == Some(tag))
}

/// The first `<tag>` child of `node`, as urdfdom reads it; further ones are recorded in
/// `dups` (for the import report).
fn single<'a, 'i>(
    node: Node<'a, 'i>,
    tag: &'a str,
    owner: &str,
    dups: &mut Vec<String>,
) -> Option<Node<'a, 'i>> {
    let mut it = children(node, tag);
    let first = it.next();
    let more = it.count();
    if more > 0 {
        dups.push(format!(
            "{more} further <{tag}> in {owner} (the first is used, as urdfdom does)"
        ));
    }
    first
}

/// Writes `<tag a="v" …/>` with the attributes of `node` listed in `attrs` (values escaped):
/// urdf-rs sees only what was validated, never unknown content.
fn element(out: &mut String, node: Node, attrs: &[&str]) {
    write!(out, "<{}", node.tag_name().name()).unwrap();
    for a in attrs {
        if let Some(v) = node.attribute(*a) {
            write!(out, " {a}=\"{}\"", escape(v)).unwrap();
        }
    }
    out.push_str("/>");
}

fn check_origin(doc: &Document, origin: Node, owner: &str) -> Result<(), UrdfError> {
    numbers(doc, origin, "xyz", 3, owner)?;
    numbers(doc, origin, "rpy", 3, owner)?;
    if let Some(q) = numbers(doc, origin, "quat_xyzw", 4, owner)? {
        let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm < 1e-6 {
            return Err(invalid(
                doc,
                origin,
                format!(
                    "{} attribute quat_xyzw is a zero quaternion (norm {norm:e}); no rotation can be read from it",
                    describe(origin, owner)
                ),
            ));
        }
    }
    Ok(())
}

const ORIGIN_ATTRS: [&str; 3] = ["xyz", "rpy", "quat_xyzw"];

/// Validates `<inertial>` and writes it, reduced to origin, mass and inertia, to `out`.
fn check_inertial(
    doc: &Document,
    inertial: Node,
    owner: &str,
    dups: &mut Vec<String>,
    out: &mut String,
) -> Result<(), UrdfError> {
    out.push_str("<inertial>");
    if let Some(o) = single(inertial, "origin", owner, dups) {
        check_origin(doc, o, owner)?;
        element(out, o, &ORIGIN_ATTRS);
    }
    let mass = single(inertial, "mass", owner, dups).ok_or_else(|| {
        invalid(
            doc,
            inertial,
            format!("<inertial> of {owner} has no <mass>"),
        )
    })?;
    required_number(doc, mass, "value", owner)?;
    element(out, mass, &["value"]);
    let inertia = single(inertial, "inertia", owner, dups).ok_or_else(|| {
        invalid(
            doc,
            inertial,
            format!("<inertial> of {owner} has no <inertia>"),
        )
    })?;
    const INERTIA: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];
    for a in INERTIA {
        required_number(doc, inertia, a, owner)?;
    }
    element(out, inertia, &INERTIA);
    out.push_str("</inertial>");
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

/// Largest URDF accepted, bytes (real robots' files are far below: talos's is 0.2 MB).
pub const MAX_URDF_BYTES: usize = 64 << 20;
/// Largest number of XML nodes (elements, text, comments) accepted.
pub const MAX_XML_NODES: u32 = 4 << 20;
/// Deepest element nesting accepted (URDF needs 4: robot, link, inertial, origin).
pub const MAX_XML_DEPTH: usize = 256;

/// Most attributes on one element (roxmltree checks duplicates pairwise: 200 000 attributes
/// took a minute).
pub const MAX_XML_ATTRIBUTES: usize = 1024;

/// The byte offset of the first tag with more than [`MAX_XML_ATTRIBUTES`] attributes, found
/// by one linear pass that skips comments, CDATA, processing instructions and quoted values.
fn overfull_tag(text: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &text[i..];
        let skip_to = |end: &str| rest.find(end).map_or(b.len(), |k| i + k + end.len());
        if rest.starts_with("<!--") {
            i = skip_to("-->");
        } else if rest.starts_with("<![CDATA[") {
            i = skip_to("]]>");
        } else if rest.starts_with("<?") {
            i = skip_to("?>");
        } else {
            let start = i;
            let mut count = 0;
            let mut quote = 0u8;
            i += 1;
            while i < b.len() {
                let c = b[i];
                if quote != 0 {
                    if c == quote {
                        quote = 0;
                    }
                } else if c == b'"' || c == b'\'' {
                    quote = c;
                } else if c == b'=' {
                    count += 1;
                    if count > MAX_XML_ATTRIBUTES {
                        return Some(start);
                    }
                } else if c == b'>' {
                    break;
                }
                i += 1;
            }
            i += 1;
        }
    }
    None
}

/// Blanks a leading XML declaration that follows whitespace (urdfdom accepts such files,
/// XML parsers do not), keeping every byte offset so positions stay right.
pub(crate) fn blank_late_declaration(text: &str) -> Option<String> {
    let start = text.len() - text.trim_start().len();
    if start == 0 || !text[start..].starts_with("<?xml") {
        return None;
    }
    let end = start + text[start..].find("?>")? + 2;
    let mut s = String::with_capacity(text.len());
    s.push_str(&text[..start]);
    s.extend(
        text[start..end]
            .chars()
            .map(|c| if c == '\n' { '\n' } else { ' ' }),
    );
    s.push_str(&text[end..]);
    Some(s)
}

/// Parses `text` (a late XML declaration already blanked) with the scan's limits: no DTD, at
/// most [`MAX_XML_NODES`] nodes.
pub(crate) fn parse_document(text: &str) -> Result<Document<'_>, UrdfError> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_XML_NODES,
        ..Default::default()
    };
    Document::parse_with_options(text, options).map_err(|e| {
        if matches!(e, roxmltree::Error::NodesLimitReached) {
            return UrdfError::TooLarge {
                what: "more XML nodes than the limit".into(),
                limit: format!("{MAX_XML_NODES} nodes"),
            };
        }
        let p = e.pos();
        UrdfError::Xml {
            position: Position {
                line: p.row,
                column: p.col,
            },
            message: e.to_string(),
        }
    })
}

/// Runs the scan over `text`.
pub(crate) fn scan(text: &str) -> Result<Scan, UrdfError> {
    if text.len() > MAX_URDF_BYTES {
        return Err(UrdfError::TooLarge {
            what: format!("{} bytes", text.len()),
            limit: format!("{MAX_URDF_BYTES} bytes"),
        });
    }
    let blanked = blank_late_declaration(text);
    let text = blanked.as_deref().unwrap_or(text);
    if let Some(at) = overfull_tag(text) {
        let line = text[..at].matches('\n').count() + 1;
        let col = text[..at]
            .rsplit('\n')
            .next()
            .map_or(0, |l| l.chars().count())
            + 1;
        return Err(UrdfError::Invalid {
            position: Position {
                line: line as u32,
                column: col as u32,
            },
            message: format!("an element with more than {MAX_XML_ATTRIBUTES} attributes"),
        });
    }
    let doc = parse_document(text)?;
    // Nesting depth, without recursion (deep documents must not exhaust the stack later).
    let mut depth = vec![0u16; doc.descendants().count() + 1];
    for node in doc.descendants() {
        if let Some(parent) = node.parent() {
            let d = depth[parent.id().get() as usize] as usize + 1;
            if d > MAX_XML_DEPTH {
                return Err(invalid(
                    &doc,
                    node,
                    format!("XML nesting too deep (more than {MAX_XML_DEPTH} levels of elements)"),
                ));
            }
            depth[node.id().get() as usize] = d as u16;
        }
    }
    let robot = doc.root_element();
    if plain_name(robot) != Some("robot") {
        return Err(invalid(
            &doc,
            robot,
            format!(
                "the root element is <{}>, expected <robot>",
                written_name(robot)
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
    let mut dups: Vec<String> = Vec::new();
    // What was ignored, in order of first appearance, with a count (an index by text keeps
    // this linear in the number of elements).
    let mut ignored_counts: Vec<(String, usize)> = Vec::new();
    let mut ignored_index: HashMap<String, usize> = HashMap::new();
    let mut ignore = |what: String| match ignored_index.get(&what) {
        Some(&k) => ignored_counts[k].1 += 1,
        None => {
            ignored_index.insert(what.clone(), ignored_counts.len());
            ignored_counts.push((what, 1));
        }
    };
    for node in robot.children().filter(|n| n.is_element()) {
        match plain_name(node).unwrap_or("") {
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
                let inertial = single(node, "inertial", &owner, &mut dups);
                write!(out, "<link name=\"{}\">", escape(name)).unwrap();
                if let Some(i) = inertial {
                    check_inertial(&doc, i, &owner, &mut dups, &mut out)?;
                }
                out.push_str("</link>\n");
                for c in node.children().filter(|c| c.is_element()) {
                    match plain_name(c) {
                        Some("inertial") => {}
                        Some(t @ ("visual" | "collision")) => ignore(format!(
                            "<{t}> (geometry is not needed for dynamics; meshes are never loaded)"
                        )),
                        _ => ignore(format!("<{}> inside <link>", written_name(c))),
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
                // The joint reduced to what was validated, as urdf-rs may choke on the rest.
                let mut reduced = format!("<joint name=\"{}\" type=\"{}\">", escape(name), ty);
                for role in ["parent", "child"] {
                    let el = single(node, role, &owner, &mut dups)
                        .ok_or_else(|| invalid(&doc, node, format!("{owner} has no <{role}>")))?;
                    if el.attribute("link").is_none() {
                        return Err(invalid(
                            &doc,
                            el,
                            format!("<{role}> of {owner} has no 'link' attribute"),
                        ));
                    }
                    element(&mut reduced, el, &["link"]);
                }
                if let Some(o) = single(node, "origin", &owner, &mut dups) {
                    check_origin(&doc, o, &owner)?;
                    element(&mut reduced, o, &ORIGIN_ATTRS);
                }
                let axis = single(node, "axis", &owner, &mut dups);
                if let Some(a) = axis {
                    element(&mut reduced, a, &["xyz"]);
                    let v = numbers(&doc, a, "xyz", 3, &owner)?;
                    if let Some(v) = v
                        && v.iter().all(|x| *x == 0.0)
                        && ty != "fixed"
                        && ty != "floating"
                    {
                        return Err(invalid(&doc, a, format!("{owner} has a zero axis")));
                    }
                }
                let limit = single(node, "limit", &owner, &mut dups);
                if let Some(l) = limit {
                    const LIMIT: [&str; 7] = [
                        "lower",
                        "upper",
                        "effort",
                        "velocity",
                        "acceleration",
                        "deceleration",
                        "jerk",
                    ];
                    for a in LIMIT {
                        numbers(&doc, l, a, 1, &owner)?;
                    }
                    element(&mut reduced, l, &LIMIT[..4]);
                } else if (ty == "revolute" || ty == "prismatic") && !limits_optional {
                    return Err(invalid(
                        &doc,
                        node,
                        format!(
                            "{owner} is of type {ty} but has no <limit> (required before URDF 1.2; use type=\"continuous\" for an unlimited revolute joint)"
                        ),
                    ));
                }
                if let Some(m) = single(node, "mimic", &owner, &mut dups) {
                    if m.attribute("joint").is_none() {
                        return Err(invalid(
                            &doc,
                            m,
                            format!("<mimic> of {owner} has no 'joint' attribute"),
                        ));
                    }
                    numbers(&doc, m, "multiplier", 1, &owner)?;
                    numbers(&doc, m, "offset", 1, &owner)?;
                    element(&mut reduced, m, &["joint", "multiplier", "offset"]);
                }
                if let Some(d) = single(node, "dynamics", &owner, &mut dups) {
                    numbers(&doc, d, "damping", 1, &owner)?;
                    numbers(&doc, d, "friction", 1, &owner)?;
                    ignore(
                        "<dynamics> damping/friction (the algorithms model rigid bodies only)"
                            .into(),
                    );
                }
                for c in node.children().filter(|c| c.is_element()) {
                    if !matches!(
                        plain_name(c),
                        Some(
                            "parent" | "child" | "origin" | "axis" | "limit" | "mimic" | "dynamics"
                        )
                    ) {
                        ignore(format!("<{}> inside <joint>", written_name(c)));
                    }
                }
                reduced.push_str("</joint>\n");
                out.push_str(&reduced);
                joints.insert(
                    name.to_string(),
                    JointInfo {
                        offset: node.range().start,
                        has_axis: axis.is_some(),
                    },
                );
            }
            _ => ignore(format!("<{}>", written_name(node))),
        }
    }
    out.push_str("</robot>\n");
    let ignored = dups
        .into_iter()
        .chain(
            ignored_counts
                .into_iter()
                .map(|(w, n)| if n == 1 { w } else { format!("{n} × {w}") }),
        )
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
