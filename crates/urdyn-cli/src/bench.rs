//! `urdyn bench`: a speed test in the spirit of MuJoCo's `testspeed`.
//!
//! Each algorithm runs on 64 seeded random states after a warm-up; the time of a batch of calls
//! (cycling through the states) divided by its size gives ns per call; the median and minimum
//! over the batches are reported. Every call includes urdyn's input checks.

use crate::error::CliError;
use crate::load::ModelArgs;
use clap::Args;
use serde_json::json;
use std::hint::black_box;
use std::time::Instant;
use urdyn::{Data, JacobianConvention, Model, Real, SplitMix64};

/// Time every algorithm on random states.
#[derive(Args, Debug)]
#[command(
    after_help = "Keys: fk (world placement of every body), jacobian (world-aligned Jacobian of the last body's\nlink frame, FK of its support path included, the same frame every call), jacobian_alternating (that\nframe and the middle body's in turn: no reuse of the previous call's zero columns), rnea, crba (full\nsymmetric M), gravity, nle, coriolis, aba, rnea_derivatives (dtau/dq and dtau/dqd together),\nrnea_derivatives_full (those, tau and M: what Pinocchio's computeRNEADerivatives outputs),\nrnea_vjp (tau_bar^T dtau/dq, tau_bar^T dtau/dqd and M tau_bar in O(n), tau_bar a random vector),\naba_derivatives (dqdd/dq, dqdd/dqd and Minv), minv, com, jacobian_com, ccrba (A_g and h_g),\nregressor (Y with tau = Y pi), rnea_second_order (d2tau/dq2, d2tau/dqd2, d2tau/dqdqd and dM/dq,\nPinocchio's ComputeRNEASecondOrderDerivatives), rnea_derivatives_ad (dtau/dq and dtau/dqd by dual\nnumbers through RNEA). Models without mass skip com, jacobian_com and ccrba; models whose M is\nsingular skip aba_derivatives and minv; rnea_second_order and rnea_derivatives_ad need nv <= 128,\nrnea_derivatives_ad also --scalar f64 (skipped otherwise unless asked for).\n--json adds \"frames\": the two Jacobian frames.\n--batch N times the batch path instead (N states per call in SIMD lanes, --threads workers, default\nURDYN_THREADS, else all cores), ns per state, with the flops per state (add, sub, mul, div, sqrt,\ncounted once on the first state; sin/cos pairs apart) and GFLOP/s (flops / ns per state); --json then\nadds \"batch\", \"threads\", \"lanes\" and \"simd\", and \"flops\", \"sin_cos\" and \"gflops\" per key.\n\nExamples:\n  urdyn bench robots/planar_3r.urdf\n  urdyn bench robot.urdf --json --floating-base\n  urdyn bench robot.urdf --keys crba,aba\n  urdyn bench robot.urdf --scalar f32\n  urdyn bench robot.urdf --batch 10000 --threads 2 --keys rnea,aba\n  valgrind --tool=callgrind urdyn bench robot.urdf --keys crba --calls 1000"
)]
pub struct BenchArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Machine-readable output: {"robot", "nv", "results": {key: {"median_ns", "min_ns"}}}.
    #[arg(long)]
    pub json: bool,
    /// Number of timed batches (1 to 10000).
    #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(u64).range(1..=10_000))]
    pub batches: u64,
    /// Approximate wall time per batch, ms (more than 0, at most 10000).
    #[arg(long, default_value_t = 10.0)]
    pub batch_ms: f64,
    /// Seed of the random states.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Time only these keys (comma-separated, from the list below); all by default.
    #[arg(long, value_delimiter = ',')]
    pub keys: Vec<String>,
    /// Instead of timing, make exactly this many calls of each selected key (cycling through
    /// the states) and report no times: for instruction counts under
    /// `valgrind --tool=callgrind`, where the difference between `--calls N` and `--calls 0`
    /// divided by N is the count per call (at most 10000000).
    #[arg(long, value_parser = clap::value_parser!(u64).range(0..=10_000_000))]
    pub calls: Option<u64>,
    /// The number type every algorithm computes in: f64, or f32 (the model and the states
    /// cast from f64; the key rnea_derivatives_ad is f64 only).
    #[arg(long, value_enum, default_value_t = Scalar::F64)]
    pub scalar: Scalar,
    /// Time the batch path instead: N random states per call (SIMD lanes and threads), ns per
    /// state, for the keys fk (world placement of the Jacobian frame), jacobian, rnea, crba,
    /// gravity, nle, aba, rnea_derivatives, rnea_vjp, aba_derivatives, minv (1 to 10000000; f64
    /// only).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=10_000_000))]
    pub batch: Option<u64>,
    /// Worker threads of the batch path [default: URDYN_THREADS, else all cores] (1 to 1024).
    #[arg(long, value_name = "T", requires = "batch", value_parser = clap::value_parser!(u64).range(1..=1024))]
    pub threads: Option<u64>,
}

