//! What the page shows, as JSON: the scene (`/api/model`: joints, shapes, mesh URLs, the
//! plane and equations of a planar model), the readouts for a state (`/api/dynamics`) and a
//! simulated trajectory (`/api/simulate`). Every number comes from urdyn.

use super::files::Files;
use crate::error::CliError;
use nalgebra::{Matrix3, Vector3};
use serde_json::{Value, json};
use std::path::Path;
use urdyn::geometry::{Geometry, Role};
use urdyn::{Data, JacobianConvention, JointKind, JointModel, Model, MotionGeometry};

/// Most coordinates for which the page renders the planar closed form (it grows like n⁵).
const MAX_DERIVE_DOF: usize = 6;
/// Most steps of one `/api/simulate` run, and most samples it returns.
pub const MAX_SIMULATE_STEPS: usize = 200_000;
const MAX_SAMPLES: usize = 2000;
/// Tolerance above the lowest leaf frame within which a leaf is in the support set, m.
const SUPPORT_TOLERANCE: f64 = 0.02;

/// The static scene (`/api/model`) and the warnings for the panel.
pub fn scene(model: &Model, urdf: &Path, text: &str, files: &mut Files) -> Result<Value, CliError> {
    let geometry =
        urdyn::geometry::geometry_from_str(text).map_err(|e| CliError::new(e.to_string()))?;
    let mut warnings = geometry.warnings.clone();
    let links: Vec<&str> = model.link_frames().map(|(_, f)| f.name.as_str()).collect();
    let mut shapes = Vec::new();
    for s in &geometry.shapes {
        if !links.contains(&s.link.as_str()) {
            continue; // a link the model does not have (the scan refuses such files)
        }
        let role = match s.role {
            Role::Visual => "visual",
            Role::Collision => "collision",
        };
        let g = match &s.geometry {
            Geometry::Box { size } => json!({"type": "box", "size": size}),
            Geometry::Cylinder { radius, length } => {
                json!({"type": "cylinder", "radius": radius, "length": length})
            }
            Geometry::Capsule { radius, length } => {
                json!({"type": "capsule", "radius": radius, "length": length})
            }
            Geometry::Sphere { radius } => json!({"type": "sphere", "radius": radius}),
            Geometry::Mesh { filename, scale } => {
                let ext = filename
                    .rsplit('.')
                    .next()
                    .unwrap_or("")
                    .to_ascii_lowercase();
                let format = match ext.as_str() {
                    "stl" | "obj" | "dae" => ext.clone(),
                    _ => String::new(),
                };
                match (format.is_empty(), files.resolve(urdf, filename)) {
                    (false, Ok(r)) => {
                        json!({"type": "mesh", "format": format, "url": r.url, "scale": scale, "filename": filename})
                    }
                    (true, _) => {
                        warnings.push(format!(
                            "{role} mesh '{filename}' of link '{}': only STL, OBJ and DAE are drawn",
                            s.link
                        ));
                        json!({"type": "missing", "filename": filename, "scale": scale})
                    }
                    (false, Err(why)) => {
                        warnings.push(format!("{role} mesh of link '{}': {why}", s.link));
                        json!({"type": "missing", "filename": filename, "scale": scale})
                    }
                }
            }
        };
        let material = s.material.as_ref().map(|m| {
            let texture = m
                .texture
                .as_ref()
                .and_then(|t| match files.resolve(urdf, t) {
                    Ok(r) => Some(r.url),
                    Err(why) => {
                        warnings.push(format!("texture of link '{}': {why}", s.link));
                        None
                    }
                });
            json!({"name": m.name, "rgba": m.rgba, "texture": texture})
        });
        shapes.push(
            json!({"link": s.link, "role": role, "name": s.name, "xyz": s.xyz, "rpy": s.rpy,
            "geometry": g, "material": material}),
        );
    }
    let labels = crate::dynamics::configuration_labels(model);
    let units = crate::dynamics::configuration_units(model);
    let joints: Vec<Value> = model
        .coordinate_bodies()
        .iter()
        .map(|&b| {
            let j = &model.joints()[b];
            let (iq, nq) = (j.idx_q(), j.nq());
            let l = j.limits();
            let range: Vec<[f64; 2]> = (iq..iq + nq)
                .map(|k| {
                    let limited = l.lower.is_finite() && l.upper.is_finite() && l.lower < l.upper;
                    match (j.kind(), units[k]) {
                        (JointKind::Revolute(_) | JointKind::Prismatic(_) | JointKind::Helical(_), _)
                            if limited && j.source_type() != "continuous" =>
                        {
                            [l.lower, l.upper]
                        }
                        (_, "m") => [-1.0, 1.0],
                        (_, "1") => [-1.0, 1.0],
                        _ => [-std::f64::consts::PI, std::f64::consts::PI],
                    }
                })
                .collect();
            let axis = match j.kind().geometry() {
                MotionGeometry::Rotation(v)
                | MotionGeometry::Translation(v)
                | MotionGeometry::Screw { axis: v, .. } => Some([v.x, v.y, v.z]),
                MotionGeometry::Plane { .. } | MotionGeometry::Free => None,
            };
            json!({"name": j.name(), "type": j.source_type(), "link": model.body_names()[b], "axis": axis,
                "floating": matches!(j.kind(), JointKind::Floating(_)),
                "idx_q": iq, "nq": nq, "idx_v": j.idx_v(), "nv": j.nv(),
                "labels": &labels[iq..iq + nq], "units": &units[iq..iq + nq], "range": range})
        })
        .collect();
    let bodies: Vec<Value> = (1..model.nbodies())
        .map(|b| json!({"name": model.body_names()[b], "mass": model.inertias()[b].mass}))
        .collect();
    let planar = planar(model);
    let default_frame = links.last().copied().unwrap_or("");
    Ok(json!({
        "robot": model.name(),
        "urdf": urdf.file_name().map(|f| f.to_string_lossy().into_owned()),
        "nq": model.nq(), "nv": model.nv(),
        "floating_base": model.floating_base(),
        "neutral": model.neutral_configuration(),
        "joints": joints,
        "velocity_labels": crate::dynamics::velocity_labels(model),
        "links": links,
        "frames": model.frames().iter().map(|f| &f.name).collect::<Vec<_>>(),
        "default_frame": default_frame,
        "bodies": bodies,
        "total_mass": model.total_mass(),
        "gravity": [model.gravity().x, model.gravity().y, model.gravity().z],
        "shapes": shapes,
        "warnings": warnings,
        "planar": planar,
    }))
}

