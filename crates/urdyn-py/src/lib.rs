//! Python bindings of urdyn: a thin layer converting numpy arrays (or lists) to slices,
//! calling the library and returning new numpy arrays. Every quantity keeps the library's
//! conventions (see the README's table and `python/urdyn/__init__.pyi`): joint order is the
//! model's (`Model.joint_names`), spatial vectors `[linear; angular]`, SI units.
//!
//! Errors become Python exceptions: `urdyn.UrdfError` (with `line`, `column`) for import
//! errors, `ValueError` naming the argument for wrong shapes or non-finite numbers,
//! `TypeError` for bytes, strings or complex numbers given as numbers, `urdyn.SingularError`
//! for a singular mass matrix, `FloatingPointError` for a result that overflows (naming the
//! method, and in a batch the lowest failing row), `MemoryError` past the size limits (nv × nv
//! matrices for nv ≤ 5000, derivatives and M⁻¹ for nv ≤ 1024, as on the command line).
//! Nothing panics across the boundary, and no call waits on another for the model's buffers.

use numpy::{
    PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::exceptions::{
    PyArithmeticError, PyException, PyFloatingPointError, PyImportError, PyKeyError, PyMemoryError,
    PyOSError, PyTypeError, PyValueError,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::sync::Mutex;
use urdyn::batch::{BatchAlgorithm, BatchEngine, BatchError};
use urdyn::{BuildOptions, Data, DynamicsError, InputError, JacobianConvention, MimicMode};

mod constraints;
use constraints::{constraint_err, mat as cmat, vec1 as cvec};

/// A numpy matrix result.
type Mat<'py> = Bound<'py, PyArray2<f64>>;
/// A numpy vector result.
type Vec1<'py> = Bound<'py, PyArray1<f64>>;
/// A (nv, nv, nv) float64 array (second-order derivatives, kinematic Hessians).
type Cube<'py> = Bound<'py, numpy::PyArray3<f64>>;
/// What `Model.__reduce__` returns: the rebuilding function and its arguments.
type Reduced<'py> = (
    Bound<'py, PyAny>,
    (String, bool, String, Option<Vec<f64>>, Option<Vec<f64>>),
);

pyo3::create_exception!(
    urdyn,
    UrdfError,
    PyException,
    "A URDF that cannot be imported; `line` and `column` (1-based, or None) locate the element."
);
pyo3::create_exception!(
    urdyn,
    SingularError,
    PyArithmeticError,
    "The mass matrix is singular at this state (a joint sees no inertia): forward dynamics is undefined."
);

fn input_err(e: InputError) -> PyErr {
    match e {
        InputError::Data(m) => PyMemoryError::new_err(format!(
            "{m} (the Python package keeps nv × nv matrices for nv ≤ {MAX_DENSE_NV} and the derivatives and M⁻¹ for nv ≤ {})",
            urdyn::DERIVATIVES_NV_LIMIT
        )),
        e => PyValueError::new_err(e.to_string()),
    }
}

/// Most velocity coordinates for the methods that form `nv × nv` matrices (M, C and those
/// built on them), as for the command line's `dynamics`/`eval`: `fk`, `jacobian`, `rnea`,
/// `gravity_torque`, `nle`, `aba` (without mimic joints), the energies, the centre of mass and
/// the centroidal momentum work at any size.
const MAX_DENSE_NV: usize = 5000;

/// Most coordinates `derive` and `compare` take, as on the command line (the equations grow
/// like n⁵).
const MAX_CLOSED_FORM_DOF: usize = 24;

/// The `Data` a model gets: everything up to `DERIVATIVES_NV_LIMIT`, then M and C without the
/// derivatives up to [`MAX_DENSE_NV`], then the algorithms linear in the model size only.
fn new_data<S: urdyn::Real>(model: &urdyn::Model<S>) -> Data<S> {
    let nv = model.nv();
    if nv <= urdyn::DERIVATIVES_NV_LIMIT {
        Data::new(model)
    } else if nv <= MAX_DENSE_NV {
        Data::dynamics(model)
    } else {
        Data::kinematic(model)
    }
}

/// A result whose every number is finite, or `FloatingPointError` naming the method: an
/// overflow (a velocity of 1e200, a gravity of 1e308, a link 1e160 m long) never returns
/// `inf` or `nan`.
trait Finite: Sized {
    fn all_finite(&self) -> bool;
    fn finite(self, what: &str) -> PyResult<Self> {
        if self.all_finite() {
            Ok(self)
        } else {
            Err(PyFloatingPointError::new_err(format!(
                "{what}: the result is not finite (it overflows at this state or with this model)"
            )))
        }
    }
}

impl Finite for f64 {
    fn all_finite(&self) -> bool {
        self.is_finite()
    }
}

impl Finite for f32 {
    fn all_finite(&self) -> bool {
        self.is_finite()
    }
}

impl<D: numpy::ndarray::Dimension> Finite for Bound<'_, numpy::PyArray<f64, D>> {
    fn all_finite(&self) -> bool {
        self.readonly().as_array().iter().all(|x| x.is_finite())
    }
}

impl<D: numpy::ndarray::Dimension> Finite for Bound<'_, numpy::PyArray<f32, D>> {
    fn all_finite(&self) -> bool {
        self.readonly().as_array().iter().all(|x| x.is_finite())
    }
}

/// Whether every argument is a 1-D float32 numpy array: the table methods then compute in f32
/// and return float32.
fn all_float32(args: &[&Bound<'_, PyAny>]) -> bool {
    args.iter().all(|a| a.cast::<PyArray1<f32>>().is_ok())
}

impl<A: Finite, B: Finite> Finite for (A, B) {
    fn all_finite(&self) -> bool {
        self.0.all_finite() && self.1.all_finite()
    }
}

impl<A: Finite, B: Finite, C: Finite> Finite for (A, B, C) {
    fn all_finite(&self) -> bool {
        self.0.all_finite() && self.1.all_finite() && self.2.all_finite()
    }
}

fn dynamics_err(e: DynamicsError) -> PyErr {
    singular_err(e, None)
}

/// `SingularError` with attributes `joint` (the joint whose pivot vanished), `pivot` (its
/// value) and `row` (the batch row, None outside a batch); other errors as `input_err`.
fn singular_err(e: DynamicsError, row: Option<usize>) -> PyErr {
    match e {
        DynamicsError::Input(e) => input_err(e),
        DynamicsError::Singular { ref joint, pivot } => {
            let message = match row {
                Some(i) => format!("state {i}: {e}"),
                None => e.to_string(),
            };
            let err = SingularError::new_err(message);
            Python::attach(|py| {
                let value = err.value(py);
                let _ = value.setattr("joint", joint.clone());
                let _ = value.setattr("pivot", pivot);
                let _ = value.setattr("row", row);
            });
            err
        }
    }
}

fn urdf_err(py: Python<'_>, e: urdyn::UrdfError) -> PyErr {
    let position = match &e {
        urdyn::UrdfError::Xml { position, .. } | urdyn::UrdfError::Invalid { position, .. } => {
            Some(*position)
        }
        urdyn::UrdfError::Model { position, .. } => *position,
        _ => None,
    };
    if let urdyn::UrdfError::Io { path, source } = &e {
        // OSError(errno, strerror, filename) is the matching subclass (FileNotFoundError,
        // PermissionError, IsADirectoryError, …), as `open(path)` would raise.
        return match source.raw_os_error() {
            Some(code) => PyOSError::new_err((code, source.to_string(), path.clone())),
            None => PyOSError::new_err(e.to_string()),
        };
    }
    let err = UrdfError::new_err(e.to_string());
    let value = err.value(py);
    let _ = value.setattr("line", position.map(|p| p.line));
    let _ = value.setattr("column", position.map(|p| p.column));
    err
}

/// A vector argument: a float64 numpy array read in place when it is contiguous, anything
/// else (lists, other dtypes, strided arrays) converted.
enum Vector<'py> {
    Array(PyReadonlyArray1<'py, f64>),
    Owned(Vec<f64>),
}

impl Vector<'_> {
    fn slice(&self) -> &[f64] {
        match self {
            Vector::Array(a) => a.as_slice().unwrap_or(&[]),
            Vector::Owned(v) => v,
        }
    }
}

/// Refuses what converts to numbers without being numbers: `bytes`/`str` (whose items are
/// character codes) and complex values (whose imaginary part would be dropped).
fn refuse_non_real(name: &str, x: &Bound<'_, PyAny>) -> PyResult<()> {
    use pyo3::types::{PyByteArray, PyBytes, PyComplex, PyString};
    if x.is_instance_of::<PyBytes>()
        || x.is_instance_of::<PyByteArray>()
        || x.is_instance_of::<PyString>()
    {
        return Err(PyTypeError::new_err(format!(
            "{name} must be numbers (a numpy array or a list), not {}",
            x.get_type().name()?
        )));
    }
    if let Ok(kind) = x.getattr("dtype").and_then(|d| d.getattr("kind")) {
        if kind.extract::<String>().is_ok_and(|k| k == "c") {
            return Err(PyTypeError::new_err(format!(
                "{name} is complex; urdyn takes real numbers (pass .real if the imaginary part is 0)"
            )));
        }
    } else if let Ok(items) = x.try_iter() {
        for item in items {
            let item = item?;
            if item.is_instance_of::<PyComplex>() {
                return Err(PyTypeError::new_err(format!(
                    "{name} holds a complex number; urdyn takes real numbers"
                )));
            }
            // Rows of a nested list (a batch given as lists).
            if item.is_instance_of::<pyo3::types::PyList>()
                || item.is_instance_of::<pyo3::types::PyTuple>()
            {
                refuse_non_real(name, &item)?;
            }
        }
    }
    Ok(())
}

fn vector<'py>(name: &str, x: &Bound<'py, PyAny>, len: usize) -> PyResult<Vector<'py>> {
    let v = match x.cast::<PyArray1<f64>>() {
        // A float64 array is real numbers (no check of its kind); read in place only when
        // the memory is a plain slice (contiguous and aligned).
        Ok(a) => {
            let r = a.readonly();
            if r.as_slice().is_ok() {
                Vector::Array(r)
            } else {
                Vector::Owned(r.as_array().to_vec())
            }
        }
        _ => {
            refuse_non_real(name, x)?;
            Vector::Owned(x.extract::<Vec<f64>>().map_err(|_| {
                PyValueError::new_err(format!("{name} must be a 1-D sequence of {len} numbers"))
            })?)
        }
    };
    let s = v.slice();
    if s.len() != len {
        return Err(PyValueError::new_err(format!(
            "{name} has length {}, expected {len}",
            s.len()
        )));
    }
    if let Some((i, x)) = s.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name}[{i}] is not finite ({x})"
        )));
    }
    Ok(v)
}

fn matrix<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    at: impl Fn(usize, usize) -> f64,
) -> Bound<'py, PyArray2<f64>> {
    let out = PyArray2::<f64>::zeros(py, [rows, cols], false);
    // SAFETY: the array was just created here and is not shared yet.
    let s = unsafe { out.as_slice_mut() }.expect("a new array is contiguous");
    for r in 0..rows {
        for c in 0..cols {
            s[r * cols + c] = at(r, c);
        }
    }
    out
}

fn mimic_mode(mimic: &str) -> PyResult<MimicMode> {
    match mimic {
        "follow" => Ok(MimicMode::Follow),
        "independent" => Ok(MimicMode::Independent),
        other => Err(PyValueError::new_err(format!(
            "mimic must be 'follow' or 'independent', got '{other}'"
        ))),
    }
}