/// The keys `urdyn bench --batch` times, in output order.
pub const BATCH_KEYS: [&str; 11] = [
    "fk",
    "jacobian",
    "rnea",
    "crba",
    "gravity",
    "nle",
    "aba",
    "rnea_derivatives",
    "rnea_vjp",
    "aba_derivatives",
    "minv",
];

/// The number types `urdyn bench --scalar` times.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scalar {
    /// 64-bit floats (every key).
    F64,
    /// 32-bit floats.
    F32,
}

impl Scalar {
    fn name(self) -> &'static str {
        match self {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
        }
    }
}

/// Every key `urdyn bench` knows, in output order.
pub const KEYS: [&str; 21] = [
    "fk",
    "jacobian",
    "jacobian_alternating",
    "rnea",
    "crba",
    "gravity",
    "nle",
    "coriolis",
    "aba",
    "rnea_derivatives",
    "rnea_derivatives_full",
    "rnea_vjp",
    "aba_derivatives",
    "minv",
    "com",
    "jacobian_com",
    "ccrba",
    "regressor",
    "rnea_second_order",
    "constrained_aba",
    "rnea_derivatives_ad",
];

/// The keys `--scalar f32` cannot time (they start from the f64 model).
const F64_ONLY: [&str; 2] = ["rnea_derivatives_ad", "constrained_aba"];

/// How each selected key is measured.
#[derive(Clone, Copy)]
enum Mode {
    /// Median and minimum over `batches` batches of about `ms` milliseconds.
    Timed { batches: usize, ms: f64 },
    /// Exactly `calls` calls, untimed.
    Count { calls: usize },
}

/// How many random states every key cycles through.
const STATES: usize = 64;

struct States<S> {
    q: Vec<Vec<S>>,
    v: Vec<Vec<S>>,
    a: Vec<Vec<S>>,
}

impl States<f64> {
    fn cast<S: Real>(&self) -> States<S> {
        let c = |x: &Vec<Vec<f64>>| -> Vec<Vec<S>> {
            x.iter()
                .map(|v| v.iter().map(|&y| S::from_f64(y)).collect())
                .collect()
        };
        States {
            q: c(&self.q),
            v: c(&self.v),
            a: c(&self.a),
        }
    }
}

fn states(model: &Model, seed: u64) -> States<f64> {
    let mut r = SplitMix64(seed);
    let mut s = States {
        q: vec![],
        v: vec![],
        a: vec![],
    };
    for _ in 0..STATES {
        s.q.push(model.random_configuration(|| r.next_f64()));
        s.v.push((0..model.nv()).map(|_| r.uniform(-1.0, 1.0)).collect());
        s.a.push((0..model.nv()).map(|_| r.uniform(-1.0, 1.0)).collect());
    }
    s
}

/// Median and minimum ns per call of `f(data, state index)`. After every call `data` goes
/// through `black_box`, so the results written there count as used (the C++ harness does the
/// same with a memory clobber).
fn time<S: Real>(
    mode: Mode,
    data: &mut Data<S>,
    mut f: impl FnMut(&mut Data<S>, usize),
) -> (f64, f64) {
    let mut f = |k: usize| {
        f(data, k);
        black_box(&*data);
    };
    let (batches, batch_ms) = match mode {
        Mode::Timed { batches, ms } => (batches, ms),
        Mode::Count { calls } => {
            for k in 0..calls {
                f(k % STATES);
            }
            return (0.0, 0.0);
        }
    };
    // Warm-up and calibration.
    let start = Instant::now();
    let mut calls = 0usize;
    while start.elapsed().as_secs_f64() < 0.02 || calls < STATES {
        f(calls % STATES);
        calls += 1;
    }
    let per_call = start.elapsed().as_secs_f64() / calls as f64;
    let n = ((batch_ms * 1e-3 / per_call) as usize).max(STATES);
    let mut t: Vec<f64> = (0..batches)
        .map(|_| {
            let s = Instant::now();
            for k in 0..n {
                f(k % STATES);
            }
            s.elapsed().as_secs_f64() * 1e9 / n as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], t[0])
}

