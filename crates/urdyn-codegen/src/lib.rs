//! Code generation per robot.
//!
//! [`generate`] traces urdyn's own algorithms (the batch engine's per-state computations,
//! [`BatchAlgorithm::evaluate`]) on a [`Model`] of the tracing scalar ([`trace::Traced`]):
//! every operation of one call becomes a node of an expression graph, with the model's
//! placements, inertias and joint axes as constants. The graph is simplified as it is recorded
//! (constants folded, `· 1`, `· 0`, `+ 0` removed, common subexpressions shared, one `sin` and
//! `cos` per argument: see [`trace`]), pruned to what the outputs need ([`graph`]) and written
//! as straight-line code by [`emit_c()`] (a C99 `.c`/`.h` pair) or [`emit_rust()`] (a crate with
//! no dependencies): no loops, no dispatch, no bounds checks, fixed-size arrays.
//!
//! What a generated function computes is what the generic path computes, operation for
//! operation, except for the exact rewrites of [`trace`] and `sin`/`cos` from the C library
//! (within an ulp of the generic path's). It checks its inputs as the generic path does
//! (finite numbers; quaternions of norm within 1e-3 of 1) and the pivots of the
//! factorisations (ABA, M⁻¹ and the Cholesky factor of mimic models) with the generic path's
//! tolerance, so it refuses the states the generic path refuses.
//!
//! A model whose computation branches on the state (other than those pivot tests) cannot be
//! written as one straight-line program: each function is traced at two random states and
//! refused when the two recordings differ.

mod code;
pub mod emit_c;
pub mod emit_rust;
pub mod graph;
pub mod trace;

pub use emit_c::{emit_c, is_generated};
pub use emit_rust::{emit_rust, emit_rust_module};
use graph::{Counts, Graph};
use trace::{Recording, Traced, input, record};
use urdyn_algorithms::JacobianConvention;
use urdyn_algorithms::batch::BatchAlgorithm;
use urdyn_model::{Model, SplitMix64};

/// The largest function [`generate`] writes by default: operations after simplification
/// (about 40 bytes of C each; `gcc -O2` compiles ~20 000 a second here).
pub const DEFAULT_MAX_OPS: usize = 1_000_000;

/// An algorithm a generated function computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// `τ = RNEA(q, q̇, q̈)`.
    Rnea,
    /// `h(q, q̇) = C(q, q̇) q̇ + g(q)`.
    Nle,
    /// `g(q)`.
    Gravity,
    /// `M(q)` (the whole symmetric matrix).
    Crba,
    /// `q̈ = ABA(q, q̇, τ)`.
    Aba,
    /// `M⁻¹(q)`.
    Minv,
    /// `∂τ/∂q`, `∂τ/∂q̇` (`∂τ/∂q̈ = M`).
    RneaDerivatives,
    /// `∂q̈/∂q`, `∂q̈/∂q̇`, `M⁻¹` (`= ∂q̈/∂τ`).
    AbaDerivatives,
    /// The world placement of each chosen frame (4 × 4 `[R p; 0 1]`).
    Fk,
    /// The geometric Jacobian of each chosen frame (6 × nv, linear rows first).
    Jacobian,
}

impl Algorithm {
    /// Every algorithm, in the order of the `--algorithms` help.
    pub const ALL: [Algorithm; 10] = [
        Algorithm::Rnea,
        Algorithm::Nle,
        Algorithm::Gravity,
        Algorithm::Crba,
        Algorithm::Aba,
        Algorithm::Minv,
        Algorithm::RneaDerivatives,
        Algorithm::AbaDerivatives,
        Algorithm::Fk,
        Algorithm::Jacobian,
    ];

    /// The name used on the command line, in Python and as the function's name.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Rnea => "rnea",
            Algorithm::Nle => "nle",
            Algorithm::Gravity => "gravity",
            Algorithm::Crba => "crba",
            Algorithm::Aba => "aba",
            Algorithm::Minv => "minv",
            Algorithm::RneaDerivatives => "rnea_derivatives",
            Algorithm::AbaDerivatives => "aba_derivatives",
            Algorithm::Fk => "fk",
            Algorithm::Jacobian => "jacobian",
        }
    }

    /// The algorithm called `name` ([`name`](Algorithm::name)).
    pub fn parse(name: &str) -> Result<Algorithm, CodegenError> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.name() == name)
            .ok_or_else(|| CodegenError::UnknownAlgorithm(name.to_string()))
    }
}