fn convention(name: &str) -> PyResult<Option<JacobianConvention>> {
    match name {
        "world" => Ok(Some(JacobianConvention::World)),
        "local" => Ok(Some(JacobianConvention::Local)),
        "world_aligned" => Ok(Some(JacobianConvention::WorldAligned)),
        "planar" => Ok(None),
        other => Err(PyValueError::new_err(format!(
            "convention must be 'world', 'local', 'world_aligned' or 'planar', got '{other}'"
        ))),
    }
}

/// A robot model loaded from a URDF, with its preallocated buffers.
///
/// Build it with `Model.from_urdf(path, floating_base=False, mimic="follow", gravity=None)` or
/// `Model.from_urdf_string(text, ...)`. Configurations `q` have length `nq`, velocity-space
/// vectors (`qd`, `qdd`, `tau`) length `nv`, in the order of `joint_names`. Floating base:
/// `q[:7] = [x, y, z, qx, qy, qz, qw]`, velocities in the base frame. Picklable (by its URDF
/// text and options), so it can be sent to worker processes.
///
/// The state methods of one shape (`mass_matrix`, `rnea`, `forward_dynamics`, the derivatives,
/// the regressors, …; not `fk`, `jacobian`, the `frame_*` methods or the batches) compute in
/// float32 and return float32 arrays when every argument is a 1-D float32 numpy array (the
/// model cast to f32 once, on first use); any other input computes in float64.
///
/// Names are the Rust library's (`gravity_torques`, `coriolis_matrix`, `nonlinear_effects`,
/// `forward_dynamics`); `gravity_torque`, `coriolis`, `nle` and `aba` are aliases kept for
/// compatibility (same arguments, same result).
#[pyclass(module = "urdyn", name = "Model", frozen)]
struct Model {
    inner: urdyn::Model,
    data: Mutex<Data>,
    /// The model and buffers in f32, made on the first float32 call.
    single: std::sync::OnceLock<(urdyn::Model<f32>, Mutex<Data<f32>>)>,
    /// The second-order workspace, made on the first `rnea_second_derivatives`.
    second: Mutex<Option<urdyn::RneaSecondOrder>>,
    /// The batch engine (the model in SIMD lanes, worker buffers), made on the first batch.
    engine: std::sync::OnceLock<BatchEngine>,
    urdf: String,
    floating_base: bool,
    mimic: String,
    gravity: Option<[f64; 3]>,
    /// Inertial parameters set by `with_dynamic_parameters` (None: the URDF's), kept for
    /// pickling.
    parameters: Option<Vec<f64>>,
}

impl Model {
    fn build(
        py: Python<'_>,
        urdf: String,
        floating_base: bool,
        mimic: &str,
        gravity: Option<Vec<f64>>,
    ) -> PyResult<Model> {
        let g = match &gravity {
            None => None,
            Some(g) if g.len() == 3 && g.iter().all(|x| x.is_finite()) => Some([g[0], g[1], g[2]]),
            Some(_) => {
                return Err(PyValueError::new_err(
                    "gravity must be 3 finite numbers [gx, gy, gz] (m/s²)",
                ));
            }
        };
        let mut options = BuildOptions {
            floating_base,
            mimic: mimic_mode(mimic)?,
            ..Default::default()
        };
        if let Some(g) = g {
            options.gravity = nalgebra::Vector3::new(g[0], g[1], g[2]);
        }
        let model = urdyn::model_from_str(&urdf, &options)
            .map_err(|e| urdf_err(py, e))?
            .model;
        let data = Mutex::new(new_data(&model));
        Ok(Model {
            inner: model,
            data,
            single: std::sync::OnceLock::new(),
            second: Mutex::new(None),
            engine: std::sync::OnceLock::new(),
            urdf,
            floating_base,
            mimic: mimic.to_string(),
            gravity: g,
            parameters: None,
        })
    }

    /// This model with the inertial parameters `parameters` (validated first).
    fn with_parameters(&self, parameters: &[f64]) -> PyResult<Model> {
        let mut inner = self.inner.clone();
        inner
            .set_dynamic_parameters(parameters)
            .map_err(|e| PyValueError::new_err(format!("parameters: {e}")))?;
        let data = Mutex::new(new_data(&inner));
        Ok(Model {
            inner,
            data,
            single: std::sync::OnceLock::new(),
            second: Mutex::new(None),
            engine: std::sync::OnceLock::new(),
            urdf: self.urdf.clone(),
            floating_base: self.floating_base,
            mimic: self.mimic.clone(),
            gravity: self.gravity,
            parameters: Some(parameters.to_vec()),
        })
    }

    /// Runs `f` with the model's buffers. When they are in use — a call re-entered from the
    /// same thread (a `__del__` run by the garbage collector while a result array is being
    /// allocated) or made from another thread — `f` gets fresh buffers instead of waiting:
    /// no call ever waits on another.
    fn with_data<R>(&self, f: impl FnOnce(&urdyn::Model, &mut Data) -> R) -> R {
        match self.data.try_lock() {
            Ok(mut data) => f(&self.inner, &mut data),
            Err(std::sync::TryLockError::Poisoned(p)) => f(&self.inner, &mut p.into_inner()),
            Err(std::sync::TryLockError::WouldBlock) => f(&self.inner, &mut new_data(&self.inner)),
        }
    }

    /// [`Model::with_data`] in f32 (the model cast on first use).
    fn with_data32<R>(&self, f: impl FnOnce(&urdyn::Model<f32>, &mut Data<f32>) -> R) -> R {
        let (m, data) = self.single.get_or_init(|| {
            let m = self.inner.cast::<f32>();
            let d = Mutex::new(new_data(&m));
            (m, d)
        });
        match data.try_lock() {
            Ok(mut d) => f(m, &mut d),
            Err(std::sync::TryLockError::Poisoned(p)) => f(m, &mut p.into_inner()),
            Err(std::sync::TryLockError::WouldBlock) => f(m, &mut new_data(m)),
        }
    }

    /// A float32 argument of a table method: `kind` "q" (length nq) or "v" (length nv).
    fn vector32(&self, kind: &str, name: &str, x: &Bound<'_, PyAny>) -> PyResult<Vec<f32>> {
        let len = if kind == "q" {
            self.inner.nq()
        } else {
            self.inner.nv()
        };
        let a = x.cast::<PyArray1<f32>>()?.readonly();
        let v = a.as_array().to_vec();
        if v.len() != len {
            return Err(PyValueError::new_err(format!(
                "{name} has length {}, expected {len}",
                v.len()
            )));
        }
        if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "{name}[{i}] is not finite ({x})"
            )));
        }
        Ok(v)
    }

    fn q<'py>(&self, name: &str, x: &Bound<'py, PyAny>) -> PyResult<Vector<'py>> {
        vector(name, x, self.inner.nq())
    }

    fn v<'py>(&self, name: &str, x: &Bound<'py, PyAny>) -> PyResult<Vector<'py>> {
        vector(name, x, self.inner.nv())
    }

    fn frame(&self, frame: &str) -> PyResult<usize> {
        self.inner.frame_id(frame).map_err(|e| {
            let close = urdyn::constraint::close_frame_names(&self.inner, frame);
            if close.is_empty() {
                input_err(e)
            } else {
                PyValueError::new_err(format!("{e} (closest: {})", close.join(", ")))
            }
        })
    }

    /// The validated constraint set of a sequence of `Contact`s.
    fn constraint_set(&self, contacts: &Bound<'_, PyAny>) -> PyResult<urdyn::ConstraintSet> {
        let specs = constraints::specs(contacts)?;
        urdyn::ConstraintSet::new(&self.inner, &specs).map_err(constraint_err)
    }

    /// A frame and a spatial convention for the frame-motion methods ("planar" refused).
    fn frame_convention(
        &self,
        what: &str,
        frame: &str,
        convention: &str,
    ) -> PyResult<(usize, JacobianConvention)> {
        let conv = self::convention(convention)?.ok_or_else(|| {
            PyValueError::new_err(format!(
                "{what}: convention must be 'world', 'local' or 'world_aligned' ('planar' is a Jacobian only)"
            ))
        })?;
        Ok((self.frame(frame)?, conv))
    }

    /// The `K` arrays of a batch: `(N, nq)` for the configuration (the first), `(N, nv)`
    /// otherwise, all with the same N. The batch, which runs without the GIL, never reads
    /// memory another thread may be writing: a float64 C-contiguous array that shares no
    /// memory with `outs` is kept as it is ([`BatchInput::Shared`]) and copied block by block
    /// under the GIL as the batch reaches it; anything else is converted into a copy of its
    /// own ([`BatchInput::Private`]) here. Either copy is as consistent as any numpy read: a
    /// numpy operation of another thread that writes the array with the GIL released can be
    /// seen half done.
    fn batch_inputs<'py>(
        &self,
        py: Python<'py>,
        names: &[&'static str],
        inputs: &[&Bound<'py, PyAny>],
        outs: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(usize, Vec<BatchInput<'py>>)> {
        let np = py.import("numpy")?;
        let mut first: Option<(&str, usize)> = None;
        let mut arrays = Vec::with_capacity(inputs.len());
        for (k, (&name, &x)) in names.iter().zip(inputs).enumerate() {
            let width = if k == 0 {
                self.inner.nq()
            } else {
                self.inner.nv()
            };
            refuse_non_real(name, x)?;
            if let Ok(a) = x.cast::<PyArray2<f64>>()
                && a.is_c_contiguous()
                && a.shape()[1] == width
                && outs.is_none_or(|o| !shares_memory(np.as_any(), a.as_any(), o))
                && let Ok(r) = a.try_readonly()
            {
                let rows = a.shape()[0];
                same_rows(&mut first, name, rows)?;
                arrays.push(BatchInput::Shared(r));
                continue;
            }
            let kwargs = PyDict::new(py);
            kwargs.set_item("dtype", "float64")?;
            kwargs.set_item("order", "C")?;
            kwargs.set_item("copy", true)?;
            let a = np
                .call_method("array", (x,), Some(&kwargs))
                .map_err(|_| {
                    PyValueError::new_err(format!(
                        "{name} must be an (N, {width}) array of numbers"
                    ))
                })?
                .cast_into::<PyArray2<f64>>()
                .map_err(|_| {
                    PyValueError::new_err(format!("{name} must be a 2-D (N, {width}) array"))
                })?;
            let (rows, cols) = (a.shape()[0], a.shape()[1]);
            if cols != width {
                return Err(PyValueError::new_err(format!(
                    "{name} has shape ({rows}, {cols}), expected (N, {width})"
                )));
            }
            same_rows(&mut first, name, rows)?;
            // The copy is referenced from nowhere else, so nothing writes it while the batch
            // reads it without the GIL.
            arrays.push(BatchInput::Private(a.readonly()));
        }
        let n = first.map_or(0, |(_, n)| n);
        Ok((n, arrays))
    }
}

/// Records the first input's row count in `first`, or refuses `name` when its `rows` differ.
fn same_rows<'a>(first: &mut Option<(&'a str, usize)>, name: &'a str, rows: usize) -> PyResult<()> {
    match *first {
        None => *first = Some((name, rows)),
        Some((first_name, n)) if n != rows => {
            return Err(PyValueError::new_err(format!(
                "{name} has {rows} rows, {first_name} has {n}"
            )));
        }
        Some(_) => {}
    }
    Ok(())
}

/// An input array of a batch (see `Model::batch_inputs`).
enum BatchInput<'py> {
    /// A copy of the caller's array, referenced from nowhere else: read without the GIL.
    Private(PyReadonlyArray2<'py, f64>),
    /// The caller's own float64 C-contiguous array: copied block by block under the GIL.
    Shared(PyReadonlyArray2<'py, f64>),
}

/// Whether `a` may share memory with `out` (an array, or a tuple of them), by NumPy's
/// `may_share_memory` (bounds only: an overlap of bounds counts).
fn shares_memory(np: &Bound<'_, PyAny>, a: &Bound<'_, PyAny>, out: &Bound<'_, PyAny>) -> bool {
    let one = |o: &Bound<'_, PyAny>| {
        np.call_method1("may_share_memory", (a, o))
            .and_then(|r| r.is_truthy())
            .unwrap_or(true)
    };
    match out.cast::<pyo3::types::PyTuple>() {
        Ok(t) => t.iter().any(|o| one(&o)),
        Err(_) => !out.is_none() && one(out),
    }
}

