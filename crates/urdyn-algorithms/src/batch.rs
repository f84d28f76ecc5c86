//! Many states per call: SIMD lanes inside each thread, rayon threads on top.
//!
//! [`BatchEngine`] evaluates one algorithm ([`BatchAlgorithm`]) on `N` states given as
//! row-major `(N × nq)` / `(N × nv)` arrays into preallocated row-major outputs. Each worker
//! computes `W` states per call of the generic algorithm, in the number type
//! [`Lanes<W>`](urdyn_spatial::Lanes) — the same code as the `f64` path, one state per lane —
//! compiled for the widest instruction set the CPU has, detected at run time
//! ([`SimdLevel`]): AVX-512 (`W = 8`), AVX2 (`W = 4`), or the generic x86-64/other build
//! (`W = 2`). A binary built for generic x86-64 gets the AVX2/AVX-512 code without
//! `-C target-cpu=native`.
//!
//! * **Results** are those of the scalar path: every operation is the `f64` operation lane
//!   by lane, in the same order (no fused multiply-add; `sin`/`cos` the same branch-free
//!   kernel), except where the `f64` path hands dense `nv × nv` products and factors to faer
//!   (the ABA derivatives, mimic models' ABA and M⁻¹), which rounds differently;
//!   `tests/batch.rs` compares every algorithm with the scalar one on random trees of every
//!   joint kind, mimic and free-flyer models (1e-14 of the output's scale, 1e-13 there).
//! * **Branches on values** are taken per block: a pivot test passes only when it passes on
//!   every lane; a block with a failing lane is recomputed state by state on the scalar path,
//!   which gives the exact error of the lowest failing state (and the results of the others).
//!   Series switches compute both sides and select lane by lane where lanes disagree.
//! * **Remainder**: a last block of fewer than `W` states is padded with copies of its last
//!   state; only the real states are written.
//! * **Threads**: rayon's current pool (run inside `ThreadPool::install` to choose the
//!   number); each worker takes chunks of consecutive states in increasing order and keeps
//!   one lane `Data` sized for the algorithm ([`Data::kinematic`] for RNEA, h, g, ABA, FK and
//!   Jacobians — no `nv × nv` matrix — [`Data::dynamics`] for CRBA, [`Data::new`] for the
//!   derivatives and M⁻¹), reused across calls of the same engine.
//! * **Errors**: every input is checked before anything is written (shapes, finiteness,
//!   quaternion norms: [`BatchError`] names the lowest failing state and the field); an error
//!   found while computing (a singular articulated inertia in ABA, M⁻¹ or the ABA derivatives)
//!   names the lowest failing state, and the outputs then hold the results of every state
//!   before that state's chunk of [`CHUNK_BLOCKS`] blocks; nothing at or after it is written
//!   (chunks commit in order).
//!
//! [`map_states`] is the older interface: any closure over a `Data`, one state at a time.

use crate::{Data, DynamicsError, InputError, JacobianConvention};
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex};
use urdyn_model::Model;
use urdyn_spatial::{Lanes, Real};

