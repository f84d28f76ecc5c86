//! The batch path (SIMD lanes + threads) against the scalar algorithms, state by state: random
//! trees of every joint kind (floating bases, planar, helical, mimic joints), the shipped
//! robots fixed and floating, every batch algorithm, at the portable level and at the widest
//! the CPU has, with a remainder block, on one thread and on a pool of three; and its errors.

mod common;

use common::{Rng, options, random_tree, shipped_models};
use urdyn::batch::{BatchAlgorithm, BatchEngine, BatchError, SimdLevel};
use urdyn::{Data, DynamicsError, InputError, JacobianConvention, Model};

fn models() -> Vec<Model> {
    let mut rng = Rng(77);
    let mut out = Vec::new();
    for k in 0..18 {
        let n = 2 + k % 7;
        let b = random_tree(&mut rng, n, k % 3 == 0, k % 4 == 1);
        out.push(b.build(&options(k % 4 == 0)).unwrap());
    }
    out.extend(shipped_models());
    out
}

fn algorithms(model: &Model) -> Vec<BatchAlgorithm> {
    let last = model.frames().len() - 1;
    vec![
        BatchAlgorithm::Rnea,
        BatchAlgorithm::Nle,
        BatchAlgorithm::Gravity,
        BatchAlgorithm::Crba,
        BatchAlgorithm::Aba,
        BatchAlgorithm::RneaDerivatives,
        BatchAlgorithm::RneaVjp,
        BatchAlgorithm::AbaDerivatives,
        BatchAlgorithm::Minv,
        BatchAlgorithm::FramePlacement { frame: last },
        BatchAlgorithm::FrameJacobian {
            frame: last,
            convention: JacobianConvention::World,
        },
        BatchAlgorithm::FrameJacobian {
            frame: last / 2,
            convention: JacobianConvention::Local,
        },
        BatchAlgorithm::FrameJacobian {
            frame: last,
            convention: JacobianConvention::WorldAligned,
        },
    ]
}

/// Row-major rows of a matrix.
fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|r| (0..m.ncols()).map(move |c| m[(r, c)]))
        .collect()
}

/// The scalar path's outputs for one state, concatenated as the batch lays them out.
fn scalar(
    alg: BatchAlgorithm,
    model: &Model,
    data: &mut Data,
    x: [&[f64]; 4],
) -> Result<Vec<f64>, DynamicsError> {
    let [q, qd, third, fourth] = x;
    Ok(match alg {
        BatchAlgorithm::Rnea => urdyn::rnea(model, data, q, qd, third)?.as_slice().to_vec(),
        BatchAlgorithm::Nle => urdyn::nonlinear_effects(model, data, q, qd)?
            .as_slice()
            .to_vec(),
        BatchAlgorithm::Gravity => urdyn::gravity_torques(model, data, q)?.as_slice().to_vec(),
        BatchAlgorithm::Aba => urdyn::aba(model, data, q, qd, third)?.as_slice().to_vec(),
        BatchAlgorithm::Crba => rows(urdyn::mass_matrix(model, data, q)?),
        BatchAlgorithm::Minv => rows(urdyn::mass_matrix_inverse(model, data, q)?),
        BatchAlgorithm::RneaDerivatives => {
            let (a, b) = urdyn::rnea_derivatives(model, data, q, qd, third)?;
            [rows(a), rows(b)].concat()
        }
        BatchAlgorithm::RneaVjp => {
            let (a, b, c) = urdyn::rnea_vjp(model, data, q, qd, third, fourth)?;
            [a.as_slice(), b.as_slice(), c.as_slice()].concat()
        }
        BatchAlgorithm::AbaDerivatives => {
            let (a, b, c) = urdyn::aba_derivatives(model, data, q, qd, third)?;
            [rows(a), rows(b), rows(c)].concat()
        }
        BatchAlgorithm::FramePlacement { frame } => {
            urdyn::forward_kinematics(model, data, q)?;
            let x = data.world_x_frame()[frame];
            let mut h = vec![0.0; 16];
            for r in 0..3 {
                for c in 0..3 {
                    h[4 * r + c] = x.rotation[(r, c)];
                }
                h[4 * r + 3] = x.translation[r];
            }
            h[15] = 1.0;
            h
        }
        BatchAlgorithm::FrameJacobian { frame, convention } => {
            let j = urdyn::frame_jacobian(model, data, q, frame, convention)?;
            (0..6)
                .flat_map(|r| (0..j.ncols()).map(move |c| j[(r, c)]))
                .collect()
        }
    })
}