/// The batches' worker threads: `URDYN_THREADS` when set (1 to 1024, as the CLI's
/// `--threads`), else rayon's default (`RAYON_NUM_THREADS`, else all cores). Read once, at
/// import; an ImportError names a bad value.
fn batch_threads() -> PyResult<()> {
    let Ok(v) = std::env::var("URDYN_THREADS") else {
        return Ok(());
    };
    let n = v
        .trim()
        .parse::<usize>()
        .ok()
        .filter(|n| (1..=1024).contains(n))
        .ok_or_else(|| {
            PyImportError::new_err(format!(
                "URDYN_THREADS={v:?}: must be a number of threads from 1 to 1024"
            ))
        })?;
    // Fails only when the global pool already exists (another extension made it): then that
    // pool's size stands.
    let _ = rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build_global();
    Ok(())
}

/// Loads NumPy's C API (the `numpy` crate does it on first use, importing and running NumPy's
/// Python code) while the module is imported. Left to the first call, a Ctrl-C arriving during
/// that Python code was raised inside the crate's loader, which panics on any error
/// ("Failed to access NumPy array API capsule"); here any failure is an `ImportError`.
fn load_numpy_api(py: Python<'_>) -> PyResult<()> {
    py.import("numpy")?;
    // Every lazily made part of rust-numpy is made here, once, before any call can be
    // re-entered: the C API, the dtypes, and the shared borrow-checking API that
    // `readonly()`/`readwrite()` load on first use. Each is a once-cell that deadlocks when
    // its initialisation is re-entered from the same thread — as a `__del__` run by the
    // garbage collector inside that first initialisation would (it imports a module).
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let a = numpy::PyArray1::<f64>::zeros(py, 0, false);
        drop(a.readonly());
        drop(a.readwrite());
        drop(numpy::PyArray2::<f64>::zeros(py, [0, 0], false).readonly());
        drop(numpy::PyArray3::<f64>::zeros(py, [0, 0, 0], false).readonly());
        let c = numpy::PyArray1::<f32>::zeros(py, 0, false);
        drop(c.readonly());
        drop(c.readwrite());
    }))
    .map_err(|_| {
        let cause = PyErr::take(py).map_or_else(String::new, |e| format!(": {e}"));
        pyo3::exceptions::PyImportError::new_err(format!(
            "urdyn could not load NumPy's C API{cause}"
        ))
    })
}

/// Rows a batch computes between two checks for Ctrl-C.
const BATCH_BLOCK: usize = 1 << 14;

/// A library result as what Python receives: new numpy arrays (matrices row-major as numpy
/// lays them out), floats, tuples of those.
trait ToNumpy<'py> {
    type Out;
    fn to_numpy(self, py: Python<'py>) -> Self::Out;
}