/// Evaluates `f(&mut data, i)` for every state index `i` in `0..count` on rayon's current
/// thread pool and returns the results in index order. The indices are cut into one
/// contiguous block per thread of the pool and each block gets one `Data`: exactly as many
/// `Data` as threads, never one per state. Run inside `rayon::ThreadPool::install` to choose
/// the number of threads.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let qs: Vec<[f64; 1]> = (0..1000).map(|k| [k as f64 * 1e-3]).collect();
/// let g: Vec<f64> = urdyn_algorithms::batch::map_states(&model, qs.len(), |data, i| {
///     urdyn_algorithms::gravity_torques(&model, data, &qs[i]).unwrap()[0]
/// });
/// assert_eq!(g.len(), 1000);
/// ```
pub fn map_states<T, F, S: Real>(model: &Model<S>, count: usize, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(&mut Data<S>, usize) -> T + Sync,
{
    map_states_with(model, count, Data::new, f)
}

/// [`map_states`] with each thread's `Data` made by `make` (e.g. `Data::dynamics` when no
/// derivative is asked for, a quarter of the memory of `Data::new`).
pub fn map_states_with<T, F, D, S: Real>(model: &Model<S>, count: usize, make: D, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(&mut Data<S>, usize) -> T + Sync,
    D: Fn(&Model<S>) -> Data<S> + Sync,
{
    map_states_init(count, || make(model), f)
}

/// [`map_states_with`] for any per-thread workspace `W` (a `Data` with more beside it): `init`
/// makes one per thread.
pub fn map_states_init<T, W, F, I>(count: usize, init: I, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(&mut W, usize) -> T + Sync,
    I: Fn() -> W + Sync,
{
    let blocks = rayon::current_num_threads().clamp(1, count.max(1));
    let per = count.div_ceil(blocks);
    let parts: Vec<Vec<T>> = (0..blocks)
        .into_par_iter()
        .map(|b| {
            let range = (b * per).min(count)..((b + 1) * per).min(count);
            if range.is_empty() {
                return Vec::new();
            }
            let mut work = init();
            range.map(|i| f(&mut work, i)).collect()
        })
        .collect();
    let mut out = Vec::with_capacity(count);
    for p in parts {
        out.extend(p);
    }
    out
}

/// What a batch computes for each state. Inputs and outputs are row-major per state; matrices
/// are stored row by row (`out[r * ncols + c]`), as NumPy lays out `(N, rows, cols)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BatchAlgorithm {
    /// `τ = RNEA(q, q̇, q̈)`: inputs `q, qd, qdd`; output `tau` (nv).
    Rnea,
    /// `h(q, q̇)`: inputs `q, qd`; output `nle` (nv).
    Nle,
    /// `g(q)`: input `q`; output `gravity` (nv).
    Gravity,
    /// `M(q)`: input `q`; output `mass_matrix` (nv × nv).
    Crba,
    /// `q̈ = ABA(q, q̇, τ)`: inputs `q, qd, tau`; output `qdd` (nv).
    Aba,
    /// `∂τ/∂q, ∂τ/∂q̇`: inputs `q, qd, qdd`; outputs `dtau_dq`, `dtau_dqd` (nv × nv each).
    RneaDerivatives,
    /// The vector–Jacobian product of RNEA for a cotangent `τ̄` ([`crate::rnea_vjp()`], O(n)):
    /// inputs `q, qd, qdd, tau_bar`; outputs `vjp_dq = τ̄ᵀ∂τ/∂q`, `vjp_dqd = τ̄ᵀ∂τ/∂q̇`,
    /// `vjp_dqdd = M τ̄` (nv each).
    RneaVjp,
    /// `∂q̈/∂q, ∂q̈/∂q̇, M⁻¹`: inputs `q, qd, tau`; outputs `dqdd_dq`, `dqdd_dqd`, `minv`.
    AbaDerivatives,
    /// `M⁻¹(q)`: input `q`; output `minv` (nv × nv).
    Minv,
    /// The world placement of frame `frame`: input `q`; output `placement`, the 4 × 4
    /// homogeneous matrix `[R p; 0 1]`.
    FramePlacement {
        /// Frame index (`Model::frame_id`).
        frame: usize,
    },
    /// The frame's geometric Jacobian in `convention`: input `q`; output `jacobian` (6 × nv,
    /// linear rows first).
    FrameJacobian {
        /// Frame index (`Model::frame_id`).
        frame: usize,
        /// World, local or world-aligned.
        convention: JacobianConvention,
    },
}

/// The input arrays of a batch algorithm: `q` is `(N × nq)`, the others `(N × nv)`.
const Q: &[&str] = &["q"];
const Q_QD: &[&str] = &["q", "qd"];
const Q_QD_QDD: &[&str] = &["q", "qd", "qdd"];
const Q_QD_TAU: &[&str] = &["q", "qd", "tau"];
const Q_QD_QDD_TAU_BAR: &[&str] = &["q", "qd", "qdd", "tau_bar"];

impl BatchAlgorithm {
    /// The names of the input arrays, in order (`q` first).
    pub fn inputs(&self) -> &'static [&'static str] {
        match self {
            BatchAlgorithm::Rnea | BatchAlgorithm::RneaDerivatives => Q_QD_QDD,
            BatchAlgorithm::Nle => Q_QD,
            BatchAlgorithm::RneaVjp => Q_QD_QDD_TAU_BAR,
            BatchAlgorithm::Aba | BatchAlgorithm::AbaDerivatives => Q_QD_TAU,
            _ => Q,
        }
    }

    /// The output arrays: name and number of values per state, in order.
    pub fn outputs<S: Real>(&self, model: &Model<S>) -> Vec<(&'static str, usize)> {
        let (table, count) = self.output_table(model.nv());
        table[..count].to_vec()
    }

    /// The floating-point operations of one call on one state (`inputs`: the arrays
    /// [`inputs`](BatchAlgorithm::inputs) names, one state each, `&[]` for those it does not
    /// take), counted in [`Counted`](urdyn_spatial::Counted) numbers on the scalar path:
    /// the work per state, which the batch kernels do lane by lane (their `sin`/`cos` aside,
    /// a polynomial of about 30 flops per lane instead of `libm`). Exact-zero skips make the
    /// count depend on the state: count at a generic one.
    pub fn count_ops(
        &self,
        model: &Model,
        inputs: [&[f64]; 4],
    ) -> Result<urdyn_spatial::OpCounts, DynamicsError> {
        use urdyn_spatial::Counted;
        let counted: Model<Counted> = model.cast();
        let x: [Vec<Counted>; 4] =
            std::array::from_fn(|k| inputs[k].iter().map(|&v| Counted(v)).collect());
        let (table, count) = self.output_table(model.nv());
        let width: usize = table[..count].iter().map(|(_, w)| w).sum();
        let mut out = vec![Counted(0.0); width];
        Counted::reset();
        self.evaluate(
            &counted,
            [&x[0][..], &x[1][..], &x[2][..], &x[3][..]],
            &mut out,
        )?;
        Ok(Counted::counts())
    }

    /// One state on the scalar path in any number type: the computation every batch kernel
    /// does lane by lane, and what code generation traces. `inputs` are the arrays
    /// [`inputs`](BatchAlgorithm::inputs) names (`&[]` for those it does not take), `out` the
    /// [`outputs`](BatchAlgorithm::outputs) one after the other (matrices row by row).
    /// The inputs are checked as by the scalar entry points (lengths, finite numbers,
    /// quaternion norms), the frame index by `frame_placement`/`frame_jacobian`.
    pub fn evaluate<S: Real>(
        &self,
        model: &Model<S>,
        inputs: [&[S]; 4],
        out: &mut [S],
    ) -> Result<(), DynamicsError> {
        let (table, count) = self.output_table(model.nv());
        let width: usize = table[..count].iter().map(|(_, w)| w).sum();
        if out.len() != width {
            return Err(InputError::Length {
                name: "out",
                expected: width,
                got: out.len(),
            }
            .into());
        }
        let mut data = self.workspace(!model.mimic().is_identity()).make(model);
        compute_one(*self, model, &mut data, inputs, out)
    }

    /// [`outputs`](BatchAlgorithm::outputs) without allocating: the first `count` entries.
    fn output_table(&self, nv: usize) -> ([(&'static str, usize); 3], usize) {
        let m = nv * nv;
        let one = |name, width| ([(name, width), ("", 0), ("", 0)], 1);
        match self {
            BatchAlgorithm::Rnea => one("tau", nv),
            BatchAlgorithm::Nle => one("nle", nv),
            BatchAlgorithm::Gravity => one("gravity", nv),
            BatchAlgorithm::Crba => one("mass_matrix", m),
            BatchAlgorithm::Aba => one("qdd", nv),
            BatchAlgorithm::RneaDerivatives => ([("dtau_dq", m), ("dtau_dqd", m), ("", 0)], 2),
            BatchAlgorithm::RneaVjp => ([("vjp_dq", nv), ("vjp_dqd", nv), ("vjp_dqdd", nv)], 3),
            BatchAlgorithm::AbaDerivatives => ([("dqdd_dq", m), ("dqdd_dqd", m), ("minv", m)], 3),
            BatchAlgorithm::Minv => one("minv", m),
            BatchAlgorithm::FramePlacement { .. } => one("placement", 16),
            BatchAlgorithm::FrameJacobian { .. } => one("jacobian", 6 * nv),
        }
    }

    /// The `Data` this algorithm needs (see the module documentation).
    fn workspace(&self, mimic: bool) -> Workspace {
        match self {
            BatchAlgorithm::RneaDerivatives
            | BatchAlgorithm::AbaDerivatives
            | BatchAlgorithm::Minv => Workspace::Full,
            BatchAlgorithm::Crba => Workspace::Dense,
            BatchAlgorithm::Aba if mimic => Workspace::Dense,
            _ => Workspace::Kinematic,
        }
    }

    /// The frame and convention of the frame algorithms (`(0, World)` for the others).
    fn frame(&self) -> (usize, JacobianConvention) {
        match *self {
            BatchAlgorithm::FramePlacement { frame } => (frame, JacobianConvention::World),
            BatchAlgorithm::FrameJacobian { frame, convention } => (frame, convention),
            _ => (0, JacobianConvention::World),
        }
    }

    /// Whether the computation itself can fail (a singular articulated inertia).
    fn fallible(&self) -> bool {
        matches!(
            self,
            BatchAlgorithm::Aba | BatchAlgorithm::AbaDerivatives | BatchAlgorithm::Minv
        )
    }
}

/// Which `Data` constructor a worker uses.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Workspace {
    Kinematic,
    Dense,
    Full,
}

impl Workspace {
    fn make<S: Real>(self, model: &Model<S>) -> Data<S> {
        match self {
            Workspace::Kinematic => Data::kinematic(model),
            Workspace::Dense => Data::dynamics(model),
            Workspace::Full => Data::new(model),
        }
    }
}

/// Why a batch failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BatchError {
    /// An array has the wrong length (or there are too few or too many arrays).
    #[error("{field}: expected {expected} numbers ({rows} states × {width}), got {got}")]
    Shape {
        /// The input or output array.
        field: &'static str,
        /// Its length, `rows × width`.
        expected: usize,
        /// States in the batch.
        rows: usize,
        /// Numbers per state.
        width: usize,
        /// The length given.
        got: usize,
    },
    /// Arrays missing or extra for the algorithm.
    #[error("{0}")]
    Arity(String),
    /// A frame index out of range.
    #[error("frame index {0} is out of range")]
    Frame(usize),
    /// The input of state `state` is invalid (non-finite entry, quaternion norm).
    #[error("state {state}: {error}")]
    Input {
        /// The lowest failing state.
        state: usize,
        /// What is wrong with it (names the field and the entry).
        error: InputError,
    },
    /// The computation failed at state `state` (a singular articulated inertia).
    #[error("state {state}: {error}")]
    Dynamics {
        /// The lowest failing state.
        state: usize,
        /// The error of that state on the scalar path.
        error: DynamicsError,
    },
}

impl BatchError {
    /// The state the error names, if it names one.
    pub fn state(&self) -> Option<usize> {
        match self {
            BatchError::Input { state, .. } | BatchError::Dynamics { state, .. } => Some(*state),
            _ => None,
        }
    }
}

/// The instruction set the batch kernels run with, detected once per engine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SimdLevel {
    /// The build's own target features (SSE2 on generic x86-64): 2 lanes.
    Portable,
    /// AVX2 (x86-64): 4 lanes of 256 bits.
    Avx2,
    /// AVX-512F (x86-64): 8 lanes of 512 bits.
    Avx512,
}

