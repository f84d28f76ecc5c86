//! The batch path from the command line: `urdyn bench --batch N [--threads T]`, and the
//! thread count every batch command shares (`--threads`, else `URDYN_THREADS`, else all
//! cores).

use crate::bench::{BATCH_KEYS, BenchArgs};
use crate::error::CliError;
use serde_json::json;
use std::time::Instant;
use urdyn::batch::{BatchAlgorithm, BatchEngine};
use urdyn::{JacobianConvention, Model, SplitMix64};

/// Most worker threads a batch command accepts.
pub const MAX_THREADS: usize = 1024;

/// The thread count: `flag`, else the environment variable `URDYN_THREADS` (an error when it
/// is set but not a number from 1 to [`MAX_THREADS`]), else `None` (all cores).
pub fn threads(flag: Option<usize>) -> Result<Option<usize>, CliError> {
    if flag.is_some() {
        return Ok(flag);
    }
    match std::env::var("URDYN_THREADS") {
        Err(std::env::VarError::NotPresent) => Ok(None),
        Ok(v) => match v.trim().parse::<usize>() {
            Ok(n) if (1..=MAX_THREADS).contains(&n) => Ok(Some(n)),
            _ => Err(CliError::new(format!(
                "URDYN_THREADS={}: must be a number of threads from 1 to {MAX_THREADS}",
                urdyn_urdf::one_line(&v)
            ))),
        },
        Err(std::env::VarError::NotUnicode(_)) => Err(CliError::new(
            "URDYN_THREADS is not valid text: must be a number of threads from 1 to 1024",
        )),
    }
}

/// A rayon pool of `threads` workers (all cores when `None`).
pub fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(n);
    }
    b.build()
        .map_err(|e| CliError::new(format!("cannot start the worker threads: {e}")))
}