/// Vectors become 1-D arrays, matrices 2-D arrays.
macro_rules! to_numpy {
    (vectors: $($v:ty),*; matrices: $($m:ty),*) => {
        $(impl<'py> ToNumpy<'py> for &$v {
            type Out = Vec1<'py>;
            fn to_numpy(self, py: Python<'py>) -> Vec1<'py> {
                PyArray1::from_slice(py, self.as_slice())
            }
        })*
        $(impl<'py> ToNumpy<'py> for &$m {
            type Out = Mat<'py>;
            fn to_numpy(self, py: Python<'py>) -> Mat<'py> {
                matrix(py, self.nrows(), self.ncols(), |r, c| self[(r, c)])
            }
        })*
    };
}

to_numpy!(
    vectors: nalgebra::DVector<f64>, nalgebra::Vector3<f64>, nalgebra::Vector6<f64>;
    matrices: nalgebra::DMatrix<f64>, nalgebra::Matrix3xX<f64>, nalgebra::Matrix6xX<f64>
);

impl<'py> ToNumpy<'py> for urdyn::Motion {
    type Out = Vec1<'py>;
    fn to_numpy(self, py: Python<'py>) -> Vec1<'py> {
        PyArray1::from_slice(py, self.to_vector().as_slice())
    }
}

impl<'py> ToNumpy<'py> for urdyn::Motion<f32> {
    type Out = Bound<'py, PyArray1<f32>>;
    fn to_numpy(self, py: Python<'py>) -> Self::Out {
        PyArray1::from_slice(py, self.to_vector().as_slice())
    }
}

impl<'py> ToNumpy<'py> for f32 {
    type Out = f32;
    fn to_numpy(self, _: Python<'py>) -> f32 {
        self
    }
}

macro_rules! to_numpy32 {
    (vectors: $($v:ty),*; matrices: $($m:ty),*) => {
        $(impl<'py> ToNumpy<'py> for &$v {
            type Out = Bound<'py, PyArray1<f32>>;
            fn to_numpy(self, py: Python<'py>) -> Self::Out {
                PyArray1::from_slice(py, self.as_slice())
            }
        })*
        $(impl<'py> ToNumpy<'py> for &$m {
            type Out = Bound<'py, numpy::PyArray2<f32>>;
            fn to_numpy(self, py: Python<'py>) -> Self::Out {
                let rows: Vec<Vec<f32>> = (0..self.nrows())
                    .map(|r| (0..self.ncols()).map(|c| self[(r, c)]).collect())
                    .collect();
                numpy::PyArray2::from_vec2(py, &rows).expect("rows of equal length")
            }
        })*
    };
}

to_numpy32!(
    vectors: nalgebra::DVector<f32>, nalgebra::Vector3<f32>, nalgebra::Vector6<f32>;
    matrices: nalgebra::DMatrix<f32>, nalgebra::Matrix3xX<f32>, nalgebra::Matrix6xX<f32>
);

impl<'py> ToNumpy<'py> for f64 {
    type Out = f64;
    fn to_numpy(self, _: Python<'py>) -> f64 {
        self
    }
}

impl<'py, A: ToNumpy<'py>, B: ToNumpy<'py>> ToNumpy<'py> for (A, B) {
    type Out = (A::Out, B::Out);
    fn to_numpy(self, py: Python<'py>) -> Self::Out {
        (self.0.to_numpy(py), self.1.to_numpy(py))
    }
}

impl<'py, A: ToNumpy<'py>, B: ToNumpy<'py>, C: ToNumpy<'py>> ToNumpy<'py> for (A, B, C) {
    type Out = (A::Out, B::Out, C::Out);
    fn to_numpy(self, py: Python<'py>) -> Self::Out {
        (
            self.0.to_numpy(py),
            self.1.to_numpy(py),
            self.2.to_numpy(py),
        )
    }
}

/// The library's errors as Python exceptions (see the module documentation).
trait ToPyErr {
    fn to_py_err(self) -> PyErr;
}

impl ToPyErr for InputError {
    fn to_py_err(self) -> PyErr {
        input_err(self)
    }
}

impl ToPyErr for DynamicsError {
    fn to_py_err(self) -> PyErr {
        dynamics_err(self)
    }
}

/// The `Model` methods of one shape — state vectors in, one library call, numpy out — from one
/// table: each row `fn name ["python_name"] (arg: q|v, …) -> Type = urdyn::function
/// [=> projection];` becomes a method that converts and checks its arguments (`q`: length nq,
/// `v`: length nv; finite), calls the function on the model's buffers, maps its error to a
/// Python exception and refuses a non-finite result. Rows after `@frame` take a frame name and
/// a convention ("world", "local", "world_aligned"; default "world_aligned") after the state.
/// The rest of the class follows the tables verbatim (`#[pymethods]` expands no macro inside the block, hence one macro for all).
macro_rules! model_methods {
    (
        $(
            $(#[doc = $doc:literal])*
            fn $name:ident $([$py:literal])? ($($arg:ident : $kind:ident),*) -> $ret:ty
                = $call:path $(=> $proj:expr)?;
        )*
        @frame
        $(
            $(#[doc = $fdoc:literal])*
            fn $fname:ident ($($farg:ident : $fkind:ident),*) -> $fret:ty = $fcall:path;
        )*
        @batch
        $(
            $(#[doc = $bdoc:literal])*
            fn $bname:ident ($($barg:ident),*) = $balg:expr;
        )*
        @rest
        $($rest:tt)*
    ) => {
        #[pymethods]
        impl Model {
            $(
                $(#[doc = $doc])*
                $(#[pyo3(name = $py)])?
                fn $name<'py>(&self, py: Python<'py>, $($arg: &Bound<'py, PyAny>),*) -> PyResult<Bound<'py, PyAny>> {
                    let what = model_methods!(@pyname $name $($py)?);
                    if all_float32(&[$($arg),*]) {
                        $(let $arg = self.vector32(stringify!($kind), stringify!($arg), $arg)?;)*
                        let r = self.with_data32(|m, d| {
                            $call(m, d, $($arg.as_slice()),*)
                                $(.map($proj))?
                                .map(|x| x.to_numpy(py))
                        })
                        .map_err(ToPyErr::to_py_err)
                        .and_then(|r| r.finite(what))?;
                        return Ok(r.into_pyobject(py)?.into_any());
                    }
                    $(let $arg = self.$kind(stringify!($arg), $arg)?;)*
                    let r: $ret = self.with_data(|m, d| {
                        $call(m, d, $($arg.slice()),*)
                            $(.map($proj))?
                            .map(|x| x.to_numpy(py))
                    })
                    .map_err(ToPyErr::to_py_err)
                    .and_then(|r| r.finite(what))?;
                    Ok(r.into_pyobject(py)?.into_any())
                }
            )*
            $(
                $(#[doc = $fdoc])*
                #[pyo3(signature = ($($farg),*, frame, convention="world_aligned"))]
                fn $fname<'py>(
                    &self,
                    py: Python<'py>,
                    $($farg: &Bound<'py, PyAny>,)*
                    frame: &str,
                    convention: &str,
                ) -> PyResult<$fret> {
                    let (f, conv) = self.frame_convention(stringify!($fname), frame, convention)?;
                    $(let $farg = self.$fkind(stringify!($farg), $farg)?;)*
                    self.with_data(|m, d| {
                        $fcall(m, d, $($farg.slice(),)* f, conv).map(|x| x.to_numpy(py))
                    })
                    .map_err(ToPyErr::to_py_err)
                    .and_then(|r| r.finite(stringify!($fname)))
                }
            )*
            $(
                $(#[doc = $bdoc])*
                #[pyo3(signature = ($($barg),*, *, out=None))]
                fn $bname<'py>(
                    &self,
                    py: Python<'py>,
                    $($barg: &Bound<'py, PyAny>,)*
                    out: Option<&Bound<'py, PyAny>>,
                ) -> PyResult<Py<PyAny>> {
                    self.batch(py, $balg, &[$($barg),*], out)
                }
            )*
            $($rest)*
        }
    };
    (@pyname $name:ident $py:literal) => { $py };
    (@pyname $name:ident) => { stringify!($name) };
}

model_methods! {
    /// Joint-space mass matrix M(q), (nv, nv), full symmetric (CRBA).
    fn mass_matrix(q: q) -> Mat<'py> = urdyn::mass_matrix;
    /// Christoffel Coriolis matrix C(q, qd), (nv, nv): C qd + g = h, Mdot = C + Cᵀ.
    fn coriolis_matrix(q: q, qd: v) -> Mat<'py> = urdyn::coriolis_matrix;
    /// Alias of `coriolis_matrix`.
    fn coriolis(q: q, qd: v) -> Mat<'py> = urdyn::coriolis_matrix;
    /// Generalized gravity g(q) = ∂V/∂q, (nv,): the torque that holds the robot still.
    fn gravity_torques(q: q) -> Vec1<'py> = urdyn::gravity_torques;
    /// Alias of `gravity_torques`.
    fn gravity_torque(q: q) -> Vec1<'py> = urdyn::gravity_torques;
    /// Nonlinear effects h(q, qd) = C qd + g, (nv,).
    fn nonlinear_effects(q: q, qd: v) -> Vec1<'py> = urdyn::nonlinear_effects;
    /// Alias of `nonlinear_effects`.
    fn nle(q: q, qd: v) -> Vec1<'py> = urdyn::nonlinear_effects;
    /// Inverse dynamics τ = M qdd + C qd + g (RNEA), (nv,).
    fn rnea(q: q, qd: v, qdd: v) -> Vec1<'py> = urdyn::rnea;
    /// Forward dynamics qdd = M⁻¹(τ − h), (nv,): the articulated-body algorithm (CRBA and a
    /// Cholesky factorisation for a model with mimic joints). Raises SingularError when M is
    /// singular.
    fn forward_dynamics(q: q, qd: v, tau: v) -> Vec1<'py> = urdyn::forward_dynamics;
    /// Alias of `forward_dynamics` (the algorithm's name).
    fn aba(q: q, qd: v, tau: v) -> Vec1<'py> = urdyn::forward_dynamics;
    /// Kinetic energy ½ qdᵀ M qd, J.
    fn kinetic_energy(q: q, qd: v) -> f64 = urdyn::kinetic_energy;
    /// Potential energy −Σ mᵢ gᵀcᵢ, J (zero at the world origin).
    fn potential_energy(q: q) -> f64 = urdyn::potential_energy;
    /// (dtau_dq, dtau_dqd): analytical derivatives of τ = RNEA(q, qd, qdd), each (nv, nv);
    /// d/dq in the tangent space (q ⊕ δq, floating-base δq in the base frame).
    fn rnea_derivatives(q: q, qd: v, qdd: v) -> (Mat<'py>, Mat<'py>) = urdyn::rnea_derivatives;
    /// Vector–Jacobian product of RNEA: (tau_barᵀ ∂τ/∂q, tau_barᵀ ∂τ/∂qd, M tau_bar), each
    /// (nv,), in O(n) without forming the Jacobians; ∂/∂q in the tangent space (q ⊕ δq).
    fn rnea_vjp(q: q, qd: v, qdd: v, tau_bar: v) -> (Vec1<'py>, Vec1<'py>, Vec1<'py>) = urdyn::rnea_vjp;
    /// ∂τ/∂q of RNEA(q, qd, qdd), (nv, nv) (the first of `rnea_derivatives`).
    fn dtau_dq(q: q, qd: v, qdd: v) -> Mat<'py> = urdyn::rnea_derivatives => |(dq, _)| dq;
    /// ∂τ/∂qd of RNEA(q, qd, qdd), (nv, nv) (the second of `rnea_derivatives`).
    fn dtau_dqd(q: q, qd: v, qdd: v) -> Mat<'py> = urdyn::rnea_derivatives => |(_, dqd)| dqd;
    /// ∂g/∂q of the generalized gravity, (nv, nv), in the tangent space.
    fn gravity_derivatives(q: q) -> Mat<'py> = urdyn::gravity_derivatives;
    /// (dqdd_dq, dqdd_dqd, Minv): derivatives of qdd = FD(q, qd, tau) (∂qdd/∂tau = Minv), each
    /// (nv, nv). Raises SingularError when M is singular.
    fn aba_derivatives(q: q, qd: v, tau: v) -> (Mat<'py>, Mat<'py>, Mat<'py>) = urdyn::aba_derivatives;
    /// ∂qdd/∂q of FD(q, qd, tau), (nv, nv) (the first of `aba_derivatives`).
    fn dqdd_dq(q: q, qd: v, tau: v) -> Mat<'py> = urdyn::aba_derivatives => |(dq, _, _)| dq;
    /// ∂qdd/∂qd of FD(q, qd, tau), (nv, nv) (the second of `aba_derivatives`).
    fn dqdd_dqd(q: q, qd: v, tau: v) -> Mat<'py> = urdyn::aba_derivatives => |(_, dqd, _)| dqd;
    /// The inverse mass matrix M⁻¹(q), (nv, nv), by the recursive three-pass algorithm.
    /// Raises SingularError when M is singular.
    fn minv ["Minv"] (q: q) -> Mat<'py> = urdyn::mass_matrix_inverse;
    /// Centre of mass of the moving bodies (those `total_mass` counts), world frame, (3,).
    fn com(q: q) -> Vec1<'py> = urdyn::center_of_mass;
    /// Jacobian of the centre of mass, world frame, (3, nv): ċ = J_com qd.
    fn j_com ["J_com"] (q: q) -> Mat<'py> = urdyn::jacobian_center_of_mass;
    /// Centroidal momentum h_g = A_g qd, (6,): [linear (kg·m/s); angular about the COM], world
    /// axes.
    fn hg(q: q, qd: v) -> Vec1<'py> = urdyn::ccrba => |(_, h)| h;
    /// The inverse-dynamics regressor Y(q, qd, qdd), (nv, 10·(nb−1)): τ = Y @ π with
    /// π = `dynamic_parameters()` (ten per moving body: [m, m·c, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]
    /// about the body frame's origin; Pinocchio's `computeJointTorqueRegressor`).
    fn torque_regressor(q: q, qd: v, qdd: v) -> Mat<'py> = urdyn::joint_torque_regressor;
    /// The kinetic-energy regressor, (10·(nb−1),): T = Y_T @ π.
    fn kinetic_energy_regressor(q: q, qd: v) -> Vec1<'py> = urdyn::kinetic_energy_regressor;
    /// The potential-energy regressor, (10·(nb−1),): V = Y_V @ π.
    fn potential_energy_regressor(q: q) -> Vec1<'py> = urdyn::potential_energy_regressor;

    @frame
    /// Spatial velocity [v; ω] of a frame, (6,), in `convention` ("world": of the body point at
    /// the world origin, world axes; "local": of the frame origin, frame axes; "world_aligned":
    /// of the frame origin, world axes): J qd.
    fn frame_velocity(q: q, qd: v) -> Vec1<'py> = urdyn::frame_velocity;
    /// Spatial acceleration of a frame, (6,), in `convention` (gravity not included):
    /// J qdd + J̇ qd.
    fn frame_acceleration(q: q, qd: v, qdd: v) -> Vec1<'py> = urdyn::frame_acceleration;
    /// Classical acceleration [p̈; α] of a point, (6,): the spatial acceleration plus [ω × v; 0],
    /// of the frame origin ("local", "world_aligned") or of the body point at the world origin
    /// ("world"), gravity not included.
    fn frame_classical_acceleration(q: q, qd: v, qdd: v) -> Vec1<'py> = urdyn::frame_classical_acceleration;
    /// Time variation J̇(q, qd) of a frame's Jacobian, (6, nv), in `convention`: the frame's
    /// spatial acceleration is J qdd + J̇ qd.
    fn frame_jacobian_time_variation(q: q, qd: v) -> Mat<'py> = urdyn::frame_jacobian_time_variation;

    @batch
    /// RNEA over a batch: q (N, nq), qd and qdd (N, nv) → tau (N, nv). See "Batches" in the
    /// class documentation (lanes, threads, `out=`, errors).
    fn rnea_batch(q, qd, qdd) = BatchAlgorithm::Rnea;
    /// Nonlinear effects h over a batch: q (N, nq), qd (N, nv) → (N, nv).
    fn nonlinear_effects_batch(q, qd) = BatchAlgorithm::Nle;
    /// Generalized gravity g over a batch: q (N, nq) → (N, nv).
    fn gravity_torques_batch(q) = BatchAlgorithm::Gravity;
    /// Mass matrices over a batch: q (N, nq) → (N, nv, nv).
    fn mass_matrix_batch(q) = BatchAlgorithm::Crba;
    /// Forward dynamics over a batch: q (N, nq), qd and tau (N, nv) → qdd (N, nv). A singular
    /// M raises SingularError naming the lowest such state (`row`).
    fn forward_dynamics_batch(q, qd, tau) = BatchAlgorithm::Aba;
    /// Alias of `forward_dynamics_batch`.
    fn aba_batch(q, qd, tau) = BatchAlgorithm::Aba;
    /// (dtau_dq, dtau_dqd) over a batch: q (N, nq), qd and qdd (N, nv) → two (N, nv, nv)
    /// arrays; `out` a tuple of two such arrays.
    fn rnea_derivatives_batch(q, qd, qdd) = BatchAlgorithm::RneaDerivatives;
    /// (tau_barᵀ dtau_dq, tau_barᵀ dtau_dqd, M tau_bar) over a batch: q (N, nq), qd, qdd and
    /// tau_bar (N, nv) → three (N, nv) arrays, in O(n) per state (no nv × nv Jacobian is
    /// formed): the backward of `urdyn.torch.rnea`. `out` a tuple of three such arrays.
    fn rnea_vjp_batch(q, qd, qdd, tau_bar) = BatchAlgorithm::RneaVjp;
    /// (dqdd_dq, dqdd_dqd, Minv) over a batch: q (N, nq), qd and tau (N, nv) → three
    /// (N, nv, nv) arrays; `out` a tuple of three such arrays.
    fn aba_derivatives_batch(q, qd, tau) = BatchAlgorithm::AbaDerivatives;
    /// Inverse mass matrices over a batch: q (N, nq) → (N, nv, nv).
    fn minv_batch(q) = BatchAlgorithm::Minv;
    @rest
    /// Constrained forward dynamics: (qdd, lambda) of M qdd + h = tau + J_cᵀ λ with
    /// J_c qdd + γ = a* (Baumgarte target) for `contacts` (a sequence of `urdyn.Contact`).
    /// λ stacks each constraint's force (3) or wrench (6) in its reference, in the order of
    /// `contacts`. `mu` > 0 is a proximal damping for redundant sets (iterations up to
    /// `max_iter`, 1 to 10000, until the constraint residual is below `tolerance` relative); with `mu = 0`
    /// one exact solve. ConstraintError for bad contacts, a redundant set without damping or
    /// iterations that do not converge; SingularError when M is singular. At most 1024 stacked
    /// rows (3 per "3d", 6 per "6d" contact), as on the command line.
    #[pyo3(signature = (q, qd, tau, contacts, mu=0.0, max_iter=100, tolerance=1e-10))]
    #[allow(clippy::too_many_arguments)]
    fn constrained_forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        contacts: &Bound<'py, PyAny>,
        mu: f64,
        max_iter: usize,
        tolerance: f64,
    ) -> PyResult<(Vec1<'py>, Vec1<'py>)> {
        let set = self.constraint_set(contacts)?;
        let s = constraints::settings(mu, max_iter, tolerance)?;
        let (q, qd, tau) = (self.q("q", q)?, self.v("qd", qd)?, self.v("tau", tau)?);
        let mut cd = urdyn::ConstrainedDynamics::new(&self.inner, &set);
        self.with_data(|m, d| cd.forward(m, d, &set, q.slice(), qd.slice(), tau.slice(), &s))
            .map_err(constraint_err)?;
        Ok((cvec(py, cd.qdd(), "qdd")?, cvec(py, cd.lambda(), "lambda")?))
    }

    /// Impulse dynamics: (qd_after, impulse) of M (qd⁺ − qd⁻) = J_cᵀ Λ, J_c qd⁺ = −e J_c qd⁻
    /// with restitution `e` in [0, 1]; Λ in N·s (N·m·s), stacked as in
    /// `constrained_forward_dynamics`. The kinetic energy never increases.
    #[pyo3(signature = (q, qd_before, contacts, restitution=0.0, mu=0.0, max_iter=100, tolerance=1e-10))]
    #[allow(clippy::too_many_arguments)]
    fn impulse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd_before: &Bound<'py, PyAny>,
        contacts: &Bound<'py, PyAny>,
        restitution: f64,
        mu: f64,
        max_iter: usize,
        tolerance: f64,
    ) -> PyResult<(Vec1<'py>, Vec1<'py>)> {
        let set = self.constraint_set(contacts)?;
        let s = constraints::settings(mu, max_iter, tolerance)?;
        let (q, v) = (self.q("q", q)?, self.v("qd_before", qd_before)?);
        let mut cd = urdyn::ConstrainedDynamics::new(&self.inner, &set);
        let after = self
            .with_data(|m, d| {
                cd.impulse(m, d, &set, q.slice(), v.slice(), restitution, &s)
                    .cloned()
            })
            .map_err(constraint_err)?;
        Ok((cvec(py, &after, "qd_after")?, cvec(py, cd.lambda(), "impulse")?))
    }

    /// (dqdd_dq, dqdd_dqd, dqdd_dtau, dlambda_dq, dlambda_dqd, dlambda_dtau): derivatives of
    /// `constrained_forward_dynamics` (d/dq in the tangent space), by the implicit function
    /// theorem through the same factors. Needs independent constraints (ConstraintError
    /// naming the redundant one otherwise).
    #[pyo3(signature = (q, qd, tau, contacts, mu=0.0, max_iter=100, tolerance=1e-10))]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn constrained_dynamics_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        contacts: &Bound<'py, PyAny>,
        mu: f64,
        max_iter: usize,
        tolerance: f64,
    ) -> PyResult<(Mat<'py>, Mat<'py>, Mat<'py>, Mat<'py>, Mat<'py>, Mat<'py>)> {
        let set = self.constraint_set(contacts)?;
        let s = constraints::settings(mu, max_iter, tolerance)?;
        let (q, qd, tau) = (self.q("q", q)?, self.v("qd", qd)?, self.v("tau", tau)?);
        let mut cd = urdyn::ConstrainedDynamics::new(&self.inner, &set);
        let mut dd = urdyn::ConstrainedDynamicsDerivatives::new(&self.inner, &set);
        self.with_data(|m, d| {
            cd.forward(m, d, &set, q.slice(), qd.slice(), tau.slice(), &s)?;
            dd.compute(m, &mut cd, &set, q.slice(), qd.slice())
        })
        .map_err(constraint_err)?;
        Ok((
            cmat(py, dd.dqdd_dq(), "dqdd_dq")?,
            cmat(py, dd.dqdd_dqd(), "dqdd_dqd")?,
            cmat(py, dd.dqdd_dtau(), "dqdd_dtau")?,
            cmat(py, dd.dlambda_dq(), "dlambda_dq")?,
            cmat(py, dd.dlambda_dqd(), "dlambda_dqd")?,
            cmat(py, dd.dlambda_dtau(), "dlambda_dtau")?,
        ))
    }

    /// (J_c, gamma): the stacked constraint Jacobian (m, nv) and drift γ = J̇_c qd (m,) of
    /// `contacts` in their references.
    fn constraint_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        contacts: &Bound<'py, PyAny>,
    ) -> PyResult<(Mat<'py>, Vec1<'py>)> {
        let set = self.constraint_set(contacts)?;
        let (q, qd) = (self.q("q", q)?, self.v("qd", qd)?);
        let mut kin = urdyn::ConstraintKinematics::new(&self.inner, &set);
        self.with_data(|m, d| kin.compute(m, d, &set, q.slice(), Some(qd.slice())))
            .map_err(constraint_err)?;
        Ok((cmat(py, kin.jacobian(), "J_c")?, cvec(py, kin.drift(), "gamma")?))
    }

    /// Contact inverse dynamics with compliant frictional point contacts: (tau, lambda) with
    /// tau = RNEA(q, qd, qdd) − J_cᵀ λ, each contact's λ (3, contact-frame axes, its z axis the
    /// normal) in the friction cone of `friction` from the velocity `J (qd + dt qdd)` it would
    /// reach in `dt` and the compliance `compliance` (> 0): Coulomb's law (`ncp=True`) or the
    /// convex model. `contacts`: 3-D local point contacts with the world; `friction` and
    /// `compliance` one number or one per contact. MuJoCo's inverse dynamics and Pinocchio's
    /// `contactInverseDynamics`.
    #[pyo3(signature = (q, qd, qdd, contacts, dt, friction, compliance, ncp=true, mu=1e-6, max_iter=1000, tolerance=1e-12))]
    #[allow(clippy::too_many_arguments)]
    fn contact_inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        contacts: &Bound<'py, PyAny>,
        dt: f64,
        friction: &Bound<'py, PyAny>,
        compliance: &Bound<'py, PyAny>,
        ncp: bool,
        mu: f64,
        max_iter: usize,
        tolerance: f64,
    ) -> PyResult<(Vec1<'py>, Vec1<'py>)> {
        let set = self.constraint_set(contacts)?;
        let s = constraints::settings(mu, max_iter, tolerance)?;
        let n = set.constraints().len();
        let per = |name: &str, x: &Bound<'py, PyAny>| -> PyResult<Vec<f64>> {
            if let Ok(v) = x.extract::<f64>() {
                return Ok(vec![v; n]);
            }
            Ok(vector(name, x, n)?.slice().to_vec())
        };
        let (f, r) = (per("friction", friction)?, per("compliance", compliance)?);
        let contacts: Vec<urdyn::CompliantContact> = f
            .iter()
            .zip(&r)
            .map(|(&friction, &compliance)| urdyn::CompliantContact { friction, compliance })
            .collect();
        let (q, qd, qdd) = (self.q("q", q)?, self.v("qd", qd)?, self.v("qdd", qdd)?);
        let mut cid = urdyn::ContactInverseDynamics::new(&self.inner, &set).map_err(constraint_err)?;
        self.with_data(|m, d| {
            cid.compute(m, d, &set, &contacts, q.slice(), qd.slice(), qdd.slice(), dt, None, &s, ncp)
        })
        .map_err(constraint_err)?;
        Ok((cvec(py, cid.tau(), "tau")?, cvec(py, cid.lambda(), "lambda")?))
    }

    /// The inertial parameters of the moving bodies, (10·(nb−1),): for each body in model
    /// order [m, m·cx, m·cy, m·cz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz], the first moment and the
    /// rotational inertia about the body frame's origin (Pinocchio's `toDynamicParameters`).
    fn dynamic_parameters<'py>(&self, py: Python<'py>) -> Vec1<'py> {
        PyArray1::from_vec(py, self.inner.dynamic_parameters())
    }

    /// A new Model, this one with the inertial parameters `parameters` (10·(nb−1), the layout
    /// of `dynamic_parameters`), e.g. identified by least squares with `torque_regressor`.
    /// ValueError when the length is wrong, a number is not finite or a mass is negative
    /// (nothing else is required: identified parameters need not be physically consistent,
    /// and M may then be indefinite). The new model pickles with its parameters.
    fn with_dynamic_parameters(&self, parameters: &Bound<'_, PyAny>) -> PyResult<Model> {
        let n = self.inner.dynamic_parameters().len();
        let p = vector("parameters", parameters, n)?;
        self.with_parameters(p.slice())
    }

    /// (d2tau_dq2, d2tau_dqd2, d2tau_dqdqd, dM_dq): second-order derivatives of
    /// τ = RNEA(q, qd, qdd), each (nv, nv, nv) with `[i, j, k]` = ∂²τᵢ/∂qⱼ∂qₖ, ∂²τᵢ/∂qdⱼ∂qdₖ,
    /// ∂²τᵢ/∂qⱼ∂qdₖ and ∂Mᵢⱼ/∂qₖ (Pinocchio's `ComputeRNEASecondOrderDerivatives` indices),
    /// d/dq in the tangent space. Models with nv ≤ 128 (ValueError otherwise).
    #[allow(clippy::type_complexity)]
    fn rnea_second_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<(Cube<'py>, Cube<'py>, Cube<'py>, Cube<'py>)> {
        let (q, qd, qdd) = (self.q("q", q)?, self.v("qd", qd)?, self.v("qdd", qdd)?);
        // As with_data: a workspace in use (a call re-entered from a `__del__` while this one
        // allocates its results, or another thread's) is never waited for; a fresh one is made.
        let mut fresh = None;
        let mut guard = match self.second.try_lock() {
            Ok(g) => Some(g),
            Err(std::sync::TryLockError::Poisoned(p)) => Some(p.into_inner()),
            Err(std::sync::TryLockError::WouldBlock) => None,
        };
        let so = match guard.as_deref_mut() {
            Some(slot) => {
                if slot.is_none() {
                    *slot = Some(urdyn::RneaSecondOrder::new(&self.inner).map_err(input_err)?);
                }
                slot.as_mut().expect("made above")
            }
            None => fresh.insert(urdyn::RneaSecondOrder::new(&self.inner).map_err(input_err)?),
        };
        so.compute(&self.inner, q.slice(), qd.slice(), qdd.slice())
            .map_err(dynamics_err)?;
        let nv = self.inner.nv();
        let cube = |t: &[f64]| -> PyResult<Cube<'py>> {
            let a = PyArray1::from_slice(py, t).reshape([nv, nv, nv])?;
            a.finite("rnea_second_derivatives")
        };
        Ok((
            cube(so.d2tau_dq2())?,
            cube(so.d2tau_dqd2())?,
            cube(so.d2tau_dqdqd())?,
            cube(so.dm_dq())?,
        ))
    }

    /// (dY_dq, dY_dqd, dY_dqdd): derivatives of the joint-torque regressor Y(q, qd, qdd)
    /// (`torque_regressor`), each (nv, 10·(nb−1), nv) with `[i, c, k]` = ∂Yᵢc/∂xₖ, d/dq in
    /// the tangent space (q ⊕ δ). By forward-mode dual numbers through the regressor (exact).
    #[allow(clippy::type_complexity)]
    fn torque_regressor_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<(Cube<'py>, Cube<'py>, Cube<'py>)> {
        let (q, qd, qdd) = (self.q("q", q)?, self.v("qd", qd)?, self.v("qdd", qdd)?);
        let mut ad = urdyn::autodiff::ForwardDiff::<8>::new(&self.inner);
        let (nv, np) = (self.inner.nv(), self.inner.dynamic_parameters().len());
        let mut cube = |wrt| -> PyResult<Cube<'py>> {
            // Rows of the AD Jacobian: Y's entries in row-major order (i, c).
            let jac = ad
                .jacobian(wrt, q.slice(), qd.slice(), qdd.slice(), |m, d, q, v, a| {
                    let y = urdyn::joint_torque_regressor(m, d, q, v, a)?;
                    Ok((0..nv)
                        .flat_map(|i| (0..np).map(move |c| (i, c)))
                        .map(|(i, c)| y[(i, c)])
                        .collect())
                })
                .map_err(dynamics_err)?;
            let mut out = vec![0.0; nv * np * nv];
            for r in 0..nv * np {
                for k in 0..nv {
                    out[r * nv + k] = jac[(r, k)];
                }
            }
            PyArray1::from_vec(py, out)
                .reshape([nv, np, nv])?
                .finite("torque_regressor_derivatives")
        };
        Ok((
            cube(urdyn::autodiff::Wrt::Q)?,
            cube(urdyn::autodiff::Wrt::V)?,
            cube(urdyn::autodiff::Wrt::A)?,
        ))
    }

    /// The kinematic Hessian of a frame's Jacobian, (6, nv, nv): `[r, j, k]` = ∂J[r, j]/∂qₖ
    /// (tangent space) in `convention` ("world", "local", "world_aligned"); for a joint's
    /// frame, Pinocchio's `getJointKinematicHessian`. By forward-mode dual numbers through the
    /// Jacobian.
    #[pyo3(signature = (q, frame, convention="world_aligned"))]
    fn kinematic_hessian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &str,
        convention: &str,
    ) -> PyResult<Cube<'py>> {
        let (f, conv) = self.frame_convention("kinematic_hessian", frame, convention)?;
        let q = self.q("q", q)?;
        let mut ad = urdyn::autodiff::ForwardDiff::<8>::new(&self.inner);
        let h = ad
            .frame_jacobian_hessian(q.slice(), f, conv)
            .map_err(dynamics_err)?;
        let nv = self.inner.nv();
        PyArray1::from_vec(py, h)
            .reshape([6, nv, nv])?
            .finite("kinematic_hessian")
    }

    /// Loads a URDF file. `mimic` is "follow" (mimic joints have no coordinate) or
    /// "independent"; `gravity` `[gx, gy, gz]` m/s² (default `[0, 0, -9.81]`). A file that
    /// cannot be read raises OSError (FileNotFoundError, PermissionError, … with `filename`);
    /// one that is not a valid URDF raises UrdfError.
    #[staticmethod]
    #[pyo3(signature = (path, floating_base=false, mimic="follow", gravity=None))]
    fn from_urdf(
        py: Python<'_>,
        path: std::path::PathBuf,
        floating_base: bool,
        mimic: &str,
        gravity: Option<Vec<f64>>,
    ) -> PyResult<Model> {
        let text = urdyn::read_urdf_text(&path).map_err(|e| urdf_err(py, e))?;
        Model::build(py, text, floating_base, mimic, gravity)
    }

    /// Loads a URDF document given as a string (see `from_urdf`).
    #[staticmethod]
    #[pyo3(signature = (text, floating_base=false, mimic="follow", gravity=None))]
    fn from_urdf_string(
        py: Python<'_>,
        text: String,
        floating_base: bool,
        mimic: &str,
        gravity: Option<Vec<f64>>,
    ) -> PyResult<Model> {
        Model::build(py, text, floating_base, mimic, gravity)
    }

    /// Robot name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }
    /// Number of configuration coordinates.
    #[getter]
    fn nq(&self) -> usize {
        self.inner.nq()
    }
    /// Number of velocity coordinates (degrees of freedom).
    #[getter]
    fn nv(&self) -> usize {
        self.inner.nv()
    }
    /// Names of the joints with coordinates, in the order of q and v.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner
            .coordinate_names()
            .into_iter()
            .map(String::from)
            .collect()
    }
    /// Names of every link and joint frame (`fk`, `jacobian` accept them).
    #[getter]
    fn frame_names(&self) -> Vec<String> {
        let mut seen = std::collections::HashSet::new();
        self.inner
            .frames()
            .iter()
            .filter(|f| seen.insert(f.name.clone()))
            .map(|f| f.name.clone())
            .collect()
    }
    /// Gravity in the world frame, m/s², shape (3,).
    #[getter]
    fn gravity<'py>(&self, py: Python<'py>) -> Vec1<'py> {
        PyArray1::from_slice(py, self.inner.gravity().as_slice())
    }
    /// Whether a 6-DoF floating base `root_joint` was added.
    #[getter]
    fn floating_base(&self) -> bool {
        self.floating_base
    }
    /// Mass of the moving bodies, kg: the bodies `com`, `Ag`/`hg` and the energies count.
    #[getter]
    fn total_mass(&self) -> f64 {
        self.inner.total_mass()
    }
    /// Mass of the links welded to the world (a fixed base), kg: in no dynamics quantity.
    #[getter]
    fn fixed_mass(&self) -> f64 {
        self.inner.fixed_mass()
    }
    /// Lower and upper position limits, each (nq,): a joint's URDF limits, ±inf for an
    /// unlimited coordinate (continuous joints, the floating base), ±1 for quaternion
    /// components.
    #[getter]
    fn position_limits<'py>(&self, py: Python<'py>) -> (Vec1<'py>, Vec1<'py>) {
        let (lo, hi) = self.inner.position_limits();
        (PyArray1::from_vec(py, lo), PyArray1::from_vec(py, hi))
    }

    fn __repr__(&self) -> String {
        format!(
            "Model('{}', nq={}, nv={}, floating_base={}, mimic='{}')",
            self.inner.name(),
            self.inner.nq(),
            self.inner.nv(),
            if self.floating_base { "True" } else { "False" },
            self.mimic
        )
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Reduced<'py>> {
        let f = py.import("urdyn._urdyn")?.getattr("_model_from_state")?;
        Ok((
            f,
            (
                self.urdf.clone(),
                self.floating_base,
                self.mimic.clone(),
                self.gravity.map(|g| g.to_vec()),
                self.parameters.clone(),
            ),
        ))
    }

    /// The C99 code `compile` builds: `(prefix, header, source, layout)`; `layout` is a dict
    /// with `nq`, `nv`, `frames` (the frames of fk and jacobian, in output order), `convention`
    /// and `functions` (name → `{"inputs": [(name, size)], "outputs": [(name, shape)]}`).
    /// Raises ValueError for an unknown algorithm, frame or convention, or a model the
    /// generator refuses (too large: `max_ops`; branching on the state; singular).
    #[pyo3(signature = (algorithms=None, frames=None, convention="world_aligned", max_ops=1_000_000))]
    fn _generate_c<'py>(
        &self,
        py: Python<'py>,
        algorithms: Option<Vec<String>>,
        frames: Option<Vec<String>>,
        convention: &str,
        max_ops: usize,
    ) -> PyResult<(String, String, String, Bound<'py, PyDict>)> {
        use urdyn::codegen::{self, Algorithm, Shape};
        let algorithms = match algorithms {
            None => Algorithm::ALL.to_vec(),
            Some(names) => names
                .iter()
                .map(|n| Algorithm::parse(n))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| PyValueError::new_err(format!("algorithms: {e}")))?,
        };
        let frames = match frames {
            None => Vec::new(),
            Some(names) => names
                .iter()
                .map(|n| self.frame(n))
                .collect::<PyResult<Vec<_>>>()?,
        };
        let convention = self::convention(convention)?.ok_or_else(|| {
            PyValueError::new_err("convention 'planar' is not compiled: use 'world', 'local' or 'world_aligned'")
        })?;
        let options = codegen::Options {
            algorithms,
            frames,
            convention,
            max_ops,
            ..Default::default()
        };
        let model = &self.inner;
        let program = py
            .detach(|| codegen::generate(model, &options))
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let mut model_options = Vec::new();
        if self.floating_base {
            model_options.push("floating_base=True".to_string());
        }
        if self.mimic != "follow" {
            model_options.push(format!("mimic={:?}", self.mimic));
        }
        if let Some(g) = self.gravity {
            model_options.push(format!("gravity={g:?}"));
        }
        if self.parameters.is_some() {
            model_options.push("with_dynamic_parameters".to_string());
            let digits: Vec<String> = self
                .parameters
                .iter()
                .flatten()
                .map(|x| format!("{:016x}", x.to_bits()))
                .collect();
            model_options.push(format!("parameters {}", digits.join("")));
        }
        let provenance = codegen::Provenance::of_urdf(
            "Model.from_urdf",
            self.urdf.as_bytes(),
            &model_options.join(", "),
        );
        let prefix = codegen::emit_c::identifier(model.name());
        let (header, source) = codegen::emit_c(&program, &provenance, &prefix);
        let layout = PyDict::new(py);
        layout.set_item("nq", program.nq)?;
        layout.set_item("nv", program.nv)?;
        layout.set_item("frames", program.frames.clone())?;
        // Names resolve as the Model resolves them (Model::frame_id: a link before a joint of
        // the same name), to the position of that frame among the compiled ones.
        let compiled: Vec<usize> = if options.frames.is_empty() {
            (0..model.frames().len()).collect()
        } else {
            options.frames.clone()
        };
        let lookup = PyDict::new(py);
        for name in &program.frames {
            if let Ok(id) = model.frame_id(name)
                && let Some(k) = compiled.iter().position(|&f| f == id)
            {
                lookup.set_item(name, k)?;
            }
        }
        layout.set_item("frame_index", lookup)?;
        layout.set_item(
            "convention",
            match program.convention {
                JacobianConvention::World => "world",
                JacobianConvention::Local => "local",
                JacobianConvention::WorldAligned => "world_aligned",
            },
        )?;
        let functions = PyDict::new(py);
        for f in &program.functions {
            let entry = PyDict::new(py);
            entry.set_item("inputs", f.inputs.clone())?;
            let outputs: Vec<(&str, Vec<usize>)> = f
                .outputs
                .iter()
                .map(|&(name, shape)| {
                    let dims = match shape {
                        Shape::Vector(n) => vec![n],
                        Shape::Matrix(r, c) => vec![r, c],
                        Shape::PerFrame(n, r, c) => vec![n, r, c],
                    };
                    (name, dims)
                })
                .collect();
            entry.set_item("outputs", outputs)?;
            functions.set_item(f.algorithm.name(), entry)?;
        }
        layout.set_item("functions", functions)?;
        Ok((prefix, header, source, layout))
    }

    /// Straight-line C generated for this robot, compiled with the system C compiler into a
    /// cache directory (keyed by the generated source, which names the URDF's SHA-256 and
    /// the urdyn version) and loaded: an object with this model's methods for the algorithms
    /// asked (`rnea`, `nonlinear_effects`/`nle`, `gravity_torques`/`gravity_torque`,
    /// `mass_matrix`, `forward_dynamics`/`aba`, `Minv`, `rnea_derivatives`,
    /// `aba_derivatives`, `fk`, `jacobian`), computing the same results (within 1e-12
    /// relative) and raising the same errors. See `urdyn.compile` for the arguments;
    /// raises `urdyn.CompilerNotFoundError` when no C compiler is found.
    #[pyo3(signature = (algorithms=None, **kwargs))]
    fn compile<'py>(
        slf: &Bound<'py, Self>,
        algorithms: Option<Bound<'py, PyAny>>,
        kwargs: Option<Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let f = py.import("urdyn._compile")?.getattr("compile")?;
        let args = (slf.clone(), algorithms);
        f.call(args, kwargs.as_ref())
    }

    /// The neutral configuration (zeros, identity quaternions [0, 0, 0, 1]), shape (nq,).
    fn neutral<'py>(&self, py: Python<'py>) -> Vec1<'py> {
        PyArray1::from_vec(py, self.inner.neutral_configuration())
    }

    /// `q ⊕ qd·dt`, shape (nq,): q moved along the velocity `qd` (nv) for `dt` seconds on
    /// each joint's manifold (revolute and prismatic: q + qd·dt; planar and floating joints:
    /// the exponential of the child-frame twist, quaternions kept unit). Pinocchio's
    /// `integrate(model, q, v)` is `integrate(q, v)`.
    #[pyo3(signature = (q, qd, dt=1.0))]
    fn integrate<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        dt: f64,
    ) -> PyResult<Vec1<'py>> {
        if !dt.is_finite() {
            return Err(PyValueError::new_err(format!("dt must be finite, got {dt}")));
        }
        let (q, qd) = (self.q("q", q)?, self.v("qd", qd)?);
        let mut out = vec![0.0; self.inner.nq()];
        self.inner
            .integrate(q.slice(), qd.slice(), dt, &mut out)
            .map_err(input_err)?;
        PyArray1::from_vec(py, out).finite("integrate")
    }

    /// `q1 ⊖ q0`, shape (nv,): the velocity-space vector v with `integrate(q0, v) = q1`
    /// (revolute angles not wrapped; planar and floating joints take the shortest rotation).
    fn difference<'py>(
        &self,
        py: Python<'py>,
        q0: &Bound<'py, PyAny>,
        q1: &Bound<'py, PyAny>,
    ) -> PyResult<Vec1<'py>> {
        let (q0, q1) = (self.q("q0", q0)?, self.q("q1", q1)?);
        let mut out = vec![0.0; self.inner.nv()];
        self.inner
            .difference(q0.slice(), q1.slice(), &mut out)
            .map_err(input_err)?;
        PyArray1::from_vec(py, out).finite("difference")
    }

    /// ∂(q′ ⊖ q)/∂q′ at q′ = q, shape (nv, nq): a derivative along q ⊕ δ (what every
    /// derivative method returns, e.g. `dtau_dq`) times this matrix is the derivative with
    /// respect to the coordinates of q. The identity for revolute and prismatic joints; for a
    /// floating base [Rᵀ, 0; 0, 2E(q)ᵀ/|q|²] (quaternion derivatives orthogonal to q).
    fn chart_jacobian<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Mat<'py>> {
        let q = self.q("q", q)?;
        let (nv, nq) = (self.inner.nv(), self.inner.nq());
        let mut out = vec![0.0; nv * nq];
        self.inner
            .chart_jacobian(q.slice(), &mut out)
            .map_err(input_err)?;
        matrix(py, nv, nq, |r, c| out[r * nq + c]).finite("chart_jacobian")
    }

    /// A random configuration (seeded, the same on every machine), shape (nq,): each limited
    /// coordinate uniform within `position_limits`, unlimited angles in [−π, π), unlimited
    /// translations in [−1, 1) m, quaternions uniform on the unit sphere.
    #[pyo3(signature = (seed=0))]
    fn random_configuration<'py>(&self, py: Python<'py>, seed: u64) -> Vec1<'py> {
        let mut r = urdyn::SplitMix64(seed);
        PyArray1::from_vec(py, self.inner.random_configuration(|| r.next_f64()))
    }

    /// Placement of a link or joint frame in the world, as a 4×4 homogeneous transform.
    fn fk<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>, frame: &str) -> PyResult<Mat<'py>> {
        let q = self.q("q", q)?;
        let f = self.frame(frame)?;
        let x = self
            .with_data(|m, d| {
                urdyn::body_placements(m, d, q.slice())?;
                urdyn::frame_placement(m, d, f)
            })
            .map_err(input_err)?;
        matrix(py, 4, 4, |r, c| match (r, c) {
            (3, 3) => 1.0,
            (3, _) => 0.0,
            (r, 3) => x.translation[r],
            (r, c) => x.rotation[(r, c)],
        })
        .finite("fk")
    }

    /// Geometric Jacobian of a frame, (6, nv), rows [v; ω]: convention "world" (the body
    /// point at the world origin, world axes), "local" (frame origin, frame axes),
    /// "world_aligned" (frame origin, world axes); "planar" gives the (3, nv) planar task
    /// Jacobian [ė₁·p, ė₂·p, φ̇] of a planar model.
    #[pyo3(signature = (q, frame, convention="world_aligned"))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &str,
        convention: &str,
    ) -> PyResult<Mat<'py>> {
        let conv = self::convention(convention)?;
        let q = self.q("q", q)?;
        let f = self.frame(frame)?;
        let j = match conv {
            Some(conv) => self
                .with_data(|m, d| {
                    urdyn::frame_jacobian(m, d, q.slice(), f, conv).map(|j| j.to_numpy(py))
                })
                .map_err(input_err),
            None => {
                let plane = urdyn::MotionPlane::of(&self.inner)
                    .map_err(|e| PyValueError::new_err(format!("convention 'planar': {e}")))?;
                self.with_data(|m, d| {
                    urdyn::planar_jacobian(m, d, &plane, q.slice(), f).map(|j| j.to_numpy(py))
                })
                .map_err(input_err)
            }
        };
        j?.finite("jacobian")
    }

    /// Centroidal momentum matrix A_g(q), (6, nv): rows [linear; angular about the COM],
    /// world axes; h_g = A_g qd.
    #[pyo3(name = "Ag")]
    fn ag<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Mat<'py>> {
        let q = self.q("q", q)?;
        let zeros = vec![0.0; self.inner.nv()];
        self.with_data(|m, d| urdyn::ccrba(m, d, q.slice(), &zeros).map(|(a, _)| a.to_numpy(py)))
            .map_err(input_err)
            .and_then(|r| r.finite("Ag"))
    }

    /// World placements of a frame over a batch: q (N, nq) → (N, 4, 4) homogeneous
    /// transforms (as `fk`).
    #[pyo3(signature = (q, frame, *, out=None))]
    fn fk_batch<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &str,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Py<PyAny>> {
        let frame = self.frame(frame)?;
        self.batch(py, BatchAlgorithm::FramePlacement { frame }, &[q], out)
    }

    /// Jacobians of a frame over a batch: q (N, nq) → (N, 6, nv), in `convention` ("world",
    /// "local", "world_aligned"; as `jacobian`).
    #[pyo3(signature = (q, frame, convention="world_aligned", *, out=None))]
    fn jacobian_batch<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        frame: &str,
        convention: &str,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Py<PyAny>> {
        let convention = self::convention(convention)?.ok_or_else(|| {
            PyValueError::new_err("jacobian_batch: convention 'planar' has no batch path")
        })?;
        let frame = self.frame(frame)?;
        self.batch(py, BatchAlgorithm::FrameJacobian { frame, convention }, &[q], out)
    }
}