impl SimdLevel {
    /// The widest level this CPU runs, lowered to `URDYN_SIMD` when that is set
    /// (`portable`, `avx2`, `avx512`: for comparisons; a level the CPU lacks is not used).
    pub fn detect() -> SimdLevel {
        let best = Self::best();
        match std::env::var("URDYN_SIMD").ok().as_deref() {
            Some("portable") => SimdLevel::Portable,
            Some("avx2") if best != SimdLevel::Portable => SimdLevel::Avx2,
            _ => best,
        }
    }

    fn best() -> SimdLevel {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                return SimdLevel::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return SimdLevel::Avx2;
            }
        }
        SimdLevel::Portable
    }

    /// States per kernel call.
    pub fn lanes(self) -> usize {
        match self {
            SimdLevel::Portable => 2,
            SimdLevel::Avx2 => 4,
            SimdLevel::Avx512 => 8,
        }
    }

    /// `portable`, `avx2`, `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            SimdLevel::Portable => "portable",
            SimdLevel::Avx2 => "avx2",
            SimdLevel::Avx512 => "avx512",
        }
    }
}

/// Blocks of `W` states a worker computes between two commits.
pub const CHUNK_BLOCKS: usize = 16;

/// The model in the lane type of the engine's [`SimdLevel`].
enum LaneModel {
    Portable(Model<Lanes<2>>),
    Avx2(Model<Lanes<4>>),
    Avx512(Model<Lanes<8>>),
}

/// One worker's buffers: the lane `Data`, the scalar `Data` of the fallback, the packed
/// inputs and outputs of one block.
struct Worker<const W: usize> {
    kind: Workspace,
    data: Data<Lanes<W>>,
    scalar: Data,
    inputs: [Vec<Lanes<W>>; 4],
    out: Vec<Lanes<W>>,
    row: Vec<f64>,
    scratch: Vec<f64>,
}

// One per thread and call, long-lived: the size of the largest variant costs nothing.
#[allow(clippy::large_enum_variant)]
enum AnyWorker {
    Portable(Worker<2>),
    Avx2(Worker<4>),
    Avx512(Worker<8>),
}