pub fn run(args: &BenchArgs) -> Result<(), CliError> {
    if let Some(k) = args.keys.iter().find(|k| !KEYS.contains(&k.as_str())) {
        return Err(CliError::new(format!(
            "--keys: unknown key '{k}' (known: {})",
            KEYS.join(", ")
        )));
    }
    if args.scalar != Scalar::F64
        && let Some(k) = args.keys.iter().find(|k| F64_ONLY.contains(&k.as_str()))
    {
        return Err(CliError::new(format!(
            "--keys: '{k}' is timed in f64 only (it differentiates the f64 model); drop --scalar {}",
            args.scalar.name()
        )));
    }
    let model = args.model.load_dynamics()?.model;
    crate::load::dense_data(&model)?;
    if let Some(n) = args.batch {
        return crate::batch::bench(args, &model, n as usize);
    }
    let st = states(&model, args.seed);
    match args.scalar {
        Scalar::F64 => run_in(args, &model, &model, st),
        Scalar::F32 => run_in(args, &model, &model.cast::<f32>(), st.cast()),
    }
}

/// Times every selected key on `model` (the f64 `original` cast to `S`, or itself).
fn run_in<S: Real>(
    args: &BenchArgs,
    original: &Model,
    model: &Model<S>,
    st: States<S>,
) -> Result<(), CliError> {
    let f64_model =
        (std::any::TypeId::of::<S>() == std::any::TypeId::of::<f64>()).then_some(original);
    // Every algorithm, the derivatives included.
    let mut data = urdyn::Data::new(model);
    // `jacobian`: the last body's link frame, every call (urdyn then reuses the zero columns
    // off its support path). `jacobian_alternating`: that frame and the middle body's in
    // turn, so every call clears and fills other columns.
    let frame_body = model.nbodies() - 1;
    let other_body = (model.nbodies() / 2).max(1).min(frame_body);
    let frame = model
        .link_frame_id(&model.body_names()[frame_body])
        .unwrap_or(0);
    let other = model
        .link_frame_id(&model.body_names()[other_body])
        .unwrap_or(0);
    let frame_names = [
        model.frames()[frame].name.clone(),
        model.frames()[other].name.clone(),
    ];
    let tau: Vec<Vec<S>> = (0..64)
        .map(|k| {
            urdyn::rnea(model, &mut data, &st.q[k], &st.v[k], &st.a[k])
                .map(|t| t.as_slice().to_vec())
        })
        .collect::<Result<_, _>>()?;
    if model.nv() > 0 {
        // Every timed state must have a forward dynamics (a singular M at any of them is an
        // error here, not a panic while timing).
        for k in 0..tau.len() {
            urdyn::forward_dynamics(model, &mut data, &st.q[k], &st.v[k], &tau[k]).map_err(
                |e| {
                    CliError::new(format!(
                        "cannot time forward dynamics (random state {k}): {e}"
                    ))
                },
            )?;
        }
    }
    let d = &mut data;
    let m = model;
    if !(args.batch_ms > 0.0 && args.batch_ms <= 10_000.0) {
        return Err(CliError::new(format!(
            "--batch-ms {}: must be more than 0 and at most 10000",
            args.batch_ms
        )));
    }
    let mode = match args.calls {
        Some(calls) => Mode::Count {
            calls: calls as usize,
        },
        None => Mode::Timed {
            batches: args.batches as usize,
            ms: args.batch_ms,
        },
    };
    let wanted = |key: &str| args.keys.is_empty() || args.keys.iter().any(|k| k == key);
    let mut results: Vec<(&str, (f64, f64))> = Vec::new();
    // Times the closure under `key` when that key is selected (a macro, so each timed loop
    // stays monomorphic: no indirect call inside it).
    macro_rules! bench {
        ($key:literal, $f:expr) => {
            if wanted($key) {
                results.push(($key, time(mode, d, $f)));
            }
        };
    }
    bench!("fk", |d, k| {
        black_box(urdyn::body_placements(m, d, &st.q[k])).unwrap()
    });
    bench!("jacobian", |d, k| {
        black_box(
            urdyn::frame_jacobian(m, d, &st.q[k], frame, JacobianConvention::WorldAligned)
                .map(|_| ()),
        )
        .unwrap()
    });
    bench!("jacobian_alternating", |d, k| {
        let f = if k % 2 == 0 { frame } else { other };
        black_box(
            urdyn::frame_jacobian(m, d, &st.q[k], f, JacobianConvention::WorldAligned).map(|_| ()),
        )
        .unwrap()
    });
    bench!("rnea", |d, k| {
        black_box(urdyn::rnea(m, d, &st.q[k], &st.v[k], &st.a[k]).map(|_| ())).unwrap()
    });
    bench!("crba", |d, k| {
        black_box(urdyn::mass_matrix(m, d, &st.q[k]).map(|_| ())).unwrap()
    });
    bench!("gravity", |d, k| {
        black_box(urdyn::gravity_torques(m, d, &st.q[k]).map(|_| ())).unwrap()
    });
    bench!("nle", |d, k| {
        black_box(urdyn::nonlinear_effects(m, d, &st.q[k], &st.v[k]).map(|_| ())).unwrap()
    });
    bench!("coriolis", |d, k| {
        black_box(urdyn::coriolis_matrix(m, d, &st.q[k], &st.v[k]).map(|_| ())).unwrap()
    });
    if model.nv() > 0 {
        bench!("aba", |d, k| {
            black_box(urdyn::forward_dynamics(m, d, &st.q[k], &st.v[k], &tau[k]).map(|_| ()))
                .unwrap()
        });
    }
    bench!("rnea_derivatives", |d, k| {
        black_box(urdyn::rnea_derivatives(m, d, &st.q[k], &st.v[k], &st.a[k]).map(|_| ())).unwrap()
    });
    // What Pinocchio's computeRNEADerivatives outputs: the two derivatives, τ and M = ∂τ/∂q̈.
    bench!("rnea_derivatives_full", |d, k| {
        black_box(urdyn::rnea_derivatives(m, d, &st.q[k], &st.v[k], &st.a[k]).map(|_| ())).unwrap();
        black_box(urdyn::rnea(m, d, &st.q[k], &st.v[k], &st.a[k]).map(|_| ())).unwrap();
        black_box(urdyn::mass_matrix(m, d, &st.q[k]).map(|_| ())).unwrap()
    });
    bench!("rnea_vjp", |d, k| {
        black_box(urdyn::rnea_vjp(m, d, &st.q[k], &st.v[k], &st.a[k], &tau[k]).map(|_| ())).unwrap()
    });
    if model.nv() > 0 && urdyn::mass_matrix_inverse(m, d, &st.q[0]).is_ok() {
        bench!("aba_derivatives", |d, k| {
            black_box(urdyn::aba_derivatives(m, d, &st.q[k], &st.v[k], &tau[k]).map(|_| ()))
                .unwrap()
        });
        bench!("minv", |d, k| {
            black_box(urdyn::mass_matrix_inverse(m, d, &st.q[k]).map(|_| ())).unwrap()
        });
    }
    if urdyn::center_of_mass(m, d, &st.q[0]).is_ok() {
        bench!("com", |d, k| {
            black_box(urdyn::center_of_mass(m, d, &st.q[k]).map(|_| ())).unwrap()
        });
        bench!("jacobian_com", |d, k| {
            black_box(urdyn::jacobian_center_of_mass(m, d, &st.q[k]).map(|_| ())).unwrap()
        });
        bench!("ccrba", |d, k| {
            black_box(urdyn::ccrba(m, d, &st.q[k], &st.v[k]).map(|_| ())).unwrap()
        });
    }
    bench!("regressor", |d, k| {
        black_box(urdyn::joint_torque_regressor(m, d, &st.q[k], &st.v[k], &st.a[k]).map(|_| ()))
            .unwrap()
    });
    // Pinocchio's ComputeRNEASecondOrderDerivatives outputs: the four nv³ tensors.
    let large = m.nv() > urdyn::SECOND_ORDER_NV_LIMIT;
    let asked = |k: &str| args.keys.iter().any(|x| x == k);
    if large && (asked("rnea_second_order") || asked("rnea_derivatives_ad")) {
        return Err(CliError::new(format!(
            "rnea_second_order, rnea_derivatives_ad: nv = {} is above {}",
            m.nv(),
            urdyn::SECOND_ORDER_NV_LIMIT
        )));
    }
    if wanted("rnea_second_order") && !large {
        let mut so = urdyn::RneaSecondOrder::new(m).map_err(|e| CliError::new(e.to_string()))?;
        results.push((
            "rnea_second_order",
            time(mode, d, |_, k| {
                black_box(so.compute(m, &st.q[k], &st.v[k], &st.a[k])).unwrap()
            }),
        ));
    }
    let mut contact_frames: Vec<String> = Vec::new();
    if let Some(m64) = f64_model {
        // The f64 states (S is f64 here).
        let st64 = states(m64, args.seed);
        // Constrained forward dynamics with solo12-style feet: 3-D local point contacts at the
        // link frames of up to four independent leaf bodies (`foot_frames`).
        if wanted("constrained_aba") && m64.nv() > 0 {
            contact_frames = foot_frames(m64, &st64);
            if contact_frames.is_empty() && asked("constrained_aba") {
                return Err(CliError::new(
                    "constrained_aba: no leaf link takes an independent 3-D contact (a planar model's contacts are redundant out of its plane)",
                ));
            }
            let specs: Vec<urdyn::ConstraintSpec> = contact_frames
                .iter()
                .map(|f| urdyn::ConstraintSpec::contact(f, urdyn::ConstraintKind::Point))
                .collect();
            let set = urdyn::ConstraintSet::new(m64, &specs)
                .map_err(|e| CliError::new(format!("constrained_aba: {e}")))?;
            let mut cd = urdyn::ConstrainedDynamics::new(m64, &set);
            let mut d64 = Data::new(m64);
            let tau64: Vec<Vec<f64>> = (0..STATES)
                .map(|k| {
                    urdyn::rnea(m64, &mut d64, &st64.q[k], &st64.v[k], &st64.a[k])
                        .map(|t| t.as_slice().to_vec())
                })
                .collect::<Result<_, _>>()?;
            let settings = urdyn::ProximalSettings::default();
            // A set that is redundant at some state (a 3-D contact on a planar robot) has no
            // exact constrained dynamics: an error when the key is asked for, skipped in `all`.
            let mut solvable = if contact_frames.is_empty() {
                Err(CliError::new("constrained_aba: no contacts"))
            } else {
                Ok(())
            };
            for k in 0..STATES {
                if let Err(e) = cd.forward(
                    m64, &mut d64, &set, &st64.q[k], &st64.v[k], &tau64[k], &settings,
                ) {
                    solvable = Err(CliError::new(format!(
                        "cannot time constrained_aba (random state {k}, contacts {}): {e}",
                        contact_frames.join(", ")
                    )));
                    break;
                }
            }
            if let Err(e) = solvable {
                if asked("constrained_aba") {
                    return Err(e);
                }
                contact_frames.clear();
            } else {
                results.push((
                    "constrained_aba",
                    time(mode, &mut d64, |d, k| {
                        black_box(
                            cd.forward(m64, d, &set, &st64.q[k], &st64.v[k], &tau64[k], &settings),
                        )
                        .unwrap()
                    }),
                ));
            }
        }
        // ∂τ/∂q and ∂τ/∂q̇ (what rnea_derivatives computes) by dual numbers through RNEA,
        // 8 directions per pass.
        if wanted("rnea_derivatives_ad") && !large {
            let mut ad = urdyn::autodiff::ForwardDiff::<8>::new(m64);
            let rnea =
                |m: &Model<urdyn::Dual<f64, 8>>,
                 d: &mut Data<urdyn::Dual<f64, 8>>,
                 q: &[_],
                 v: &[_],
                 a: &[_]| { Ok(urdyn::rnea(m, d, q, v, a)?.as_slice().to_vec()) };
            results.push((
                "rnea_derivatives_ad",
                time(mode, d, |_, k| {
                    let (q, v, a) = (&st64.q[k], &st64.v[k], &st64.a[k]);
                    black_box(ad.jacobian(urdyn::autodiff::Wrt::Q, q, v, a, rnea)).unwrap();
                    black_box(ad.jacobian(urdyn::autodiff::Wrt::V, q, v, a, rnea)).unwrap();
                }),
            ));
        }
    }
    if let Mode::Count { calls } = mode {
        let keys: Vec<&str> = results.iter().map(|(k, _)| *k).collect();
        if args.json {
            outln!(
                "{}",
                serde_json::to_string_pretty(&json!({"robot": model.name(), "nq": model.nq(),
                    "nv": model.nv(), "scalar": args.scalar.name(), "calls": calls, "keys": keys}))?
            );
        } else {
            outln!(
                "urdyn bench '{}': {} untimed calls each of {}",
                urdyn_urdf::one_line(model.name()),
                calls,
                keys.join(", ")
            );
        }
    } else if args.json {
        let mut r = serde_json::Map::new();
        for (k, (med, min)) in &results {
            r.insert(k.to_string(), json!({"median_ns": med, "min_ns": min}));
        }
        outln!(
            "{}",
            serde_json::to_string_pretty(
                &json!({"robot": model.name(), "nq": model.nq(), "nv": model.nv(),
                    "scalar": args.scalar.name(), "frames": frame_names,
                    "contact_frames": contact_frames, "results": r})
            )?
        );
    } else {
        outln!(
            "urdyn bench '{}' (nq = {}, nv = {}, {}), {} batches of ~{} ms, 64 random states",
            urdyn_urdf::one_line(model.name()),
            model.nq(),
            model.nv(),
            args.scalar.name(),
            args.batches,
            args.batch_ms
        );
        outln!("  {:<20} {:>12} {:>12}", "algorithm", "median ns", "min ns");
        for (k, (med, min)) in &results {
            outln!("  {:<20} {:>12.1} {:>12.1}", k, med, min);
        }
    }
    Ok(())
}