impl Model {
    /// The batch engine (the model in SIMD lanes), made on the first batch call.
    fn engine(&self) -> &BatchEngine {
        self.engine.get_or_init(|| BatchEngine::new(&self.inner))
    }

    /// The trailing shape of each output of `alg` (after N).
    fn output_shapes(&self, alg: BatchAlgorithm) -> Vec<Vec<usize>> {
        let nv = self.inner.nv();
        match alg {
            BatchAlgorithm::Rnea
            | BatchAlgorithm::Nle
            | BatchAlgorithm::Gravity
            | BatchAlgorithm::Aba => {
                vec![vec![nv]]
            }
            BatchAlgorithm::RneaVjp => vec![vec![nv]; 3],
            BatchAlgorithm::FramePlacement { .. } => vec![vec![4, 4]],
            BatchAlgorithm::FrameJacobian { .. } => vec![vec![6, nv]],
            other => vec![vec![nv, nv]; other.outputs(&self.inner).len()],
        }
    }

    /// Runs a batch (see "Batches" in the class documentation): the inputs copied (under the
    /// GIL, block by block for float64 C-contiguous arrays) into memory of their own and checked, the outputs new arrays or `out`, computed
    /// with the GIL released in blocks of [`BATCH_BLOCK`] states between which Ctrl-C is
    /// honoured.
    fn batch<'py>(
        &self,
        py: Python<'py>,
        alg: BatchAlgorithm,
        inputs: &[&Bound<'py, PyAny>],
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Py<PyAny>> {
        let names = alg.inputs();
        let (n, arrays) = self.batch_inputs(py, names, inputs, out)?;
        let slices: Vec<(&[f64], bool)> = arrays
            .iter()
            .map(|a| match a {
                BatchInput::Private(a) => a.as_slice().map(|s| (s, false)),
                BatchInput::Shared(a) => a.as_slice().map(|s| (s, true)),
            })
            .collect::<Result<_, _>>()?;
        // Every state is checked before the first block is written (under the GIL when an
        // input is the caller's own array).
        let engine = self.engine();
        let whole: Vec<&[f64]> = slices.iter().map(|&(x, _)| x).collect();
        let checked = if slices.iter().any(|&(_, shared)| shared) {
            engine.check_inputs(alg, n, &whole)
        } else {
            py.detach(|| engine.check_inputs(alg, n, &whole))
        };
        checked.map_err(|e| batch_err(e, 0))?;
        // The blocks of the shared inputs, copied under the GIL.
        let mut copies: Vec<Vec<f64>> = slices
            .iter()
            .enumerate()
            .map(|(k, &(_, shared))| {
                let w = if k == 0 {
                    self.inner.nq()
                } else {
                    self.inner.nv()
                };
                Vec::with_capacity(if shared { BATCH_BLOCK.min(n) * w } else { 0 })
            })
            .collect();
        let shapes = self.output_shapes(alg);
        let outs = self.batch_outputs(py, alg, n, &shapes, out)?;
        let out_names: Vec<&str> = alg.outputs(&self.inner).iter().map(|o| o.0).collect();
        let mut writers: Vec<numpy::PyReadwriteArrayDyn<'py, f64>> = outs
            .iter()
            .zip(&out_names)
            .map(|(o, name)| {
                o.try_readwrite().map_err(|_| {
                    PyValueError::new_err(format!("out ({name}) is read-only or in use"))
                })
            })
            .collect::<Result<_, _>>()?;
        let mut views: Vec<&mut [f64]> = writers
            .iter_mut()
            .map(|w| w.as_slice_mut())
            .collect::<Result<_, _>>()?;
        let widths: Vec<usize> = shapes.iter().map(|s| s.iter().product()).collect();
        let (nq, nv) = (self.inner.nq(), self.inner.nv());
        let mut start = 0;
        while start < n {
            let end = (start + BATCH_BLOCK).min(n);
            let rows = end - start;
            for (k, (&(x, shared), copy)) in slices.iter().zip(&mut copies).enumerate() {
                if shared {
                    let w = if k == 0 { nq } else { nv };
                    copy.clear();
                    copy.extend_from_slice(&x[start * w..end * w]);
                }
            }
            let ins: Vec<&[f64]> = slices
                .iter()
                .zip(&copies)
                .enumerate()
                .map(|(k, (&(x, shared), copy))| {
                    let w = if k == 0 { nq } else { nv };
                    if shared {
                        copy.as_slice()
                    } else {
                        &x[start * w..end * w]
                    }
                })
                .collect();
            let mut block: Vec<&mut [f64]> = views
                .iter_mut()
                .zip(&widths)
                .map(|(v, &w)| &mut v[start * w..end * w])
                .collect();
            let result = py.detach(|| engine.run(alg, rows, &ins, &mut block));
            if let Err(e) = result {
                return Err(batch_err(e, start));
            }
            py.check_signals()?;
            start = end;
        }
        // A result that overflowed: FloatingPointError naming the lowest such state.
        let bad = views.iter().zip(&widths).filter_map(|(v, &w)| {
            v.chunks_exact(w.max(1))
                .position(|row| !row.iter().all(|x| x.is_finite()))
        });
        if let Some(i) = bad.min() {
            return Err(PyFloatingPointError::new_err(format!(
                "state {i}: the result is not finite (it overflows at this state)"
            )));
        }
        drop(views);
        drop(writers);
        Ok(if outs.len() == 1 {
            outs[0].clone().into_any().unbind()
        } else {
            pyo3::types::PyTuple::new(py, outs)?.into_any().unbind()
        })
    }

    /// The output arrays: new zeros, or `out` (one array, or a tuple of as many as the
    /// outputs) checked: float64, C-contiguous, writeable, of the exact shape.
    fn batch_outputs<'py>(
        &self,
        py: Python<'py>,
        alg: BatchAlgorithm,
        n: usize,
        shapes: &[Vec<usize>],
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Vec<Bound<'py, numpy::PyArrayDyn<f64>>>> {
        let full = |s: &Vec<usize>| -> Vec<usize> {
            std::iter::once(n).chain(s.iter().copied()).collect()
        };
        let Some(out) = out.filter(|o| !o.is_none()) else {
            return Ok(shapes
                .iter()
                .map(|s| numpy::PyArrayDyn::<f64>::zeros(py, full(s), false))
                .collect());
        };
        let names: Vec<&str> = alg.outputs(&self.inner).iter().map(|o| o.0).collect();
        let items: Vec<Bound<'py, PyAny>> = if shapes.len() == 1 {
            vec![out.clone()]
        } else {
            let t = out.cast::<pyo3::types::PyTuple>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "out must be a tuple of {} arrays ({})",
                    shapes.len(),
                    names.join(", ")
                ))
            })?;
            if t.len() != shapes.len() {
                return Err(PyValueError::new_err(format!(
                    "out must be a tuple of {} arrays ({}), got {}",
                    shapes.len(),
                    names.join(", "),
                    t.len()
                )));
            }
            t.iter().collect()
        };
        let mut arrays = Vec::with_capacity(items.len());
        for ((item, s), name) in items.iter().zip(shapes).zip(&names) {
            let want = full(s);
            let a = item.cast::<numpy::PyArrayDyn<f64>>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "out ({name}) must be a float64 numpy array of shape {want:?}"
                ))
            })?;
            if a.shape() != want.as_slice() {
                return Err(PyValueError::new_err(format!(
                    "out ({name}) has shape {:?}, expected {want:?}",
                    a.shape()
                )));
            }
            if !a.is_c_contiguous() {
                return Err(PyValueError::new_err(format!(
                    "out ({name}) must be C-contiguous"
                )));
            }
            arrays.push(a.clone());
        }
        for i in 0..arrays.len() {
            for j in 0..i {
                if arrays[i].is(&arrays[j]) {
                    return Err(PyValueError::new_err("out: the arrays must be distinct"));
                }
            }
        }
        Ok(arrays)
    }
}