impl AnyWorker {
    fn kind(&self) -> Workspace {
        match self {
            AnyWorker::Portable(w) => w.kind,
            AnyWorker::Avx2(w) => w.kind,
            AnyWorker::Avx512(w) => w.kind,
        }
    }

    fn scratch(&mut self) -> &mut Vec<f64> {
        match self {
            AnyWorker::Portable(w) => &mut w.scratch,
            AnyWorker::Avx2(w) => &mut w.scratch,
            AnyWorker::Avx512(w) => &mut w.scratch,
        }
    }
}

/// Batch evaluation on one model (see the module documentation): the model in its lane type
/// and a pool of worker buffers, made once and reused by every [`run`](BatchEngine::run).
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// use urdyn_algorithms::batch::{BatchAlgorithm, BatchEngine};
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let engine = BatchEngine::new(&model);
/// let q: Vec<f64> = (0..1000).map(|k| k as f64 * 1e-3).collect(); // 1000 states, nq = 1
/// let mut g = vec![0.0; 1000];
/// engine.run(BatchAlgorithm::Gravity, 1000, &[&q], &mut [&mut g]).unwrap();
/// assert!((g[0] + 2.0 * 9.81).abs() < 1e-12);
/// ```
pub struct BatchEngine {
    model: Model,
    level: SimdLevel,
    lanes: LaneModel,
    pool: Mutex<Vec<AnyWorker>>,
}

impl BatchEngine {
    /// An engine for `model` at the CPU's widest [`SimdLevel`].
    pub fn new(model: &Model) -> BatchEngine {
        Self::with_level(model, SimdLevel::detect())
    }

    /// An engine at `level`, lowered to what the CPU runs.
    pub fn with_level(model: &Model, level: SimdLevel) -> BatchEngine {
        let best = SimdLevel::best();
        let level = match (level, best) {
            (SimdLevel::Avx512, SimdLevel::Avx512) => SimdLevel::Avx512,
            (SimdLevel::Avx512 | SimdLevel::Avx2, SimdLevel::Avx512 | SimdLevel::Avx2) => {
                SimdLevel::Avx2
            }
            _ => SimdLevel::Portable,
        };
        let lanes = match level {
            SimdLevel::Portable => LaneModel::Portable(model.cast()),
            SimdLevel::Avx2 => LaneModel::Avx2(model.cast()),
            SimdLevel::Avx512 => LaneModel::Avx512(model.cast()),
        };
        BatchEngine {
            model: model.clone(),
            level,
            lanes,
            pool: Mutex::new(Vec::new()),
        }
    }

    /// The instruction set the kernels run with.
    pub fn level(&self) -> SimdLevel {
        self.level
    }

    /// States per kernel call (`W`).
    pub fn lanes(&self) -> usize {
        self.level.lanes()
    }

    /// The model (in `f64`).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Runs `algorithm` on `n` states: `inputs` are the arrays [`BatchAlgorithm::inputs`]
    /// names, each row-major `(n × nq)` for `q` and `(n × nv)` for the others; `outputs` the
    /// arrays [`BatchAlgorithm::outputs`] names, each `n × width`. On rayon's current pool.
    /// Nothing is written when an input is invalid; see the module documentation for what
    /// the outputs hold after an error found while computing.
    pub fn run(
        &self,
        algorithm: BatchAlgorithm,
        n: usize,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
    ) -> Result<(), BatchError> {
        self.run_with(algorithm, n, inputs, outputs, &|| false)
    }

    /// [`run`](BatchEngine::run), stopping between chunks once `cancelled()` returns true
    /// (Ctrl-C in the Python binding); returns `Ok` then, with the outputs of the chunks
    /// committed so far written.
    pub fn run_with(
        &self,
        algorithm: BatchAlgorithm,
        n: usize,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
        cancelled: &(dyn Fn() -> bool + Sync),
    ) -> Result<(), BatchError> {
        self.check(algorithm, n, inputs, outputs)?;
        if n == 0 {
            return Ok(());
        }
        let (table, count) = algorithm.output_table(self.model.nv());
        let mut shared: [SharedOut; 3] = std::array::from_fn(|_| SharedOut {
            ptr: std::ptr::null_mut(),
            width: 0,
        });
        for ((s, o), (_, width)) in shared.iter_mut().zip(outputs.iter_mut()).zip(table) {
            *s = SharedOut {
                ptr: o.as_mut_ptr(),
                width,
            };
        }
        let out = &shared[..count];
        let w = self.lanes();
        let chunk = CHUNK_BLOCKS * w;
        let chunks = n.div_ceil(chunk);
        let threads = rayon::current_num_threads().clamp(1, chunks);
        let next = AtomicUsize::new(0);
        let order = Commit::new(algorithm.fallible() && threads > 1);
        let kind = algorithm.workspace(!self.model.mimic().is_identity());
        let job = Job {
            engine: self,
            algorithm,
            n,
            chunk,
            inputs,
            out,
            order: &order,
        };
        let work = |_| {
            let mut worker = self.worker(kind);
            loop {
                let c = next.fetch_add(1, Ordering::Relaxed);
                if c >= chunks || order.skip(c) {
                    break;
                }
                if cancelled() {
                    order.stop();
                    break;
                }
                if !job.chunk(&mut worker, c) {
                    break;
                }
            }
            self.pool
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .push(worker);
        };
        if threads == 1 {
            work(0);
        } else {
            (0..threads).into_par_iter().for_each(work);
        }
        match order.failure() {
            Some((state, error)) => Err(BatchError::Dynamics { state, error }),
            None => Ok(()),
        }
    }

    /// The checks [`run`](BatchEngine::run) makes of its inputs before computing, on their
    /// own: the number of input arrays and their lengths for `n` states, then each state's
    /// inputs in order (the lowest failing state is named; on rayon's current pool for a large
    /// batch). For callers that run one batch in several calls and must refuse bad input
    /// before the first call writes anything.
    pub fn check_inputs(
        &self,
        algorithm: BatchAlgorithm,
        n: usize,
        inputs: &[&[f64]],
    ) -> Result<(), BatchError> {
        self.check_sizes(algorithm, n, inputs, None)?;
        self.check_states(algorithm, n, inputs)
    }