struct Batch {
    n: usize,
    q: Vec<f64>,
    qd: Vec<f64>,
    third: Vec<f64>,
    fourth: Vec<f64>,
}

fn batch(model: &Model, rng: &mut Rng, n: usize) -> Batch {
    let mut b = Batch {
        n,
        q: Vec::new(),
        qd: rng.vector(n * model.nv(), 1.5),
        third: rng.vector(n * model.nv(), 1.5),
        fourth: rng.vector(n * model.nv(), 1.5),
    };
    for _ in 0..n {
        b.q.extend(model.random_configuration(|| rng.next_f64()));
    }
    b
}

fn run(engine: &BatchEngine, alg: BatchAlgorithm, b: &Batch) -> Result<Vec<Vec<f64>>, BatchError> {
    let model = engine.model();
    let inputs: Vec<&[f64]> = [&b.q[..], &b.qd, &b.third, &b.fourth][..alg.inputs().len()].to_vec();
    let mut outs: Vec<Vec<f64>> = alg
        .outputs(model)
        .iter()
        .map(|o| vec![f64::NAN; o.1 * b.n])
        .collect();
    let mut views: Vec<&mut [f64]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
    engine.run(alg, b.n, &inputs, &mut views)?;
    Ok(outs)
}

/// Every output of every state equals the scalar path's within 1e-14 of the output's scale.
/// The ABA derivatives (`−M⁻¹ ∂τ/∂q`), and forward dynamics and M⁻¹ of mimic models, go
/// through dense nv × nv products or factors, which the `f64` path hands to faer (its kernels,
/// with fused multiply-adds where the CPU has them, round differently from the generic loops
/// every other number type runs): 1e-13 there.
fn compare(engine: &BatchEngine, b: &Batch, what: &str) {
    let model = engine.model();
    let mimic = !model.mimic().is_identity();
    let (nq, nv) = (model.nq(), model.nv());
    let mut data = Data::new(model);
    for alg in algorithms(model) {
        let x = |i: usize| {
            [
                &b.q[i * nq..(i + 1) * nq],
                &b.qd[i * nv..(i + 1) * nv],
                &b.third[i * nv..(i + 1) * nv],
                &b.fourth[i * nv..(i + 1) * nv],
            ]
        };
        let failing =
            (0..b.n).find_map(|i| scalar(alg, model, &mut data, x(i)).err().map(|e| (i, e)));
        let got = run(engine, alg, b);
        if let Some((state, error)) = failing {
            // A model the algorithm is undefined for: the batch names the same first state.
            assert_eq!(
                got.unwrap_err(),
                BatchError::Dynamics { state, error },
                "{what} {alg:?}"
            );
            continue;
        }
        let got = got.unwrap_or_else(|e| panic!("{what} {alg:?}: {e}"));
        let widths: Vec<usize> = alg.outputs(model).iter().map(|o| o.1).collect();
        for i in 0..b.n {
            let want = scalar(alg, model, &mut data, x(i)).unwrap();
            let mut off = 0;
            for (o, &w) in got.iter().zip(&widths) {
                let g = &o[i * w..(i + 1) * w];
                let e = &want[off..off + w];
                let scale = 1.0 + e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let err = g
                    .iter()
                    .zip(e)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                let dense = alg == BatchAlgorithm::AbaDerivatives
                    || mimic && matches!(alg, BatchAlgorithm::Aba | BatchAlgorithm::Minv);
                let rtol = if dense { 1e-13 } else { 1e-14 };
                assert!(
                    err <= rtol * scale,
                    "{what} {alg:?} state {i}: error {err:e} (scale {scale:e})\n got {g:?}\nwant {e:?}"
                );
                off += w;
            }
        }
    }
}

#[test]
fn batches_equal_the_scalar_path() {
    let mut rng = Rng(5);
    let levels = [SimdLevel::Portable, SimdLevel::detect()];
    for (k, model) in models().iter().enumerate() {
        for level in levels {
            let engine = BatchEngine::with_level(model, level);
            // Not a multiple of any lane width: the last block is padded.
            let b = batch(model, &mut rng, 2 * 8 * 16 + 3);
            compare(
                &engine,
                &b,
                &format!("model {k} ({}) {}", model.name(), engine.level().name()),
            );
        }
    }
}

