//! The constraint side of the binding: `urdyn.Contact` (a constraint declaration) and the
//! constrained, impulse and contact-inverse dynamics methods of `Model`.

use crate::{Mat, Vec1};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use urdyn::{ConstraintError, ConstraintKind, ConstraintSpec, JacobianConvention, Transform};

pyo3::create_exception!(
    urdyn,
    ConstraintError_,
    pyo3::exceptions::PyValueError,
    "A constraint set that cannot be used: an unknown frame, a bad gain, a redundant set without damping, proximal iterations that did not converge. `constraint` names the constraint (or None)."
);

/// `ConstraintError` with the attribute `constraint`.
pub fn constraint_err(e: ConstraintError) -> PyErr {
    let name = match &e {
        ConstraintError::UnknownFrame { constraint, .. }
        | ConstraintError::Vacuous { constraint, .. }
        | ConstraintError::Redundant { constraint, .. } => Some(constraint.clone()),
        ConstraintError::BadValue { constraint, .. } => Some(constraint.clone()),
        ConstraintError::DuplicateName(n) => Some(n.clone()),
        _ => None,
    };
    if let ConstraintError::Dynamics(d) = e {
        return crate::dynamics_err(d);
    }
    let err = ConstraintError_::new_err(e.to_string());
    Python::attach(|py| {
        let _ = err.value(py).setattr("constraint", name);
    });
    err
}

fn parse_placement(
    what: &str,
    x: Option<PyReadonlyArray2<'_, f64>>,
) -> PyResult<Option<Transform>> {
    let Some(x) = x else { return Ok(None) };
    if x.shape() != [4, 4] {
        return Err(PyValueError::new_err(format!(
            "{what} must be a (4, 4) homogeneous transform, got shape {:?}",
            x.shape()
        )));
    }
    let a = x.as_array();
    if a.iter().any(|v| !v.is_finite())
        || a[[3, 0]] != 0.0
        || a[[3, 1]] != 0.0
        || a[[3, 2]] != 0.0
        || a[[3, 3]] != 1.0
    {
        return Err(PyValueError::new_err(format!(
            "{what} must be finite with last row [0, 0, 0, 1]"
        )));
    }
    Ok(Some(Transform::new(
        nalgebra::Matrix3::from_fn(|r, c| a[[r, c]]),
        nalgebra::Vector3::new(a[[0, 3]], a[[1, 3]], a[[2, 3]]),
    )))
}

/// A constraint on a frame: a point contact (`type="3d"`), a frame contact (`"6d"`) with the
/// world, or with `frame2` a loop closure between two frames of the tree.
///
/// `reference`: "local" (rows and forces in the contact frame), "local_world_aligned" (at the
/// contact point, world axes), "world" (6-D: the wrench at the world origin). `placement` puts
/// the contact frame c1 in `frame` (4×4), `placement2` c2 in `frame2`; `anchor` is c2's world
/// placement for a contact (enables the Baumgarte position term `kp`); `kp`, `kd` ≥ 0 are the
/// Baumgarte gains (1/s², 1/s). Forces λ act on the body of `frame` (and −λ on `frame2`'s).
#[pyclass(module = "urdyn", name = "Contact", frozen)]
#[derive(Clone)]
pub struct Contact {
    pub spec: ConstraintSpec,
}