    /// Every check that can be made before computing: the arrays' number and lengths, then
    /// each state's inputs in order (the lowest failing state is named).
    fn check(
        &self,
        algorithm: BatchAlgorithm,
        n: usize,
        inputs: &[&[f64]],
        outputs: &[&mut [f64]],
    ) -> Result<(), BatchError> {
        // No allocation here (the batch path allocates nothing once its buffers exist): every
        // algorithm has at most three outputs, so a fourth slot only marks too many.
        let mut lengths = [0usize; 4];
        for (l, o) in lengths.iter_mut().zip(outputs) {
            *l = o.len();
        }
        self.check_sizes(algorithm, n, inputs, Some(&lengths[..outputs.len().min(4)]))?;
        self.check_states(algorithm, n, inputs)
    }

    /// The number of arrays and their lengths (`output_lengths`: `None` to check the inputs
    /// only), and the frame of a frame algorithm.
    fn check_sizes(
        &self,
        algorithm: BatchAlgorithm,
        n: usize,
        inputs: &[&[f64]],
        output_lengths: Option<&[usize]>,
    ) -> Result<(), BatchError> {
        let names = algorithm.inputs();
        let (table, count) = algorithm.output_table(self.model.nv());
        let outs = &table[..count];
        if inputs.len() != names.len() || output_lengths.is_some_and(|o| o.len() != outs.len()) {
            return Err(BatchError::Arity(format!(
                "this algorithm takes {} input arrays ({}) and {} output arrays ({}); got {} and {}",
                names.len(),
                names.join(", "),
                outs.len(),
                outs.iter().map(|o| o.0).collect::<Vec<_>>().join(", "),
                inputs.len(),
                output_lengths.map_or(outs.len(), <[usize]>::len)
            )));
        }
        let (nq, nv) = (self.model.nq(), self.model.nv());
        let shape = |field, width: usize, got: usize| {
            let expected = n.checked_mul(width);
            (expected != Some(got)).then_some(BatchError::Shape {
                field,
                expected: expected.unwrap_or(usize::MAX),
                rows: n,
                width,
                got,
            })
        };
        for (k, (name, x)) in names.iter().zip(inputs).enumerate() {
            if let Some(e) = shape(name, if k == 0 { nq } else { nv }, x.len()) {
                return Err(e);
            }
        }
        for ((name, width), &got) in outs.iter().zip(output_lengths.unwrap_or_default()) {
            if let Some(e) = shape(name, *width, got) {
                return Err(e);
            }
        }
        match algorithm {
            BatchAlgorithm::FramePlacement { frame }
            | BatchAlgorithm::FrameJacobian { frame, .. }
                if frame >= self.model.frames().len() =>
            {
                Err(BatchError::Frame(frame))
            }
            _ => Ok(()),
        }
    }

    /// The lowest failing state: states in order, fields in order within a state (on the
    /// pool's threads for a large batch).
    fn check_states(
        &self,
        algorithm: BatchAlgorithm,
        n: usize,
        inputs: &[&[f64]],
    ) -> Result<(), BatchError> {
        let names = algorithm.inputs();
        let bad = |i: &usize| self.check_state(names, inputs, *i).is_err();
        let first = if n <= 4096 {
            (0..n).find(bad)
        } else {
            (0..n).into_par_iter().with_min_len(1024).find_first(bad)
        };
        match first.map(|state| (state, self.check_state(names, inputs, state))) {
            Some((state, Err(error))) => Err(BatchError::Input { state, error }),
            _ => Ok(()),
        }
    }