/// The in-plane axes of a planar model.
pub fn plane_axes(model: &Model) -> Option<[Vector3<f64>; 2]> {
    urdyn_reference::PlanarSystem::numeric(model)
        .ok()
        .map(|s| s.plane.axes)
}

/// The motion plane and the closed-form equations (LaTeX) of a planar model, else null.
fn planar(model: &Model) -> Value {
    let Ok(system) = urdyn_reference::PlanarSystem::symbolic(model) else {
        return Value::Null;
    };
    let p = &system.plane;
    let origin = p.neutral.get(1).map_or(Vector3::zeros(), |x| x.translation);
    let latex = (model.nv() <= MAX_DERIVE_DOF).then(|| {
        let cf = urdyn_reference::derive(&system, false);
        cf.render_with(&urdyn_reference::RenderOptions {
            style: urdyn_reference::Style::Latex,
            digits: Some(4),
            frame: None,
            title: &[],
        })
    });
    json!({"normal": [p.normal.x, p.normal.y, p.normal.z],
        "axes": p.axes.iter().map(|a| [a.x, a.y, a.z]).collect::<Vec<_>>(),
        "axis_names": p.axis_names, "origin": [origin.x, origin.y, origin.z],
        "latex": latex,
        "latex_note": if latex.is_none() { Some(format!("more than {MAX_DERIVE_DOF} coordinates: `urdyn derive` prints the equations")) } else { None }})
}