/// A batch error as Python's: `ValueError` for bad input (naming the state and the field),
/// `SingularError` (with `row`) for a singular M, `IndexError` for a frame out of range.
fn batch_err(e: BatchError, offset: usize) -> PyErr {
    match e {
        BatchError::Input { state, error } => {
            PyValueError::new_err(format!("state {}: {error}", state + offset))
        }
        BatchError::Dynamics { state, error } => singular_err(error, Some(state + offset)),
        other => PyValueError::new_err(other.to_string()),
    }
}

#[pyfunction]
#[pyo3(signature = (urdf, floating_base, mimic, gravity, parameters=None))]
fn _model_from_state(
    py: Python<'_>,
    urdf: String,
    floating_base: bool,
    mimic: &str,
    gravity: Option<Vec<f64>>,
    parameters: Option<Vec<f64>>,
) -> PyResult<Model> {
    let model = Model::build(py, urdf, floating_base, mimic, gravity)?;
    match parameters {
        Some(p) => model.with_parameters(&p),
        None => Ok(model),
    }
}

/// The closed form of a planar model: M, C, g, FK and the task Jacobian, as text, LaTeX,
/// code (`emit`) or sympy matrices (`to_sympy`).
#[pyclass(module = "urdyn", name = "ClosedForm", frozen)]
struct ClosedForm {
    /// The equations as text (every digit).
    #[pyo3(get)]
    text: String,
    /// The equations as LaTeX (one `align*`).
    #[pyo3(get)]
    latex: String,
    /// Whether the parameters are symbols.
    #[pyo3(get)]
    symbolic: bool,
    inner: urdyn::closed_form::ClosedForm,
    robot: String,
}