    fn check_state(
        &self,
        names: &[&'static str],
        inputs: &[&[f64]],
        i: usize,
    ) -> Result<(), InputError> {
        let (nq, nv) = (self.model.nq(), self.model.nv());
        self.model
            .check_configuration(&inputs[0][i * nq..(i + 1) * nq])?;
        for (name, x) in names.iter().zip(inputs).skip(1) {
            self.model.check_velocity(name, &x[i * nv..(i + 1) * nv])?;
        }
        Ok(())
    }

    /// A worker's buffers from the pool (or new ones).
    fn worker(&self, kind: Workspace) -> AnyWorker {
        let mut pool = self.pool.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(k) = pool.iter().position(|w| w.kind() == kind) {
            return pool.swap_remove(k);
        }
        drop(pool);
        let scalar = kind.make(&self.model);
        match &self.lanes {
            LaneModel::Portable(m) => AnyWorker::Portable(Worker::new(kind, m, scalar)),
            LaneModel::Avx2(m) => AnyWorker::Avx2(Worker::new(kind, m, scalar)),
            LaneModel::Avx512(m) => AnyWorker::Avx512(Worker::new(kind, m, scalar)),
        }
    }
}

impl<const W: usize> Worker<W> {
    fn new(kind: Workspace, model: &Model<Lanes<W>>, scalar: Data) -> Self {
        let (nq, nv) = (model.nq(), model.nv());
        let zero = Lanes::splat(0.0);
        Worker {
            kind,
            data: kind.make(model),
            scalar,
            inputs: [
                vec![zero; nq],
                vec![zero; nv],
                vec![zero; nv],
                vec![zero; nv],
            ],
            out: Vec::new(),
            row: Vec::new(),
            scratch: Vec::new(),
        }
    }
}

/// An output array shared by the workers, each writing only the rows of its own chunks.
struct SharedOut {
    ptr: *mut f64,
    width: usize,
}

// SAFETY: the workers write disjoint rows (each chunk is claimed by one worker), and the
// arrays outlive the parallel section (borrowed mutably by `run_with` for its whole call).
unsafe impl Sync for SharedOut {}

impl SharedOut {
    /// Rows `rows` of this output, for the one worker that owns them.
    ///
    /// SAFETY: the caller owns these rows (its chunk), and they are in bounds (checked by
    /// `BatchEngine::check`: the array holds `n × width` numbers).
    #[allow(clippy::mut_from_ref)]
    unsafe fn rows(&self, rows: std::ops::Range<usize>) -> &mut [f64] {
        unsafe {
            std::slice::from_raw_parts_mut(
                self.ptr.add(rows.start * self.width),
                rows.len() * self.width,
            )
        }
    }
}

/// In-order commits of the chunks of a fallible algorithm (so that nothing at or after a
/// failing state's chunk is written), and the lowest failure.
struct Commit {
    ordered: bool,
    state: Mutex<CommitState>,
    turn: Condvar,
}

struct CommitState {
    /// Chunks `0..next` are committed.
    next: usize,
    /// Cancelled: no more commits, nobody waits.
    stopped: bool,
    /// The lowest failing chunk, its state and error.
    failure: Option<(usize, usize, DynamicsError)>,
}

impl Commit {
    fn new(ordered: bool) -> Commit {
        Commit {
            ordered,
            state: Mutex::new(CommitState {
                next: 0,
                stopped: false,
                failure: None,
            }),
            turn: Condvar::new(),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, CommitState> {
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// Whether chunk `c` should not be computed: a lower chunk failed or the run stopped.
    fn skip(&self, c: usize) -> bool {
        let st = self.lock();
        st.stopped || st.failure.as_ref().is_some_and(|f| f.0 < c)
    }

    /// Stops the run (cancelled): waiting workers return, nothing more is committed.
    fn stop(&self) {
        self.lock().stopped = true;
        self.turn.notify_all();
    }

    fn failure(&self) -> Option<(usize, DynamicsError)> {
        self.lock().failure.take().map(|(_, s, e)| (s, e))
    }

    /// Waits for chunk `c`'s turn (when ordered), then runs `write` unless a lower chunk
    /// failed; records `failure` (the chunk's own) and passes the turn on. False when the
    /// worker should stop.
    fn commit(
        &self,
        c: usize,
        failure: Option<(usize, DynamicsError)>,
        write: impl FnOnce(),
    ) -> bool {
        let mut st = self.lock();
        if self.ordered {
            while st.next != c && !st.stopped && st.failure.as_ref().is_none_or(|f| f.0 > c) {
                st = self.turn.wait(st).unwrap_or_else(|p| p.into_inner());
            }
        }
        let skip = st.stopped || st.failure.as_ref().is_some_and(|f| f.0 < c);
        if !skip {
            write();
            if let Some((s, e)) = failure {
                st.failure = Some((c, s, e));
            }
        }
        st.next = st.next.max(c + 1);
        let go_on = !skip && st.failure.is_none();
        drop(st);
        self.turn.notify_all();
        go_on
    }
}

/// One call's shared view.
struct Job<'a> {
    engine: &'a BatchEngine,
    algorithm: BatchAlgorithm,
    n: usize,
    chunk: usize,
    inputs: &'a [&'a [f64]],
    out: &'a [SharedOut],
    order: &'a Commit,
}

impl Job<'_> {
    /// Computes chunk `c` and commits it; false when the worker should stop.
    fn chunk(&self, worker: &mut AnyWorker, c: usize) -> bool {
        let rows = c * self.chunk..((c + 1) * self.chunk).min(self.n);
        if !self.algorithm.fallible() {
            // Nothing can fail once the inputs are checked: write the outputs in place.
            // SAFETY: this worker claimed chunk c, so it alone writes these rows.
            let mut outs: [&mut [f64]; 3] = std::array::from_fn(|k| match self.out.get(k) {
                Some(o) => unsafe { o.rows(rows.clone()) },
                None => &mut [][..],
            });
            let _ = self.compute(worker, rows.clone(), &mut outs);
            return true;
        }
        // Fallible: compute into the worker's scratch, commit in order.
        let mut scratch = std::mem::take(worker.scratch());
        let total: usize = self.out.iter().map(|o| o.width).sum();
        scratch.resize(total * rows.len(), 0.0);
        let failure = {
            let mut rest = scratch.as_mut_slice();
            let mut outs: [&mut [f64]; 3] = Default::default();
            for (k, o) in self.out.iter().enumerate() {
                let (a, b) = rest.split_at_mut(o.width * rows.len());
                outs[k] = a;
                rest = b;
            }
            self.compute(worker, rows.clone(), &mut outs).err()
        };
        let done = failure.as_ref().map_or(rows.len(), |f| f.0 - rows.start);
        let go_on = self.order.commit(c, failure, || {
            let mut off = 0;
            for o in self.out {
                // SAFETY: this worker claimed chunk c, so it alone writes these rows.
                let dst = unsafe { o.rows(rows.start..rows.start + done) };
                dst.copy_from_slice(&scratch[off..off + done * o.width]);
                off += o.width * rows.len();
            }
        });
        *worker.scratch() = scratch;
        go_on
    }