/// The numbers of a comma-separated query value `name`, `len` of them.
pub fn numbers(
    query: &[(String, String)],
    name: &str,
    len: usize,
) -> Result<Option<Vec<f64>>, String> {
    let Some((_, v)) = query.iter().find(|(k, _)| k == name) else {
        return Ok(None);
    };
    let x = crate::state::parse_numbers(v).map_err(|e| format!("{name}: {e}"))?;
    if x.len() != len {
        return Err(format!(
            "{name} has {} values, the model needs {len}",
            x.len()
        ));
    }
    Ok(Some(x))
}

/// A number query value, or `default`.
fn number(query: &[(String, String)], name: &str, default: f64) -> Result<f64, String> {
    Ok(numbers(query, name, 1)?.map_or(default, |v| v[0]))
}

/// Rows of an nalgebra matrix.
fn rows<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|r| (0..m.ncols()).map(|c| m[(r, c)]).collect())
        .collect()
}

/// The readouts at `q`, `qd` (`/api/dynamics`): τ_g, M, the energies, every link's world
/// placement, the centres of mass, the selected frame's pose, Jacobian and manipulability
/// ellipsoid, and the support polygon of a floating base.
pub fn dynamics(
    model: &Model,
    data: &mut Data,
    plane: Option<[Vector3<f64>; 2]>,
    query: &[(String, String)],
) -> Result<Value, String> {
    let q = numbers(query, "q", model.nq())?.unwrap_or_else(|| model.neutral_configuration());
    let qd = numbers(query, "qd", model.nv())?.unwrap_or_else(|| vec![0.0; model.nv()]);
    let frame_name = query
        .iter()
        .find(|(k, _)| k == "frame")
        .map(|(_, v)| v.as_str());
    model
        .check_configuration(&q)
        .map_err(|e| format!("q: {e}"))?;
    let e = |e: urdyn::InputError| e.to_string();
    let tau_g = urdyn::gravity_torques(model, data, &q)
        .map_err(e)?
        .as_slice()
        .to_vec();
    let m = rows(urdyn::mass_matrix(model, data, &q).map_err(e)?);
    let kinetic = urdyn::kinetic_energy(model, data, &q, &qd).map_err(e)?;
    let potential = urdyn::potential_energy(model, data, &q).map_err(e)?;
    urdyn::forward_kinematics(model, data, &q).map_err(e)?;
    let place = |x: &urdyn::Transform| json!({"p": [x.translation.x, x.translation.y, x.translation.z], "R": rows(&x.rotation)});
    let mut links = serde_json::Map::new();
    for (f, frame) in model.link_frames() {
        links.insert(frame.name.clone(), place(&data.world_x_frame()[f]));
    }
    let bodies: Vec<Value> = (1..model.nbodies())
        .map(|b| {
            let i = &model.inertias()[b];
            let c = i.com().map(|c| data.world_x_body()[b].act_point(&c));
            json!({"name": model.body_names()[b], "mass": i.mass, "com": c.map(|c| [c.x, c.y, c.z])})
        })
        .collect();
    // The kinematic skeleton: parent body → body, body → each link frame welded to it.
    let origin = |x: &urdyn::Transform| [x.translation.x, x.translation.y, x.translation.z];
    let mut skeleton: Vec<[[f64; 3]; 2]> = (1..model.nbodies())
        .map(|b| {
            [
                origin(&data.world_x_body()[model.parents()[b]]),
                origin(&data.world_x_body()[b]),
            ]
        })
        .collect();
    for (f, frame) in model.link_frames() {
        let a = origin(&data.world_x_body()[frame.body]);
        let b = origin(&data.world_x_frame()[f]);
        if a != b {
            skeleton.push([a, b]);
        }
    }
    let support = model.floating_base().then(|| support_polygon(model, data));
    let com = if model.total_mass() > 0.0 {
        urdyn::center_of_mass(model, data, &q)
            .ok()
            .map(|c| [c.x, c.y, c.z])
    } else {
        None
    };
    let frame = match frame_name {
        None => Value::Null,
        Some(name) => {
            let f = model
                .frame_id(name)
                .map_err(|_| format!("frame: unknown frame '{name}'"))?;
            let pose = place(&data.world_x_frame()[f]);
            let j = urdyn::frame_jacobian(model, data, &q, f, JacobianConvention::WorldAligned)
                .map_err(e)?
                .clone();
            // The linear-velocity ellipsoid {J_v q̇ : |q̇| ≤ 1}: axes the eigenvectors of
            // J_v J_vᵀ, semi-axes the square roots of its eigenvalues. A floating base's six
            // columns are left out (the joints' ellipsoid, relative to the base).
            let first = if model.floating_base() {
                6.min(model.nv())
            } else {
                0
            };
            let jv = j.fixed_rows::<3>(0);
            let jv = jv.columns(first, model.nv() - first);
            let a: Matrix3<f64> = jv * jv.transpose();
            let eig = a.symmetric_eigen();
            let radii: Vec<f64> = eig.eigenvalues.iter().map(|l| l.max(0.0).sqrt()).collect();
            // Yoshikawa's √det(J Jᵀ) of the task rows: the plane's two for a planar model.
            let w = match plane {
                Some([e1, e2]) => {
                    let p = nalgebra::Matrix2x3::from_rows(&[e1.transpose(), e2.transpose()]);
                    let jp = p * jv;
                    (&jp * jp.transpose()).determinant()
                }
                None => a.determinant(),
            };
            json!({"name": name, "pose": pose, "jacobian": rows(&j),
                "ellipsoid": {"radii": radii, "axes": rows(&eig.eigenvectors),
                    "columns": if first > 0 { "the joints (the floating base's 6 left out)" } else { "all" }},
                "manipulability": w.max(0.0).sqrt(),
                "manipulability_rows": if plane.is_some() { "the plane's 2 linear rows" } else { "the 3 linear rows" }})
        }
    };
    let all: Vec<f64> = tau_g
        .iter()
        .chain(m.iter().flatten())
        .copied()
        .chain([kinetic, potential])
        .collect();
    if all.iter().any(|x| !x.is_finite()) {
        return Err(
            "the dynamics are not finite at this state (it overflows double precision)".into(),
        );
    }
    Ok(json!({
        "q": q, "qd": qd,
        "tau_g": tau_g, "M": m,
        "kinetic_energy": kinetic, "potential_energy": potential,
        "total_energy": kinetic + potential,
        "links": links, "bodies": bodies, "com": com, "skeleton": skeleton,
        "frame": frame, "support_polygon": support,
    }))
}

