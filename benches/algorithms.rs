//! Criterion benchmarks of every algorithm on the shipped robots, and on any URDF named by
//! `URDYN_BENCH_URDF` (a path; add `URDYN_BENCH_FLOATING=1` for a floating base).
//!
//! `cargo bench --bench algorithms` (results in target/criterion). For a ratio against
//! Pinocchio in the same run use `python3 benches/compare_pinocchio.py`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use urdyn::{BuildOptions, Data, JacobianConvention, MimicMode, Model, SplitMix64};

fn robots() -> Vec<(String, Model)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let mut out = Vec::new();
    for f in ["planar_3r.urdf", "branched.urdf"] {
        let m = urdyn::model_from_file(dir.join(f), &BuildOptions::default())
            .unwrap()
            .model;
        out.push((f.trim_end_matches(".urdf").to_string(), m));
    }
    if let Ok(path) = std::env::var("URDYN_BENCH_URDF") {
        let opts = BuildOptions {
            floating_base: std::env::var_os("URDYN_BENCH_FLOATING").is_some(),
            mimic: MimicMode::Independent,
            ..BuildOptions::default()
        };
        let m = urdyn::model_from_file(&path, &opts).unwrap().model;
        out.push((m.name().to_string(), m));
    }
    out
}

fn bench(c: &mut Criterion) {
    for (name, model) in robots() {
        let mut r = SplitMix64(1);
        let q = model.random_configuration(|| r.next_f64());
        let v: Vec<f64> = (0..model.nv()).map(|_| r.uniform(-1.0, 1.0)).collect();
        let a: Vec<f64> = (0..model.nv()).map(|_| r.uniform(-1.0, 1.0)).collect();
        let mut data = Data::new(&model);
        let tau = urdyn::rnea(&model, &mut data, &q, &v, &a)
            .unwrap()
            .as_slice()
            .to_vec();
        let frame = model
            .link_frame_id(&model.body_names()[model.nbodies() - 1])
            .unwrap();
        let mut g = c.benchmark_group(format!("{name} (nv={})", model.nv()));
        g.bench_function(BenchmarkId::from_parameter("fk"), |b| {
            b.iter(|| urdyn::body_placements(&model, &mut data, black_box(&q)).unwrap())
        });
        g.bench_function(BenchmarkId::from_parameter("frame_jacobian"), |b| {
            b.iter(|| {
                urdyn::frame_jacobian(
                    &model,
                    &mut data,
                    black_box(&q),
                    frame,
                    JacobianConvention::WorldAligned,
                )
                .unwrap();
            })
        });
        g.bench_function(BenchmarkId::from_parameter("rnea"), |b| {
            b.iter(|| {
                urdyn::rnea(&model, &mut data, black_box(&q), &v, &a)
                    .map(|_| ())
                    .unwrap()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("crba"), |b| {
            b.iter(|| {
                urdyn::mass_matrix(&model, &mut data, black_box(&q))
                    .map(|_| ())
                    .unwrap()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("gravity"), |b| {
            b.iter(|| {
                urdyn::gravity_torques(&model, &mut data, black_box(&q))
                    .map(|_| ())
                    .unwrap()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("nle"), |b| {
            b.iter(|| {
                urdyn::nonlinear_effects(&model, &mut data, black_box(&q), &v)
                    .map(|_| ())
                    .unwrap()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("coriolis"), |b| {
            b.iter(|| {
                urdyn::coriolis_matrix(&model, &mut data, black_box(&q), &v)
                    .map(|_| ())
                    .unwrap()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("aba"), |b| {
            b.iter(|| {
                urdyn::forward_dynamics(&model, &mut data, black_box(&q), &v, &tau)
                    .map(|_| ())
                    .unwrap()
            })
        });
        g.finish();
    }
}

/// The batch path: M, C, g, h, τ and q̈ of 1000 states through `urdyn::batch::map_states`,
/// on 1 and 2 threads (throughput = 1000 states / time).
fn bench_batch(c: &mut Criterion) {
    let (name, model) = robots().pop().unwrap();
    let mut r = SplitMix64(2);
    let states: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = (0..1000)
        .map(|_| {
            let q = model.random_configuration(|| r.next_f64());
            let v = (0..model.nv()).map(|_| r.uniform(-1.0, 1.0)).collect();
            let t = (0..model.nv()).map(|_| r.uniform(-1.0, 1.0)).collect();
            (q, v, t)
        })
        .collect();
    let mut g = c.benchmark_group(format!("batch of 1000 states, {name}"));
    g.throughput(criterion::Throughput::Elements(states.len() as u64));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        g.bench_function(
            BenchmarkId::new("M,C,g,h,tau,qdd", format!("{threads} threads")),
            |b| {
                b.iter(|| {
                    pool.install(|| {
                        urdyn::batch::map_states(&model, states.len(), |data, i| {
                            let (q, v, t) = &states[i];
                            let m00 = urdyn::mass_matrix(&model, data, q).unwrap()[(0, 0)];
                            let c00 = urdyn::coriolis_matrix(&model, data, q, v).unwrap()[(0, 0)];
                            let g0 = urdyn::gravity_torques(&model, data, q).unwrap()[0];
                            let h0 = urdyn::nonlinear_effects(&model, data, q, v).unwrap()[0];
                            let t0 = urdyn::rnea(&model, data, q, v, t).unwrap()[0];
                            let a0 = urdyn::forward_dynamics(&model, data, q, v, t).unwrap()[0];
                            m00 + c00 + g0 + h0 + t0 + a0
                        })
                    })
                })
            },
        );
    }
    g.finish();
}

criterion_group!(benches, bench, bench_batch);
criterion_main!(benches);