    /// Computes `rows` into `outs` (each `rows.len() × width`); `Err((state, error))` at the
    /// first failing state (the rows before it are written).
    fn compute(
        &self,
        worker: &mut AnyWorker,
        rows: std::ops::Range<usize>,
        outs: &mut [&mut [f64]; 3],
    ) -> Result<(), (usize, DynamicsError)> {
        // One function per algorithm and instruction set (the algorithm a constant in each),
        // so that each is compiled and register-allocated on its own.
        macro_rules! per_algorithm {
            ($f:ident, $g:ident, $w:expr, $m:expr) => {
                match self.algorithm {
                    BatchAlgorithm::Rnea => self.$f::<RNEA>($w, $m, rows, outs),
                    BatchAlgorithm::Nle => self.$f::<NLE>($w, $m, rows, outs),
                    BatchAlgorithm::Gravity => self.$f::<GRAVITY>($w, $m, rows, outs),
                    BatchAlgorithm::Crba => self.$f::<CRBA>($w, $m, rows, outs),
                    BatchAlgorithm::Aba => self.$f::<ABA>($w, $m, rows, outs),
                    BatchAlgorithm::Minv => self.$f::<MINV>($w, $m, rows, outs),
                    BatchAlgorithm::FramePlacement { .. } => {
                        self.$f::<FRAME_PLACEMENT>($w, $m, rows, outs)
                    }
                    BatchAlgorithm::FrameJacobian { .. } => {
                        self.$f::<FRAME_JACOBIAN>($w, $m, rows, outs)
                    }
                    BatchAlgorithm::RneaDerivatives => {
                        self.$g::<RNEA_DERIVATIVES>($w, $m, rows, outs)
                    }
                    BatchAlgorithm::AbaDerivatives => {
                        self.$g::<ABA_DERIVATIVES>($w, $m, rows, outs)
                    }
                    BatchAlgorithm::RneaVjp => self.$g::<RNEA_VJP>($w, $m, rows, outs),
                }
            };
        }
        match (worker, &self.engine.lanes) {
            (AnyWorker::Portable(w), LaneModel::Portable(m)) => {
                per_algorithm!(portable_dynamics, portable_derivatives, w, m)
            }
            #[cfg(target_arch = "x86_64")]
            // SAFETY: an Avx2 engine exists only where the CPU has AVX2.
            (AnyWorker::Avx2(w), LaneModel::Avx2(m)) => unsafe {
                per_algorithm!(avx2_dynamics, avx2_derivatives, w, m)
            },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: an Avx512 engine exists only where the CPU has AVX-512F.
            (AnyWorker::Avx512(w), LaneModel::Avx512(m)) => unsafe {
                per_algorithm!(avx512_dynamics, avx512_derivatives, w, m)
            },
            // A worker is made for its engine's lane type (`BatchEngine::worker`).
            _ => Ok(()),
        }
    }

    /// The blocks of `W` states of `rows`: pack, compute in lanes, unpack; a block with a
    /// failing lane goes state by state through the scalar path.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn blocks<const W: usize, const A: u8>(
        &self,
        w: &mut Worker<W>,
        m: &Model<Lanes<W>>,
        rows: std::ops::Range<usize>,
        outs: &mut [&mut [f64]; 3],
    ) -> Result<(), (usize, DynamicsError)> {
        let engine = self.engine;
        let (nq, nv) = (engine.model.nq(), engine.model.nv());
        let widths: [usize; 3] = std::array::from_fn(|k| self.out.get(k).map_or(0, |o| o.width));
        let total: usize = widths.iter().sum();
        w.out.resize(total, Lanes::splat(0.0));
        let nin = self.inputs.len();
        let mut start = rows.start;
        while start < rows.end {
            let count = W.min(rows.end - start);
            for (k, x) in self.inputs.iter().enumerate() {
                let width = if k == 0 { nq } else { nv };
                let dst = &mut w.inputs[k][..width];
                for lane in 0..W {
                    let i = start + lane.min(count - 1);
                    let src = &x[i * width..(i + 1) * width];
                    for (d, s) in dst.iter_mut().zip(src) {
                        d.0[lane] = *s;
                    }
                }
            }
            let [a, b, c, d] = &w.inputs;
            let args = [
                &a[..nq],
                &b[..if nin > 1 { nv } else { 0 }],
                &c[..if nin > 2 { nv } else { 0 }],
                &d[..if nin > 3 { nv } else { 0 }],
            ];
            let ok = compute::<_, A>(self.algorithm, m, &mut w.data, args, &mut w.out).is_ok();
            let local = start - rows.start;
            if ok {
                let mut off = 0;
                for (o, &width) in outs.iter_mut().zip(&widths) {
                    for lane in 0..count {
                        let dst = &mut o[(local + lane) * width..(local + lane + 1) * width];
                        for (d, s) in dst.iter_mut().zip(&w.out[off..off + width]) {
                            *d = s.0[lane];
                        }
                    }
                    off += width;
                }
            } else {
                // Exact errors and the other states' results from the scalar path.
                w.row.resize(total, 0.0);
                for lane in 0..count {
                    let i = start + lane;
                    let q = &self.inputs[0][i * nq..(i + 1) * nq];
                    let v = |k: usize| {
                        if nin > k {
                            &self.inputs[k][i * nv..(i + 1) * nv]
                        } else {
                            &[][..]
                        }
                    };
                    compute_one(
                        self.algorithm,
                        &engine.model,
                        &mut w.scalar,
                        [q, v(1), v(2), v(3)],
                        &mut w.row,
                    )
                    .map_err(|e| (i, e))?;
                    let mut off = 0;
                    for (o, &width) in outs.iter_mut().zip(&widths) {
                        o[(local + lane) * width..(local + lane + 1) * width]
                            .copy_from_slice(&w.row[off..off + width]);
                        off += width;
                    }
                }
            }
            start += count;
        }
        Ok(())
    }
}

/// `mod $name { fn $name::<A> }`: the kernels of one instruction set and group of algorithms
/// (the algorithm a constant `A` in each, so that each is compiled and register-allocated on
/// its own), in a module of its own. rustc splits a crate into codegen units by module, and
/// LLVM optimises the units in parallel: with all 33 kernels in this module they were one
/// unit, which held one thread for most of the crate's release build.
macro_rules! kernels {
    ($name:ident, $w:literal $(, $feature:literal)?) => {
        mod $name {
            use super::*;

            impl Job<'_> {
                $(
                    #[cfg(target_arch = "x86_64")]
                    #[target_feature(enable = $feature)]
                )?
                pub(super) fn $name<const A: u8>(
                    &self,
                    w: &mut Worker<$w>,
                    m: &Model<Lanes<$w>>,
                    rows: std::ops::Range<usize>,
                    outs: &mut [&mut [f64]; 3],
                ) -> Result<(), (usize, DynamicsError)> {
                    self.blocks::<$w, A>(w, m, rows, outs)
                }
            }
        }
    };
}
kernels!(portable_dynamics, 2);
kernels!(portable_derivatives, 2);
#[cfg(target_arch = "x86_64")]
kernels!(avx2_dynamics, 4, "avx2");
#[cfg(target_arch = "x86_64")]
kernels!(avx2_derivatives, 4, "avx2");
#[cfg(target_arch = "x86_64")]
kernels!(avx512_dynamics, 8, "avx512f");
#[cfg(target_arch = "x86_64")]
kernels!(avx512_derivatives, 8, "avx512f");