const LANGUAGES: &str = "python, rust, c, sympy, json";

impl ClosedForm {
    fn frame_arg<'a>(&self, frame: Option<&'a str>) -> PyResult<Option<&'a str>> {
        if let Some(f) = frame
            && self.inner.frame(Some(f)).is_none()
        {
            return Err(PyKeyError::new_err(format!(
                "frame: '{}' is not a link frame of the closed form",
                f.escape_debug()
            )));
        }
        Ok(frame)
    }
}

#[pymethods]
impl ClosedForm {
    fn __str__(&self) -> String {
        self.text.clone()
    }
    fn __repr__(&self) -> String {
        format!("ClosedForm(<{} lines>)", self.text.lines().count())
    }
    /// The equations as text (or LaTeX), `digits` significant digits (1–17; None: every
    /// digit), the pose and Jacobian of `frame` (None: the tip). KeyError for an unknown frame.
    #[pyo3(signature = (latex=false, digits=None, frame=None))]
    fn render(&self, latex: bool, digits: Option<u32>, frame: Option<&str>) -> PyResult<String> {
        if digits.is_some_and(|d| !(1..=17).contains(&d)) {
            return Err(PyValueError::new_err("digits must be between 1 and 17"));
        }
        Ok(self.inner.render_with(&urdyn::closed_form::RenderOptions {
            style: if latex {
                urdyn::closed_form::Style::Latex
            } else {
                urdyn::closed_form::Style::Text
            },
            digits,
            frame: self.frame_arg(frame)?,
            title: &[],
        }))
    }
    /// The equations as code: `language` one of python, rust, c, sympy, json (the C header
    /// and source as one translation unit); fk and jacobian of `frame` (None: the tip).
    /// ValueError for an unknown language, KeyError for an unknown frame.
    #[pyo3(signature = (language, frame=None))]
    fn emit(&self, language: &str, frame: Option<&str>) -> PyResult<String> {
        let lang: urdyn::closed_form::Language = language
            .parse()
            .map_err(|e: String| PyValueError::new_err(format!("{e}; languages: {LANGUAGES}")))?;
        let e = urdyn::closed_form::emit(
            &self.inner,
            lang,
            &urdyn::closed_form::EmitOptions {
                frame: self.frame_arg(frame)?,
                robot: &self.robot,
                source: "urdyn.derive",
                c_header: None,
            },
        )
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(e.single_file())
    }
    /// The sympy objects of the closed form: a dict with mass_matrix, coriolis, gravity, nle
    /// (sympy Matrices), kinetic_energy, potential_energy, fk, jacobian, the symbols q and qd,
    /// and parameters (symbol -> value; symbols only when derived with symbolic=True).
    /// ImportError when sympy is not installed (`pip install sympy`).
    #[pyo3(signature = (frame=None))]
    fn to_sympy<'py>(&self, py: Python<'py>, frame: Option<&str>) -> PyResult<Bound<'py, PyAny>> {
        if py.import("sympy").is_err() {
            return Err(PyImportError::new_err(
                "ClosedForm.to_sympy needs sympy, an optional dependency: pip install sympy",
            ));
        }
        let code = self.emit("sympy", frame)?;
        let code = std::ffi::CString::new(code)
            .map_err(|_| PyValueError::new_err("the sympy module holds a NUL byte"))?;
        let module = PyModule::from_code(py, &code, c"urdyn_closed_form.py", c"urdyn_closed_form")?;
        module.getattr("matrices")?.call0()
    }
}