/// The support polygon of a floating base: the convex hull, in the ground plane (normal
/// against gravity), of the lowest frame of each leaf body among those within
/// [`SUPPORT_TOLERANCE`] of the lowest; its points at that height, counter-clockwise.
fn support_polygon(model: &Model, data: &Data) -> Value {
    let g = model.gravity();
    let up = if g.norm() > 0.0 {
        -g / g.norm()
    } else {
        Vector3::z()
    };
    let height = |p: &Vector3<f64>| p.dot(&up);
    let parents = model.parents();
    let leaves: Vec<usize> = (1..model.nbodies())
        .filter(|&b| !parents[1..].contains(&b))
        .collect();
    let lowest: Vec<Vector3<f64>> = leaves
        .iter()
        .filter_map(|&b| {
            model
                .link_frames()
                .filter(|(_, f)| f.body == b)
                .map(|(i, _)| data.world_x_frame()[i].translation)
                .min_by(|a, b| height(a).total_cmp(&height(b)))
        })
        .collect();
    let Some(h0) = lowest.iter().map(height).min_by(f64::total_cmp) else {
        return json!([]);
    };
    // In-plane axes of the ground.
    let e1 = up
        .cross(&Vector3::x())
        .try_normalize(1e-9)
        .unwrap_or_else(|| up.cross(&Vector3::y()).normalize());
    let e2 = up.cross(&e1);
    let pts: Vec<(f64, f64)> = lowest
        .iter()
        .filter(|p| height(p) <= h0 + SUPPORT_TOLERANCE)
        .map(|p| (p.dot(&e1), p.dot(&e2)))
        .collect();
    let hull = convex_hull(pts);
    json!(
        hull.iter()
            .map(|(a, b)| {
                let p = e1 * *a + e2 * *b + up * h0;
                [p.x, p.y, p.z]
            })
            .collect::<Vec<_>>()
    )
}