const RNEA: u8 = 0;
const NLE: u8 = 1;
const GRAVITY: u8 = 2;
const CRBA: u8 = 3;
const ABA: u8 = 4;
const RNEA_DERIVATIVES: u8 = 5;
const ABA_DERIVATIVES: u8 = 6;
const MINV: u8 = 7;
const FRAME_PLACEMENT: u8 = 8;
const FRAME_JACOBIAN: u8 = 9;
const RNEA_VJP: u8 = 10;

/// [`compute`] with the algorithm's constant chosen at run time: the scalar path of
/// [`BatchAlgorithm::evaluate`], and the fallback of every batch kernel for a block with a
/// failing lane. Never inlined: one copy per number type instead of one in each of the 33
/// kernels (11 algorithms × 3 instruction sets), for code that runs once per failing block.
#[inline(never)]
fn compute_one<S: Real>(
    algorithm: BatchAlgorithm,
    model: &Model<S>,
    data: &mut Data<S>,
    x: [&[S]; 4],
    out: &mut [S],
) -> Result<(), DynamicsError> {
    match algorithm {
        BatchAlgorithm::Rnea => compute::<_, RNEA>(algorithm, model, data, x, out),
        BatchAlgorithm::Nle => compute::<_, NLE>(algorithm, model, data, x, out),
        BatchAlgorithm::Gravity => compute::<_, GRAVITY>(algorithm, model, data, x, out),
        BatchAlgorithm::Crba => compute::<_, CRBA>(algorithm, model, data, x, out),
        BatchAlgorithm::Aba => compute::<_, ABA>(algorithm, model, data, x, out),
        BatchAlgorithm::RneaDerivatives => {
            compute::<_, RNEA_DERIVATIVES>(algorithm, model, data, x, out)
        }
        BatchAlgorithm::AbaDerivatives => {
            compute::<_, ABA_DERIVATIVES>(algorithm, model, data, x, out)
        }
        BatchAlgorithm::RneaVjp => compute::<_, RNEA_VJP>(algorithm, model, data, x, out),
        BatchAlgorithm::Minv => compute::<_, MINV>(algorithm, model, data, x, out),
        BatchAlgorithm::FramePlacement { .. } => {
            compute::<_, FRAME_PLACEMENT>(algorithm, model, data, x, out)
        }
        BatchAlgorithm::FrameJacobian { .. } => {
            compute::<_, FRAME_JACOBIAN>(algorithm, model, data, x, out)
        }
    }
}

/// One state (or one block of lanes) of algorithm `A` (`algorithm`'s constant, which also
/// holds the frame of the frame algorithms) into `out` (the outputs one after the other,
/// matrices row by row).
#[cfg_attr(not(debug_assertions), inline(always))]
fn compute<S: Real, const A: u8>(
    algorithm: BatchAlgorithm,
    model: &Model<S>,
    data: &mut Data<S>,
    x: [&[S]; 4],
    out: &mut [S],
) -> Result<(), DynamicsError> {
    let nv = model.nv();
    let [q, qd, third, fourth] = x;
    let rows = |m: &nalgebra::DMatrix<S>, out: &mut [S]| {
        for r in 0..nv {
            for c in 0..nv {
                out[r * nv + c] = m[(r, c)];
            }
        }
    };
    match A {
        RNEA => out[..nv]
            .copy_from_slice(crate::rnea::rnea_inline(model, data, q, qd, third)?.as_slice()),
        NLE => out[..nv]
            .copy_from_slice(crate::rnea::nonlinear_effects_inline(model, data, q, qd)?.as_slice()),
        GRAVITY => out[..nv]
            .copy_from_slice(crate::gravity::gravity_torques_inline(model, data, q)?.as_slice()),
        ABA => {
            out[..nv].copy_from_slice(crate::aba::aba_inline(model, data, q, qd, third)?.as_slice())
        }
        CRBA => rows(crate::crba::mass_matrix_inline(model, data, q)?, out),
        MINV => rows(
            crate::minverse::mass_matrix_inverse_inline(model, data, q)?,
            out,
        ),
        RNEA_DERIVATIVES => {
            let (dq, dv) =
                crate::rnea_derivatives::rnea_derivatives_inline(model, data, q, qd, third)?;
            let (a, b) = out.split_at_mut(nv * nv);
            rows(dq, a);
            rows(dv, b);
        }
        RNEA_VJP => {
            let (dq, dv, da) = crate::rnea_vjp::rnea_vjp_inline(model, data, q, qd, third, fourth)?;
            out[..nv].copy_from_slice(dq.as_slice());
            out[nv..2 * nv].copy_from_slice(dv.as_slice());
            out[2 * nv..3 * nv].copy_from_slice(da.as_slice());
        }
        ABA_DERIVATIVES => {
            let (dq, dv, minv) =
                crate::aba_derivatives::aba_derivatives_inline(model, data, q, qd, third)?;
            let (a, rest) = out.split_at_mut(nv * nv);
            let (b, c) = rest.split_at_mut(nv * nv);
            rows(dq, a);
            rows(dv, b);
            rows(minv, c);
        }
        FRAME_PLACEMENT => {
            let (frame, _) = algorithm.frame();
            crate::kinematics::body_placements_inline(model, data, q)?;
            let x = crate::frame_placement(model, data, frame)?;
            for r in 0..3 {
                for c in 0..3 {
                    out[4 * r + c] = x.rotation[(r, c)];
                }
                out[4 * r + 3] = x.translation[r];
            }
            out[12..15].fill(S::zero());
            out[15] = S::one();
        }
        _ => {
            let (frame, convention) = algorithm.frame();
            let j = crate::jacobian::frame_jacobian_inline(model, data, q, frame, convention)?;
            for r in 0..6 {
                for c in 0..nv {
                    out[r * nv + c] = j[(r, c)];
                }
            }
        }
    }
    Ok(())
}