#[test]
fn threads_give_the_same_batches() {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    let mut rng = Rng(9);
    for model in shipped_models().iter().take(6) {
        let engine = BatchEngine::new(model);
        let b = batch(model, &mut rng, 1000);
        for alg in [
            BatchAlgorithm::Rnea,
            BatchAlgorithm::Aba,
            BatchAlgorithm::Crba,
        ] {
            let one = run(&engine, alg, &b);
            let three = pool.install(|| run(&engine, alg, &b));
            assert_eq!(one, three, "{alg:?}");
        }
    }
}

/// A non-finite entry: the error names the lowest bad state and the field, nothing is
/// written; wrong shapes and frames are refused before anything.
#[test]
fn bad_input_is_refused_before_anything_is_written() {
    let model = &shipped_models()[0];
    let engine = BatchEngine::new(model);
    let mut rng = Rng(3);
    let mut b = batch(model, &mut rng, 100);
    let nv = model.nv();
    b.qd[70 * nv + 1] = f64::NAN;
    b.third[90 * nv] = f64::INFINITY;
    b.q[95 * model.nq()] = f64::NAN;
    for alg in [BatchAlgorithm::Rnea, BatchAlgorithm::Aba] {
        let inputs: Vec<&[f64]> = vec![&b.q, &b.qd, &b.third];
        let mut out = vec![7.0; 100 * nv];
        let e = engine.run(alg, 100, &inputs, &mut [&mut out]).unwrap_err();
        match &e {
            BatchError::Input {
                state: 70,
                error:
                    InputError::NonFinite {
                        name: "qd",
                        index: 1,
                        ..
                    },
            } => {}
            other => panic!("{other:?}"),
        }
        assert!(e.to_string().starts_with("state 70: "), "{e}");
        assert!(out.iter().all(|&x| x == 7.0), "written after a bad input");
    }
    let inputs: Vec<&[f64]> = vec![&b.q[..10], &b.qd, &b.third];
    let mut out = vec![7.0; 100 * nv];
    let e = engine
        .run(BatchAlgorithm::Rnea, 100, &inputs, &mut [&mut out])
        .unwrap_err();
    assert!(
        matches!(
            e,
            BatchError::Shape {
                field: "q",
                got: 10,
                ..
            }
        ),
        "{e:?}"
    );
    let mut short = vec![7.0; 5];
    let e = engine
        .run(
            BatchAlgorithm::Rnea,
            100,
            &[&b.q, &b.qd, &b.third],
            &mut [&mut short],
        )
        .unwrap_err();
    assert!(matches!(e, BatchError::Shape { field: "tau", .. }), "{e:?}");
    let e = engine
        .run(BatchAlgorithm::Rnea, 100, &[&b.q], &mut [&mut out])
        .unwrap_err();
    assert!(matches!(e, BatchError::Arity(_)), "{e:?}");
    let e = engine
        .run(
            BatchAlgorithm::FramePlacement { frame: 10_000 },
            100,
            &[&b.q],
            &mut [&mut vec![0.0; 1600]],
        )
        .unwrap_err();
    assert!(matches!(e, BatchError::Frame(10_000)), "{e:?}");
    assert!(out.iter().all(|&x| x == 7.0));
}

/// A quaternion of the wrong norm in a floating-base batch is named with its state.
#[test]
fn a_bad_quaternion_names_its_state() {
    let model = &shipped_models()[1];
    assert!(model.nq() > model.nv());
    let engine = BatchEngine::new(model);
    let mut rng = Rng(4);
    let mut b = batch(model, &mut rng, 40);
    b.q[33 * model.nq() + 3] *= 2.0;
    let mut out = vec![0.0; 40 * model.nv()];
    let e = engine
        .run(BatchAlgorithm::Gravity, 40, &[&b.q], &mut [&mut out])
        .unwrap_err();
    assert!(
        matches!(
            e,
            BatchError::Input {
                state: 33,
                error: InputError::Quaternion { .. }
            }
        ),
        "{e:?}"
    );
}