fn planar_system(
    model: &urdyn::Model,
    symbolic: bool,
) -> PyResult<urdyn::closed_form::PlanarSystem> {
    if model.nv() > MAX_CLOSED_FORM_DOF {
        return Err(PyValueError::new_err(format!(
            "'{}' has {} coordinates; derive and compare take at most {MAX_CLOSED_FORM_DOF} (the equations grow like n⁵)",
            model.name(),
            model.nv()
        )));
    }
    let s = if symbolic {
        urdyn::closed_form::PlanarSystem::symbolic(model)
    } else {
        urdyn::closed_form::PlanarSystem::numeric(model)
    };
    s.map_err(|e| PyValueError::new_err(e.to_string()))
}

/// Derives the closed form of a planar model from its Lagrangian (`symbolic=True` names the
/// parameters mᵢ, Lᵢ, dᵢ, rᵢ, Iᵢ, g; subscripts are body numbers). Raises ValueError for a
/// model that is not planar or has more than 24 coordinates.
#[pyfunction]
#[pyo3(signature = (model, symbolic=false))]
fn derive(model: &Model, symbolic: bool) -> PyResult<ClosedForm> {
    let system = planar_system(&model.inner, symbolic)?;
    let cf = urdyn::closed_form::derive(&system, !symbolic);
    if let Some(what) = cf.non_finite() {
        return Err(PyFloatingPointError::new_err(format!(
            "derive: the closed form overflows ({what} has a coefficient that is not finite); symbolic=True prints it with the parameters as symbols"
        )));
    }
    Ok(ClosedForm {
        text: cf.render(urdyn::closed_form::Style::Text),
        latex: cf.render(urdyn::closed_form::Style::Latex),
        symbolic,
        inner: cf,
        robot: model.inner.name().to_string(),
    })
}

/// Compares the closed form with the recursive algorithms at `states` seeded random states.
/// Returns {"passed": bool, "tolerance": float, "quantities": [{"name", "max_abs",
/// "max_rel", "compared", "skipped", "non_finite"}], "table": str}; any non-finite value
/// (closed form or recursive) fails.
#[pyfunction]
#[pyo3(signature = (model, states=20, seed=1, tolerance=1e-12, symbolic=false))]
fn compare<'py>(
    py: Python<'py>,
    model: &Model,
    states: usize,
    seed: u64,
    tolerance: f64,
    symbolic: bool,
) -> PyResult<Bound<'py, PyDict>> {
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(PyValueError::new_err("tolerance must be a positive number"));
    }
    if !(1..=1_000_000).contains(&states) {
        return Err(PyValueError::new_err(
            "states must be between 1 and 1000000",
        ));
    }
    let system = planar_system(&model.inner, symbolic)?;
    let cf = urdyn::closed_form::derive(&system, !symbolic);
    let c = urdyn::closed_form::compare(&model.inner, &cf, states, seed).map_err(input_err)?;
    let tol = tolerance.max(100.0 * system.plane.deviation);
    let list = PyList::empty(py);
    let mut table = format!(
        "{:<8} {:>12} {:>12}  status\n",
        "quantity", "max abs", "max rel"
    );
    for q in &c.quantities {
        let d = PyDict::new(py);
        d.set_item("name", q.name)?;
        d.set_item("max_abs", q.max_abs)?;
        d.set_item("max_rel", q.max_rel)?;
        d.set_item("compared", q.compared)?;
        d.set_item("skipped", q.skipped.clone())?;
        d.set_item("non_finite", q.non_finite)?;
        list.append(d)?;
        let status = if q.non_finite > 0 {
            "FAIL (non-finite)"
        } else if q.compared == 0 {
            "not compared"
        } else if q.passed(tol) {
            "ok"
        } else {
            "FAIL"
        };
        table += &format!(
            "{:<8} {:>12.3e} {:>12.3e}  {status}\n",
            q.name, q.max_abs, q.max_rel
        );
    }
    let out = PyDict::new(py);
    out.set_item("passed", c.passed(tol))?;
    out.set_item("tolerance", tol)?;
    out.set_item("quantities", list)?;
    out.set_item("table", table)?;
    Ok(out)
}

#[pymodule]
fn _urdyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    load_numpy_api(m.py())?;
    batch_threads()?;
    m.add_class::<Model>()?;
    m.add_class::<ClosedForm>()?;
    m.add_class::<constraints::Contact>()?;
    m.add(
        "ConstraintError",
        m.py().get_type::<constraints::ConstraintError_>(),
    )?;
    m.add_function(wrap_pyfunction!(derive, m)?)?;
    m.add_function(wrap_pyfunction!(compare, m)?)?;
    m.add_function(wrap_pyfunction!(_model_from_state, m)?)?;
    m.add("UrdfError", m.py().get_type::<UrdfError>())?;
    m.add("SingularError", m.py().get_type::<SingularError>())?;
    Ok(())
}