/// `urdyn bench --batch N`: ns per state of the batch path, per key.
pub fn bench(args: &BenchArgs, model: &Model, n: usize) -> Result<(), CliError> {
    if args.scalar != crate::bench::Scalar::F64 {
        return Err(CliError::new(
            "--batch: the batch path computes in f64; drop --scalar",
        ));
    }
    if let Some(k) = args.keys.iter().find(|k| !BATCH_KEYS.contains(&k.as_str())) {
        return Err(CliError::new(format!(
            "--keys: '{k}' has no batch path (batch keys: {})",
            BATCH_KEYS.join(", ")
        )));
    }
    if !(args.batch_ms > 0.0 && args.batch_ms <= 10_000.0) {
        return Err(CliError::new(format!(
            "--batch-ms {}: must be more than 0 and at most 10000",
            args.batch_ms
        )));
    }
    let threads = threads(args.threads.map(|t| t as usize))?;
    let pool = pool(threads)?;
    let engine = BatchEngine::new(model);
    let (nq, nv) = (model.nq(), model.nv());
    // N seeded random states (not a cycle of 64: the batch reads each once per call).
    let mut r = SplitMix64(args.seed);
    let mut q = Vec::with_capacity(n * nq);
    for _ in 0..n {
        q.extend(model.random_configuration(|| r.next_f64()));
    }
    let qd: Vec<f64> = (0..n * nv).map(|_| r.uniform(-1.0, 1.0)).collect();
    let qdd: Vec<f64> = (0..n * nv).map(|_| r.uniform(-1.0, 1.0)).collect();
    let frame_body = model.nbodies() - 1;
    let frame = model
        .link_frame_id(&model.body_names()[frame_body])
        .unwrap_or(0);
    // τ = RNEA(q, q̇, q̈) for the forward-dynamics keys (a state whose M is singular fails
    // them here, before any timing).
    let mut tau = vec![0.0; n * nv];
    pool.install(|| engine.run(BatchAlgorithm::Rnea, n, &[&q, &qd, &qdd], &mut [&mut tau]))
        .map_err(|e| CliError::new(format!("cannot make the batch's torques: {e}")))?;
    let wanted = |key: &str| args.keys.is_empty() || args.keys.iter().any(|k| k == key);
    let mut results: Vec<(&str, (f64, f64), urdyn::spatial::OpCounts)> = Vec::new();
    for key in BATCH_KEYS {
        if !wanted(key) {
            continue;
        }
        let alg = match key {
            "fk" => BatchAlgorithm::FramePlacement { frame },
            "jacobian" => BatchAlgorithm::FrameJacobian {
                frame,
                convention: JacobianConvention::WorldAligned,
            },
            "rnea" => BatchAlgorithm::Rnea,
            "crba" => BatchAlgorithm::Crba,
            "gravity" => BatchAlgorithm::Gravity,
            "nle" => BatchAlgorithm::Nle,
            "aba" => BatchAlgorithm::Aba,
            "rnea_derivatives" => BatchAlgorithm::RneaDerivatives,
            "rnea_vjp" => BatchAlgorithm::RneaVjp,
            "aba_derivatives" => BatchAlgorithm::AbaDerivatives,
            _ => BatchAlgorithm::Minv,
        };
        let third: &[f64] = match alg {
            BatchAlgorithm::Aba | BatchAlgorithm::AbaDerivatives => &tau,
            _ => &qdd,
        };
        // rnea_vjp's cotangent τ̄: the batch's torques.
        let inputs: Vec<&[f64]> = [&q[..], &qd, third, &tau][..alg.inputs().len()].to_vec();
        let mut outs: Vec<Vec<f64>> = alg
            .outputs(model)
            .iter()
            .map(|o| vec![0.0; o.1 * n])
            .collect();
        let mut call = || {
            let mut views: Vec<&mut [f64]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
            pool.install(|| engine.run(alg, n, &inputs, &mut views))
                .map_err(|e| CliError::new(format!("{key}: {e}")))
        };
        let timing = match args.calls {
            Some(calls) => {
                for _ in 0..calls {
                    call()?;
                }
                (0.0, 0.0)
            }
            None => {
                call()?; // warm-up (and the first call's worker buffers)
                let start = Instant::now();
                call()?;
                let per_call = start.elapsed().as_secs_f64();
                let repeats = ((args.batch_ms * 1e-3 / per_call) as usize).max(1);
                let mut t: Vec<f64> = (0..args.batches)
                    .map(|_| {
                        let s = Instant::now();
                        for _ in 0..repeats {
                            call()?;
                        }
                        Ok(s.elapsed().as_secs_f64() * 1e9 / (repeats * n) as f64)
                    })
                    .collect::<Result<_, CliError>>()?;
                t.sort_by(f64::total_cmp);
                (t[t.len() / 2], t[0])
            }
        };
        // The work per state, counted once on state 0 (the physical view: flops per ns).
        let first: [&[f64]; 4] = std::array::from_fn(|k| match inputs.get(k) {
            Some(x) if k == 0 => &x[..nq],
            Some(x) => &x[..nv],
            None => &[][..],
        });
        let ops = alg
            .count_ops(model, first)
            .map_err(|e| CliError::new(format!("{key}: counting its operations: {e}")))?;
        results.push((key, timing, ops));
    }
    let workers = pool.current_num_threads();
    if args.json {
        let mut r = serde_json::Map::new();
        for (k, (med, min), ops) in &results {
            r.insert(
                k.to_string(),
                json!({"median_ns": med, "min_ns": min, "flops": ops.flops(),
                    "sin_cos": ops.sin_cos, "gflops": gflops(ops, *med)}),
            );
        }
        outln!(
            "{}",
            serde_json::to_string_pretty(&json!({"robot": model.name(), "nq": nq, "nv": nv,
                "scalar": "f64", "frames": [model.frames()[frame].name],
                "batch": n, "threads": workers, "lanes": engine.lanes(),
                "simd": engine.level().name(), "results": r}))?
        );
    } else {
        outln!(
            "urdyn bench '{}' --batch {n} (nq = {nq}, nv = {nv}, f64): {} threads, {} lanes ({}), ns per state",
            urdyn_urdf::one_line(model.name()),
            workers,
            engine.lanes(),
            engine.level().name()
        );
        outln!(
            "  {:<20} {:>12} {:>12} {:>10} {:>8} {:>8}",
            "algorithm",
            "median ns",
            "min ns",
            "flops",
            "sin/cos",
            "GFLOP/s"
        );
        for (k, (med, min), ops) in &results {
            outln!(
                "  {:<20} {:>12.1} {:>12.1} {:>10} {:>8} {:>8.2}",
                k,
                med,
                min,
                ops.flops(),
                ops.sin_cos,
                gflops(ops, *med)
            );
        }
    }
    Ok(())
}

/// Flops per nanosecond of one thread's worth of states: `flops / ns per state` (0 when not
/// timed). With T threads the per-state time is the wall time over all threads.
fn gflops(ops: &urdyn::spatial::OpCounts, ns_per_state: f64) -> f64 {
    if ns_per_state > 0.0 {
        ops.flops() as f64 / ns_per_state
    } else {
        0.0
    }
}