/// A joint that sees no inertia in some states only: `j1` (about z) turns a massless link
/// carrying `j2` (about y) and a point mass at `(0, 0, 1)`; `j1`'s articulated inertia is
/// `m sin² q₂`, singular at `q₂ = 0`. The error names the lowest such state (found on the
/// scalar path); every state before it is written, nothing from it on — on one thread and
/// on three.
#[test]
fn a_singular_state_is_the_lowest_and_stops_the_writes() {
    let urdf = r#"<robot name="s"><link name="a"/><link name="b"/>
      <link name="c"><inertial><mass value="1"/><origin xyz="0 0 1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
      <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
      <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/></joint></robot>"#;
    let model = urdyn::model_from_str(urdf, &Default::default())
        .unwrap()
        .model;
    let n = 5000;
    let mut q = vec![0.5; 2 * n];
    for bad in [3001, 4500] {
        q[2 * bad + 1] = 0.0;
    }
    let engine = BatchEngine::new(&model);
    for threads in [1, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        for alg in [
            BatchAlgorithm::Aba,
            BatchAlgorithm::Minv,
            BatchAlgorithm::AbaDerivatives,
        ] {
            let widths: Vec<usize> = alg.outputs(&model).iter().map(|o| o.1).collect();
            let mut outs: Vec<Vec<f64>> = widths.iter().map(|w| vec![7.0; w * n]).collect();
            let inputs: Vec<&[f64]> = [&q[..], &q[..], &q[..]][..alg.inputs().len()].to_vec();
            let e = pool
                .install(|| {
                    let mut views: Vec<&mut [f64]> =
                        outs.iter_mut().map(|o| o.as_mut_slice()).collect();
                    engine.run(alg, n, &inputs, &mut views)
                })
                .unwrap_err();
            assert!(
                matches!(&e, BatchError::Dynamics { state: 3001, error: DynamicsError::Singular { joint, .. } } if joint == "j1"),
                "{alg:?}, {threads} threads: {e:?}"
            );
            for (o, w) in outs.iter().zip(&widths) {
                assert!(
                    o[..3001 * w].iter().all(|&x| x != 7.0),
                    "{alg:?}: a state before the failure is missing"
                );
                assert!(
                    o[3001 * w..].iter().all(|&x| x == 7.0),
                    "{alg:?}, {threads} threads: written past the failure"
                );
            }
        }
    }
}

/// A chain of `n` identical links, each a revolute joint about an oblique axis.
fn uniform_chain(n: usize) -> Model {
    let mut urdf = String::from("<robot name=\"chain\"><link name=\"l0\"/>");
    for i in 1..=n {
        urdf += &format!(
            "<link name=\"l{i}\"><inertial><origin xyz=\"0.1 0.02 0\"/><mass value=\"1.3\"/>\
             <inertia ixx=\"0.02\" ixy=\"0.001\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.025\"/>\
             </inertial></link><joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/><origin xyz=\"0.3 0 0.05\" rpy=\"0.2 0.1 0\"/>\
             <axis xyz=\"0.6 0 0.8\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/>\
             </joint>",
            i - 1
        );
    }
    urdf += "</robot>";
    urdyn::model_from_str(&urdf, &Default::default())
        .unwrap()
        .model
}

/// The operation counts (the physical view of the benchmarks) are the algorithms' own
/// complexity: on a uniform chain every body adds the same work to RNEA and ABA (second
/// difference over n zero) and CRBA's count is quadratic in n (third difference zero, second
/// not).
#[test]
fn operation_counts_grow_as_the_algorithms_do() {
    let counts = |alg: BatchAlgorithm, n: usize| {
        let model = uniform_chain(n);
        let mut rng = Rng(5 + n as u64);
        let nv = model.nv();
        let (q, qd, x) = (
            rng.vector(nv, 1.0),
            rng.vector(nv, 1.0),
            rng.vector(nv, 1.0),
        );
        let inputs = match alg.inputs().len() {
            1 => [&q[..], &[][..], &[][..], &[][..]],
            2 => [&q[..], &qd[..], &[][..], &[][..]],
            3 => [&q[..], &qd[..], &x[..], &[][..]],
            _ => [&q[..], &qd[..], &x[..], &x[..]],
        };
        let c = alg.count_ops(&model, inputs).unwrap();
        assert_eq!(c.sin_cos, n as u64, "{alg:?}: one sin/cos per joint");
        c.flops() as i64
    };
    for alg in [
        BatchAlgorithm::Rnea,
        BatchAlgorithm::Aba,
        BatchAlgorithm::Gravity,
    ] {
        let f: Vec<i64> = (3..7).map(|n| counts(alg, n)).collect();
        assert!(f[0] > 0);
        assert_eq!(f[2] - 2 * f[1] + f[0], 0, "{alg:?} {f:?}");
        assert_eq!(f[3] - 2 * f[2] + f[1], 0, "{alg:?} {f:?}");
    }
    let f: Vec<i64> = (3..8).map(|n| counts(BatchAlgorithm::Crba, n)).collect();
    let second: Vec<i64> = (0..3).map(|k| f[k + 2] - 2 * f[k + 1] + f[k]).collect();
    assert!(second[0] > 0, "{f:?}");
    assert_eq!(second[1], second[0], "{f:?}");
    assert_eq!(second[2], second[1], "{f:?}");
}