/// Andrew's monotone chain: the hull's vertices counter-clockwise.
fn convex_hull(mut p: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let it: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &x in it {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], x) <= 0.0
            {
                hull.pop();
            }
            hull.push(x);
        }
        hull.pop();
    }
    hull
}

/// A passive simulation from `q`, `qd` (`/api/simulate`: `duration`, `dt`; RK4, zero
/// torque, as `urdyn simulate`): at most [`MAX_SAMPLES`] samples of t, q, the energies.
pub fn simulate(
    model: &Model,
    data: &mut Data,
    query: &[(String, String)],
) -> Result<Value, String> {
    let mut q = numbers(query, "q", model.nq())?.unwrap_or_else(|| model.neutral_configuration());
    let mut v = numbers(query, "qd", model.nv())?.unwrap_or_else(|| vec![0.0; model.nv()]);
    model
        .check_configuration(&q)
        .map_err(|e| format!("q: {e}"))?;
    let duration = number(query, "duration", 2.0)?;
    let dt = number(query, "dt", 1e-3)?;
    if !(dt > 0.0 && duration >= 0.0) {
        return Err("dt must be positive and duration non-negative (seconds)".into());
    }
    let steps = (duration / dt).round();
    if steps > MAX_SIMULATE_STEPS as f64 {
        return Err(format!(
            "duration / dt is {steps} steps, more than the viewer's limit of {MAX_SIMULATE_STEPS} (`urdyn simulate` runs longer ones)"
        ));
    }
    let steps = steps as usize;
    let every = steps / MAX_SAMPLES + 1;
    let tau = vec![0.0; model.nv()];
    let mut s = crate::simulate::Scratch::new(model);
    let (mut ts, mut qs, mut ke, mut pe) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let err = |e: CliError| e.message;
    for n in 0..=steps {
        if n % every == 0 || n == steps {
            let (k, p) = crate::simulate::energy(model, data, &q, &v).map_err(err)?;
            if !(k.is_finite() && p.is_finite() && q.iter().all(|x| x.is_finite())) {
                return Err(format!("the motion diverged at t = {} s", n as f64 * dt));
            }
            ts.push(n as f64 * dt);
            qs.push(q.clone());
            ke.push(k);
            pe.push(p);
        }
        if n == steps {
            break;
        }
        crate::simulate::step(
            model,
            data,
            crate::simulate::Integrator::Rk4,
            &q,
            &v,
            &tau,
            dt,
            &mut s,
            None,
        )
        .map_err(err)?;
        q.copy_from_slice(&s.q);
        v.copy_from_slice(&s.v);
    }
    let total: Vec<f64> = ke.iter().zip(&pe).map(|(a, b)| a + b).collect();
    Ok(
        json!({"t": ts, "q": qs, "kinetic": ke, "potential": pe, "total": total, "dt": dt, "steps": steps}),
    )
}

#[cfg(test)]
mod tests {
    use super::convex_hull;

    #[test]
    fn hull_of_a_square_with_an_inner_point() {
        let h = convex_hull(vec![
            (0.0, 0.0),
            (1.0, 0.0),
            (0.5, 0.5),
            (1.0, 1.0),
            (0.0, 1.0),
        ]);
        assert_eq!(h, vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
    }
}