/// What to generate.
#[derive(Clone, Debug)]
pub struct Options {
    /// The functions, one per algorithm.
    pub algorithms: Vec<Algorithm>,
    /// The frames of `fk` and `jacobian` (indices of `Model::frames`; every frame when empty).
    pub frames: Vec<usize>,
    /// The convention of `jacobian`.
    pub convention: JacobianConvention,
    /// The largest function written (operations after simplification); a larger one is
    /// refused with its size.
    pub max_ops: usize,
    /// Seed of the two sample states each function is traced at.
    pub seed: u64,
    /// Round the model's rounding noise to exact zeros and ones before tracing
    /// ([`snapped`]): a joint placement's rotation entries within [`SNAP`] of 0 or ±1, and
    /// translation, first-moment and inertia entries within [`SNAP`] of 0 relative to the
    /// largest entry of their vector or matrix. The folding then removes what an URDF's
    /// `rpy="1.5708 0 0"` costs (cos(π/2) = 6e-17 is not 0). Changes the results by
    /// about `SNAP` relative.
    pub snap: bool,
}

/// The threshold of [`Options::snap`].
pub const SNAP: f64 = 1e-14;

/// `model` with its rounding noise rounded away (see [`Options::snap`]).
pub fn snapped(model: &Model) -> Model {
    let mut m = model.clone();
    // A rotation's entries are in [−1, 1]: noise is absolute.
    let round = |x: f64| {
        if x.abs() <= SNAP {
            0.0
        } else if (x.abs() - 1.0).abs() <= SNAP {
            x.signum()
        } else {
            x
        }
    };
    for b in 1..m.joints().len() {
        let x = *m.joints()[b].placement();
        let rotation = x.rotation.map(round);
        let t = x.translation.amax();
        let translation = x
            .translation
            .map(|v| if v.abs() <= SNAP * t { 0.0 } else { v });
        // Snapping keeps the rotation orthonormal to about SNAP, well within the setter's
        // 1e-9; should it ever refuse, the placement is kept as it was.
        let _ = m.set_joint_placement(b, urdyn_spatial::Transform::new(rotation, translation));
    }
    for b in 0..m.inertias().len() {
        let mut i = m.inertias()[b];
        let h = i.first_moment.amax();
        i.first_moment = i
            .first_moment
            .map(|v| if v.abs() <= SNAP * h { 0.0 } else { v });
        let r = i.rotational.amax();
        i.rotational = i
            .rotational
            .map(|v| if v.abs() <= SNAP * r { 0.0 } else { v });
        let _ = m.set_body_inertia(b, i);
    }
    m
}

impl Default for Options {
    fn default() -> Self {
        Options {
            algorithms: Algorithm::ALL.to_vec(),
            frames: Vec::new(),
            convention: JacobianConvention::WorldAligned,
            max_ops: DEFAULT_MAX_OPS,
            seed: 0x5eed,
            snap: true,
        }
    }
}

/// Why generation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CodegenError {
    /// An algorithm name that is not one of [`Algorithm::ALL`].
    #[error(
        "unknown algorithm `{0}` (rnea, nle, gravity, crba, aba, minv, rnea_derivatives, aba_derivatives, fk, jacobian)"
    )]
    UnknownAlgorithm(String),
    /// A frame index out of range.
    #[error("frame index {0} is out of range")]
    Frame(usize),
    /// The function would exceed the size limit.
    #[error(
        "{algorithm}: {estimate} operations {stage} exceed the limit of {limit} (--max-ops): the generated code would take too long to compile; use the generic path (urdyn eval, the batch engine) for this model"
    )]
    TooLarge {
        /// The function.
        algorithm: &'static str,
        /// Its size (or the estimate before tracing).
        estimate: usize,
        /// Where the size was found (`estimated` before tracing, `after simplification`).
        stage: &'static str,
        /// The limit.
        limit: usize,
    },
    /// The computation takes different paths at two states.
    #[error(
        "{0}: the computation branches on the state for this model (two sample states gave different programs), so it has no straight-line form"
    )]
    Branches(&'static str),
    /// Every sample state drawn was singular.
    #[error(
        "{0}: every sample state drawn has a singular pivot (the model's mass matrix is singular)"
    )]
    Singular(&'static str),
    /// The algorithm failed on the sample state for another reason.
    #[error("{algorithm}: {message}")]
    Dynamics {
        /// The function.
        algorithm: &'static str,
        /// The generic path's error.
        message: String,
    },
}

/// The shape of an output array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `n` numbers.
    Vector(usize),
    /// `rows × cols`, row by row.
    Matrix(usize, usize),
    /// One `rows × cols` matrix per chosen frame.
    PerFrame(usize, usize, usize),
}