#[pymethods]
impl Contact {
    #[new]
    #[pyo3(signature = (frame, r#type="3d", reference="local", *, frame2=None, placement=None, placement2=None, anchor=None, kp=0.0, kd=0.0, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        frame: String,
        r#type: &str,
        reference: &str,
        frame2: Option<String>,
        placement: Option<PyReadonlyArray2<'_, f64>>,
        placement2: Option<PyReadonlyArray2<'_, f64>>,
        anchor: Option<PyReadonlyArray2<'_, f64>>,
        kp: f64,
        kd: f64,
        name: Option<String>,
    ) -> PyResult<Self> {
        let kind = match r#type {
            "3d" => ConstraintKind::Point,
            "6d" => ConstraintKind::Frame,
            other => {
                return Err(PyValueError::new_err(format!(
                    "type must be '3d' or '6d', got '{other}'"
                )));
            }
        };
        let reference = match reference {
            "local" => JacobianConvention::Local,
            "world" => JacobianConvention::World,
            "local_world_aligned" => JacobianConvention::WorldAligned,
            other => {
                return Err(PyValueError::new_err(format!(
                    "reference must be 'local', 'world' or 'local_world_aligned', got '{other}'"
                )));
            }
        };
        if frame2.is_some() && anchor.is_some() {
            return Err(PyValueError::new_err(
                "anchor is for contacts with the world; a loop closure places c2 with placement2",
            ));
        }
        if frame2.is_none() && placement2.is_some() {
            return Err(PyValueError::new_err(
                "placement2 needs frame2 (a contact's world placement is `anchor`)",
            ));
        }
        let placement1 = parse_placement("placement", placement)?.unwrap_or_default();
        let placement2 = if frame2.is_some() {
            parse_placement("placement2", placement2)?
        } else {
            parse_placement("anchor", anchor)?
        };
        Ok(Contact {
            spec: ConstraintSpec {
                name,
                kind,
                frame1: frame,
                placement1,
                frame2,
                placement2,
                reference,
                kp,
                kd,
            },
        })
    }

    /// The frame c1 is attached to.
    #[getter]
    fn frame(&self) -> String {
        self.spec.frame1.clone()
    }
    /// "3d" or "6d".
    #[getter]
    fn r#type(&self) -> &'static str {
        match self.spec.kind {
            ConstraintKind::Point => "3d",
            ConstraintKind::Frame => "6d",
        }
    }
    /// Rows: 3 or 6.
    #[getter]
    fn dim(&self) -> usize {
        self.spec.kind.dim()
    }
    /// "local", "world" or "local_world_aligned".
    #[getter]
    fn reference(&self) -> &'static str {
        match self.spec.reference {
            JacobianConvention::Local => "local",
            JacobianConvention::World => "world",
            JacobianConvention::WorldAligned => "local_world_aligned",
        }
    }
    /// The second frame of a loop closure (None for a contact).
    #[getter]
    fn frame2(&self) -> Option<String> {
        self.spec.frame2.clone()
    }
    /// Pickling (protocol 2+): the constructor's arguments, placements as 4×4 arrays.
    #[allow(clippy::type_complexity)]
    fn __getnewargs_ex__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(
        (String, &'static str, &'static str),
        Bound<'py, pyo3::types::PyDict>,
    )> {
        let kw = pyo3::types::PyDict::new(py);
        let m4 = |x: &Transform| -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
            let mut v = vec![0.0; 16];
            for r in 0..3 {
                for c in 0..3 {
                    v[4 * r + c] = x.rotation[(r, c)];
                }
                v[4 * r + 3] = x.translation[r];
            }
            v[15] = 1.0;
            PyArray1::from_vec(py, v).reshape([4, 4])
        };
        kw.set_item("frame2", self.spec.frame2.clone())?;
        kw.set_item("placement", m4(&self.spec.placement1)?)?;
        match (&self.spec.frame2, &self.spec.placement2) {
            (Some(_), Some(p)) => kw.set_item("placement2", m4(p)?)?,
            (None, Some(p)) => kw.set_item("anchor", m4(p)?)?,
            _ => {}
        }
        kw.set_item("kp", self.spec.kp)?;
        kw.set_item("kd", self.spec.kd)?;
        kw.set_item("name", self.spec.name.clone())?;
        Ok((
            (self.spec.frame1.clone(), self.r#type(), self.reference()),
            kw,
        ))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Contact>()
            .is_ok_and(|o| o.get().spec == self.spec)
    }

    fn __repr__(&self) -> String {
        match &self.spec.frame2 {
            Some(f2) => format!(
                "Contact('{}', type='{}', reference='{}', frame2='{f2}')",
                self.spec.frame1,
                self.r#type(),
                self.reference()
            ),
            None => format!(
                "Contact('{}', type='{}', reference='{}')",
                self.spec.frame1,
                self.r#type(),
                self.reference()
            ),
        }
    }
}

/// The specs of a Python sequence of `Contact`s.
pub fn specs(contacts: &Bound<'_, PyAny>) -> PyResult<Vec<ConstraintSpec>> {
    let mut out = Vec::new();
    for item in contacts.try_iter()? {
        let item = item?;
        let c = item.cast::<Contact>().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err("contacts must be a sequence of urdyn.Contact")
        })?;
        out.push(c.get().spec.clone());
    }
    Ok(out)
}

/// Proximal settings from keyword arguments.
pub fn settings(mu: f64, max_iter: usize, tolerance: f64) -> PyResult<urdyn::ProximalSettings> {
    let s = urdyn::ProximalSettings {
        mu,
        max_iter,
        tolerance,
    };
    s.check().map_err(constraint_err)?;
    Ok(s)
}

pub fn vec1<'py>(py: Python<'py>, v: &nalgebra::DVector<f64>, what: &str) -> PyResult<Vec1<'py>> {
    let a = PyArray1::from_slice(py, v.as_slice());
    if v.iter().any(|x| !x.is_finite()) {
        return Err(pyo3::exceptions::PyFloatingPointError::new_err(format!(
            "{what} is not finite"
        )));
    }
    Ok(a)
}

pub fn mat<'py>(py: Python<'py>, m: &nalgebra::DMatrix<f64>, what: &str) -> PyResult<Mat<'py>> {
    if m.iter().any(|x| !x.is_finite()) {
        return Err(pyo3::exceptions::PyFloatingPointError::new_err(format!(
            "{what} is not finite"
        )));
    }
    let a = PyArray1::from_vec(py, m.transpose().as_slice().to_vec());
    a.reshape([m.nrows(), m.ncols()])
}