/// The link frames of `constrained_aba`'s contacts: the last link frame of each of up to
/// four leaf bodies, deepest first
/// (ties: the later body first), each kept only if the set stays independent (a regular
/// Delassus matrix) at the first four benchmark states: the feet of a legged robot, the
/// flange or fingers of an arm, never two fingertips whose contacts repeat each other.
fn foot_frames(model: &Model, st: &States<f64>) -> Vec<String> {
    let nb = model.nbodies();
    let mut leaf = vec![true; nb];
    for b in 1..nb {
        leaf[model.parents()[b]] = false;
    }
    let depth = |mut b: usize| {
        let mut d = 0;
        while b != 0 {
            b = model.parents()[b];
            d += 1;
        }
        d
    };
    let mut leaves: Vec<(usize, usize)> = (1..nb)
        .filter(|&b| leaf[b])
        .map(|b| (depth(b), b))
        .collect();
    leaves.sort_by(|a, b| b.cmp(a));
    let mut data = Data::new(model);
    let mut chosen: Vec<String> = Vec::new();
    for (_, b) in leaves {
        if chosen.len() == 4 {
            break;
        }
        // The body's last link frame (a foot link welded below the lower leg, say).
        let Some((_, frame)) = model.link_frames().filter(|(_, f)| f.body == b).last() else {
            continue;
        };
        let name = frame.name.clone();
        let mut trial = chosen.clone();
        trial.push(name);
        let specs: Vec<urdyn::ConstraintSpec> = trial
            .iter()
            .map(|f| urdyn::ConstraintSpec::contact(f, urdyn::ConstraintKind::Point))
            .collect();
        let Ok(set) = urdyn::ConstraintSet::new(model, &specs) else {
            continue;
        };
        let mut cd = urdyn::ConstrainedDynamics::new(model, &set);
        let zero = vec![0.0; model.nv()];
        let settings = urdyn::ProximalSettings::default();
        if (0..4).all(|k| {
            cd.forward(model, &mut data, &set, &st.q[k], &zero, &zero, &settings)
                .is_ok()
        }) {
            chosen = trial;
        }
    }
    chosen
}