impl Shape {
    /// Numbers in the array.
    pub fn len(self) -> usize {
        match self {
            Shape::Vector(n) => n,
            Shape::Matrix(r, c) => r * c,
            Shape::PerFrame(f, r, c) => f * r * c,
        }
    }
    /// Whether the array is empty.
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// One generated function.
#[derive(Clone, Debug)]
pub struct Function {
    /// What it computes.
    pub algorithm: Algorithm,
    /// Its inputs, in order: `q` (nq), then `qd`, `qdd` or `tau` (nv each).
    pub inputs: Vec<(&'static str, usize)>,
    /// Its outputs, in order.
    pub outputs: Vec<(&'static str, Shape)>,
    /// The program.
    pub graph: Graph,
    /// Nodes recorded before pruning.
    pub recorded: usize,
    /// Floating-point operations of one call on the generic path (`Counted`), for comparison.
    pub generic_flops: usize,
}

impl Function {
    /// What one call of the generated function computes.
    pub fn counts(&self) -> Counts {
        self.graph.counts()
    }
}

/// Everything generated for one model.
#[derive(Clone, Debug)]
pub struct Program {
    /// The model's name.
    pub robot: String,
    /// Configuration size.
    pub nq: usize,
    /// Velocity size.
    pub nv: usize,
    /// Where each quaternion starts in `q` (`[x, y, z, w]`).
    pub quaternions: Vec<usize>,
    /// Names of the chosen frames (fk, jacobian), in output order.
    pub frames: Vec<String>,
    /// The Jacobian convention.
    pub convention: JacobianConvention,
    /// The functions, in the order asked.
    pub functions: Vec<Function>,
}

/// Where the generated code comes from (written into its header comment / README).
#[derive(Clone, Debug)]
pub struct Provenance {
    /// The URDF's file name (or a description).
    pub source: String,
    /// SHA-256 of the URDF text, hex.
    pub sha256: String,
    /// Options that change the model (`--floating-base`, mimic mode), as given.
    pub model_options: String,
}

impl Provenance {
    /// The provenance of URDF text read from `source`.
    pub fn of_urdf(source: &str, text: &[u8], model_options: &str) -> Provenance {
        use sha2::Digest;
        let digest = sha2::Sha256::digest(text);
        Provenance {
            source: source.to_string(),
            sha256: digest.iter().map(|b| format!("{b:02x}")).collect(),
            model_options: model_options.to_string(),
        }
    }
}

/// The urdyn version that generates (the crates' version).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// Traces, simplifies and prunes every function `options` asks for.
pub fn generate(model: &Model, options: &Options) -> Result<Program, CodegenError> {
    let snapped_model;
    let model = if options.snap {
        snapped_model = snapped(model);
        &snapped_model
    } else {
        model
    };
    let frames: Vec<usize> = if options.frames.is_empty() {
        (0..model.frames().len()).collect()
    } else {
        options.frames.clone()
    };
    if let Some(&f) = frames.iter().find(|&&f| f >= model.frames().len()) {
        return Err(CodegenError::Frame(f));
    }
    let mut functions = Vec::new();
    let mut seen = Vec::new();
    for &algorithm in &options.algorithms {
        if seen.contains(&algorithm) {
            continue;
        }
        seen.push(algorithm);
        functions.push(function(model, algorithm, &frames, options)?);
    }
    Ok(Program {
        robot: model.name().to_string(),
        nq: model.nq(),
        nv: model.nv(),
        quaternions: model.quaternion_indices().collect(),
        frames: frames
            .iter()
            .map(|&f| model.frames()[f].name.clone())
            .collect(),
        convention: options.convention,
        functions,
    })
}

/// The batch computations one function is made of (one per frame for fk and jacobian).
fn parts(
    algorithm: Algorithm,
    frames: &[usize],
    convention: JacobianConvention,
) -> Vec<BatchAlgorithm> {
    let one = |b| vec![b];
    match algorithm {
        Algorithm::Rnea => one(BatchAlgorithm::Rnea),
        Algorithm::Nle => one(BatchAlgorithm::Nle),
        Algorithm::Gravity => one(BatchAlgorithm::Gravity),
        Algorithm::Crba => one(BatchAlgorithm::Crba),
        Algorithm::Aba => one(BatchAlgorithm::Aba),
        Algorithm::Minv => one(BatchAlgorithm::Minv),
        Algorithm::RneaDerivatives => one(BatchAlgorithm::RneaDerivatives),
        Algorithm::AbaDerivatives => one(BatchAlgorithm::AbaDerivatives),
        Algorithm::Fk => frames
            .iter()
            .map(|&frame| BatchAlgorithm::FramePlacement { frame })
            .collect(),
        Algorithm::Jacobian => frames
            .iter()
            .map(|&frame| BatchAlgorithm::FrameJacobian { frame, convention })
            .collect(),
    }
}

fn function(
    model: &Model,
    algorithm: Algorithm,
    frames: &[usize],
    options: &Options,
) -> Result<Function, CodegenError> {
    let name = algorithm.name();
    let parts = parts(algorithm, frames, options.convention);
    let (nq, nv) = (model.nq(), model.nv());
    let inputs: Vec<(&'static str, usize)> = parts[0]
        .inputs()
        .iter()
        .map(|&n| (n, if n == "q" { nq } else { nv }))
        .collect();
    let nf = frames.len();
    let outputs: Vec<(&'static str, Shape)> = match algorithm {
        Algorithm::Fk => vec![("placement", Shape::PerFrame(nf, 4, 4))],
        Algorithm::Jacobian => vec![("jacobian", Shape::PerFrame(nf, 6, nv))],
        _ => parts[0]
            .outputs(model)
            .into_iter()
            .map(|(n, w)| {
                (
                    n,
                    if w == nv {
                        Shape::Vector(nv)
                    } else {
                        Shape::Matrix(nv, nv)
                    },
                )
            })
            .collect(),
    };
    let mut rng = SplitMix64(options.seed ^ (algorithm as u64).wrapping_mul(0x9e37_79b9));
    // The size estimate before tracing: the generic path's operations at a sample state.
    let sample = sample_state(model, &inputs, &mut rng);
    let generic_flops: usize = parts
        .iter()
        .map(|p| {
            let x = [&sample[0][..], &sample[1][..], &sample[2][..], &[][..]];
            p.count_ops(model, x)
                .map(|c| c.flops() as usize)
                .unwrap_or(0)
        })
        .sum();
    let trace_limit = options.max_ops.saturating_mul(4);
    if generic_flops > trace_limit {
        return Err(CodegenError::TooLarge {
            algorithm: name,
            estimate: generic_flops,
            stage: "estimated (the generic path's count)",
            limit: options.max_ops,
        });
    }
    // Two recordings at two regular states; a singular draw is redrawn (a few times).
    let mut recordings: Vec<(Recording, Vec<u32>)> = Vec::new();
    let mut draws = 0;
    let mut sample = Some(sample);
    while recordings.len() < 2 {
        if draws == 8 {
            return Err(CodegenError::Singular(name));
        }
        draws += 1;
        let state = sample
            .take()
            .unwrap_or_else(|| sample_state(model, &inputs, &mut rng));
        let (result, rec) = record(trace_limit, || trace_once(model, &parts, &state));
        if rec.overflow {
            return Err(CodegenError::TooLarge {
                algorithm: name,
                estimate: trace_limit,
                stage: "recorded (before simplification)",
                limit: options.max_ops,
            });
        }
        if rec.guard_failed {
            continue; // a singular sample state: draw another
        }
        match result {
            Ok(out) => recordings.push((rec, out)),
            Err(message) => {
                return Err(CodegenError::Dynamics {
                    algorithm: name,
                    message,
                });
            }
        }
    }
    let (second, _) = recordings.pop().expect("two recordings");
    let (first, out) = recordings.pop().expect("two recordings");
    if first.ops != second.ops {
        return Err(CodegenError::Branches(name));
    }
    let graph = Graph::pruned(&first, &out, inputs.iter().map(|(_, n)| n).sum());
    let size = graph.ops.len();
    if size > options.max_ops {
        return Err(CodegenError::TooLarge {
            algorithm: name,
            estimate: size,
            stage: "after simplification",
            limit: options.max_ops,
        });
    }
    Ok(Function {
        algorithm,
        inputs,
        outputs,
        graph,
        recorded: first.ops.len(),
        generic_flops,
    })
}

/// A random state: `q` within the joint limits, the others in [−1, 1).
fn sample_state(model: &Model, inputs: &[(&str, usize)], rng: &mut SplitMix64) -> [Vec<f64>; 3] {
    let mut x: [Vec<f64>; 3] = Default::default();
    for (k, &(name, n)) in inputs.iter().enumerate() {
        x[k] = if name == "q" {
            model.random_configuration(|| rng.next_f64())
        } else {
            (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect()
        };
    }
    x
}

/// One call of every part on a `Model<Traced>` (made inside the recording): the output nodes.
fn trace_once(
    model: &Model,
    parts: &[BatchAlgorithm],
    state: &[Vec<f64>; 3],
) -> Result<Vec<u32>, String> {
    let traced: Model<Traced> = model.cast();
    let mut next = 0u32;
    let x: Vec<Vec<Traced>> = state
        .iter()
        .map(|v| {
            v.iter()
                .map(|&value| {
                    let t = input(next, value);
                    next += 1;
                    t
                })
                .collect()
        })
        .collect();
    let mut out = Vec::new();
    for part in parts {
        let width: usize = part.outputs(&traced).iter().map(|(_, w)| w).sum();
        let mut o = vec![Traced(0); width];
        part.evaluate(&traced, [&x[0], &x[1], &x[2], &[]], &mut o)
            .map_err(|e| e.to_string())?;
        out.extend(o.iter().map(|t| t.0));
    }
    Ok(out)
}
