//! Generated code against the generic path: the pruned graphs through the interpreter on many
//! models, and the emitted C (compiled by `cc`) and Rust (compiled by `rustc`) on the shipped
//! robots, random trees (mimic, planar, screw joints, free-flyer), a tip-mass arm with
//! singular states and, when `URDYN_TEST_ROBOTS` names example-robot-data's `robots/`
//! directory (CI), ur5, panda (mimic and independent fingers) and solo12 (fixed and
//! free-flyer), in C: every output within 1e-12 of the generic path's, relative to the
//! largest entry of that output (absolute below 1: a derivative that is zero up to rounding
//! has no relative accuracy), and the same errors (non-finite input, quaternion, singular
//! pivot).

mod common;

use common::{Rng, random_tree};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use urdyn::batch::BatchAlgorithm;
use urdyn::codegen::{self, Algorithm, Options, Program, Provenance, Shape};
use urdyn::{BuildOptions, DynamicsError, InputError, JacobianConvention, Model};

const RTOL: f64 = 1e-12;

/// The generic path's outputs of `f` at `x = [q, qd, qdd, tau]` (`Err` when it fails).
fn generic(
    model: &Model,
    program: &Program,
    f: &codegen::Function,
    x: &[Vec<f64>; 4],
) -> Result<Vec<f64>, DynamicsError> {
    let args: Vec<&[f64]> = f
        .inputs
        .iter()
        .map(|&(name, _)| &x[slot(name)][..])
        .collect();
    let args = [
        args[0],
        args.get(1).copied().unwrap_or(&[]),
        args.get(2).copied().unwrap_or(&[]),
        &[],
    ];
    let frames: Vec<usize> = program
        .frames
        .iter()
        .map(|n| model.frames().iter().position(|fr| &fr.name == n).unwrap())
        .collect();
    let parts: Vec<BatchAlgorithm> = match f.algorithm {
        Algorithm::Rnea => vec![BatchAlgorithm::Rnea],
        Algorithm::Nle => vec![BatchAlgorithm::Nle],
        Algorithm::Gravity => vec![BatchAlgorithm::Gravity],
        Algorithm::Crba => vec![BatchAlgorithm::Crba],
        Algorithm::Aba => vec![BatchAlgorithm::Aba],
        Algorithm::Minv => vec![BatchAlgorithm::Minv],
        Algorithm::RneaDerivatives => vec![BatchAlgorithm::RneaDerivatives],
        Algorithm::AbaDerivatives => vec![BatchAlgorithm::AbaDerivatives],
        Algorithm::Fk => frames
            .iter()
            .map(|&frame| BatchAlgorithm::FramePlacement { frame })
            .collect(),
        Algorithm::Jacobian => frames
            .iter()
            .map(|&frame| BatchAlgorithm::FrameJacobian {
                frame,
                convention: program.convention,
            })
            .collect(),
    };
    let mut all = Vec::new();
    for p in parts {
        let width: usize = p.outputs(model).iter().map(|(_, w)| w).sum();
        let mut out = vec![0.0; width];
        p.evaluate(model, args, &mut out)?;
        all.extend(out);
    }
    Ok(all)
}

fn slot(name: &str) -> usize {
    ["q", "qd", "qdd", "tau"]
        .iter()
        .position(|&n| n == name)
        .unwrap()
}

/// Checks `got` against `want` output by output: within 1e-12 of each output's largest entry
/// (of 1 when that is smaller: an output of rounding noise, ~1e-17, has no relative accuracy).
fn check(what: &str, f: &codegen::Function, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}");
    let mut at = 0;
    for &(name, shape) in &f.outputs {
        let n = shape.len();
        let (g, w) = (&got[at..at + n], &want[at..at + n]);
        let scale = w.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let err = g
            .iter()
            .zip(w)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        assert!(
            err <= RTOL * scale.max(1.0),
            "{what} {}: {name} differs by {err:e} (largest entry {scale:e})",
            f.algorithm.name()
        );
        at += n;
    }
}

/// A random state `[q, qd, qdd, tau]`.
fn state(model: &Model, rng: &mut Rng) -> [Vec<f64>; 4] {
    let q = model.random_configuration(|| rng.next_f64());
    let nv = model.nv();
    [
        q,
        rng.vector(nv, 2.0),
        rng.vector(nv, 2.0),
        rng.vector(nv, 5.0),
    ]
}

fn models_for_the_interpreter() -> Vec<(String, Model)> {
    let mut out = Vec::new();
    for (name, text) in urdyn::robots::ALL {
        for floating_base in [false, true] {
            let opts = BuildOptions {
                floating_base,
                ..Default::default()
            };
            let m = urdyn::model_from_str(text, &opts).unwrap().model;
            out.push((format!("{name} floating={floating_base}"), m));
        }
    }
    let mut rng = Rng(17);
    for k in 0..24 {
        let b = random_tree(&mut rng, 2 + k % 7, true, true);
        let opts = BuildOptions {
            floating_base: k % 3 == 0,
            ..Default::default()
        };
        out.push((format!("random tree {k}"), b.build(&opts).unwrap()));
    }
    out
}

/// Every algorithm, or every algorithm but those of forward dynamics when the model's mass
/// matrix is singular (checked on the generic path: its ABA refuses one of 20 random states).
fn generate_all(name: &str, model: &Model, convention: JacobianConvention) -> Program {
    let options = Options {
        convention,
        ..Default::default()
    };
    match codegen::generate(model, &options) {
        Ok(p) => p,
        Err(codegen::CodegenError::Singular(_)) => {
            let mut rng = Rng(1);
            let mut data = urdyn::Data::new(model);
            let singular = (0..20).any(|_| {
                let x = state(model, &mut rng);
                matches!(
                    urdyn::aba(model, &mut data, &x[0], &x[1], &x[3]),
                    Err(DynamicsError::Singular { .. })
                )
            });
            assert!(
                singular,
                "{name}: refused as singular, but the generic ABA takes 20 random states"
            );
            let algorithms = Algorithm::ALL
                .into_iter()
                .filter(|a| {
                    !matches!(
                        a,
                        Algorithm::Aba | Algorithm::Minv | Algorithm::AbaDerivatives
                    )
                })
                .collect();
            codegen::generate(
                model,
                &Options {
                    algorithms,
                    ..options
                },
            )
            .unwrap_or_else(|e| panic!("{name}: {e}"))
        }
        Err(e) => panic!("{name}: {e}"),
    }
}

#[test]
fn pruned_graphs_compute_what_the_generic_path_computes() {
    let mut values = Vec::new();
    for (name, model) in models_for_the_interpreter() {
        for convention in [JacobianConvention::Local, JacobianConvention::World] {
            let program = generate_all(&name, &model, convention);
            let mut rng = Rng(5);
            for _ in 0..20 {
                let x = state(&model, &mut rng);
                for f in &program.functions {
                    let input: Vec<f64> = f
                        .inputs
                        .iter()
                        .flat_map(|&(n, _)| x[slot(n)].clone())
                        .collect();
                    let got = f
                        .graph
                        .evaluate(&input, &mut values)
                        .expect("no pivot fails");
                    let want = generic(&model, &program, f, &x).unwrap();
                    check(&name, f, &got, &want);
                }
            }
        }
    }
}

/// The generated functions and a `main` reading states (`[q, qd, qdd, tau]` as little-endian
/// `f64`s) from stdin and writing, per function, its status and outputs.
fn c_harness(program: &Program, prefix: &str) -> String {
    let (nq, nv) = (program.nq, program.nv);
    let mut s = format!("#include \"{prefix}.h\"\n#include <stdio.h>\n#include <stdlib.h>\n");
    s.push_str("int main(void)\n{\n");
    let width = nq + 3 * nv;
    s += &format!("    static double x[{}];\n", width.max(1));
    let outs: usize = program
        .functions
        .iter()
        .flat_map(|f| f.outputs.iter().map(|(_, s)| s.len()))
        .sum();
    s += &format!("    static double out[{}];\n", outs.max(1));
    s += &format!("    while (fread(x, sizeof(double), {width}, stdin) == {width}) {{\n");
    let offsets = [0, nq, nq + nv, nq + 2 * nv];
    let mut at = 0;
    for f in &program.functions {
        let mut args: Vec<String> = f
            .inputs
            .iter()
            .map(|(n, _)| format!("x + {}", offsets[slot(n)]))
            .collect();
        for (_, shape) in &f.outputs {
            args.push(format!("out + {at}"));
            at += shape.len();
        }
        let first = at - f.outputs.iter().map(|(_, s)| s.len()).sum::<usize>();
        s += &format!(
            "        {{ double status = {prefix}_{}({}); fwrite(&status, sizeof(double), 1, stdout); fwrite(out + {first}, sizeof(double), {}, stdout); }}\n",
            f.algorithm.name(),
            args.join(", "),
            at - first
        );
    }
    s += "    }\n    return 0;\n}\n";
    s
}

fn rust_harness(program: &Program) -> String {
    let (nq, nv) = (program.nq, program.nv);
    let width = nq + 3 * nv;
    let mut s = String::from(
        "#[path = \"lib.rs\"]\n#[allow(dead_code)]\nmod generated;\nuse std::io::{Read, Write};\nfn main() {\n    let mut bytes = Vec::new();\n    std::io::stdin().read_to_end(&mut bytes).unwrap();\n    let all: Vec<f64> = bytes.chunks_exact(8).map(|b| f64::from_le_bytes(b.try_into().unwrap())).collect();\n    let mut w = std::io::BufWriter::new(std::io::stdout());\n",
    );
    s += &format!("    for x in all.chunks_exact({width}) {{\n");
    let offsets = [0, nq, nq + nv, nq + 2 * nv];
    for f in &program.functions {
        s += "        {\n";
        let mut args = Vec::new();
        for &(n, len) in &f.inputs {
            let o = offsets[slot(n)];
            s += &format!(
                "            let {n}: [f64; {len}] = x[{o}..{}].try_into().unwrap();\n",
                o + len
            );
            args.push(format!("&{n}"));
        }
        let mut flat = Vec::new();
        for (k, &(_, shape)) in f.outputs.iter().enumerate() {
            let zero = match shape {
                Shape::Vector(n) => format!("[0.0f64; {n}]"),
                Shape::Matrix(r, c) => format!("[[0.0f64; {c}]; {r}]"),
                Shape::PerFrame(nf, r, c) => format!("[[[0.0f64; {c}]; {r}]; {nf}]"),
            };
            s += &format!("            let mut o{k} = {zero};\n");
            args.push(format!("&mut o{k}"));
            flat.push(match shape {
                Shape::Vector(_) => format!("o{k}.iter()"),
                Shape::Matrix(..) => format!("o{k}.as_flattened().iter()"),
                Shape::PerFrame(..) => format!("o{k}.as_flattened().as_flattened().iter()"),
            });
        }
        s += &format!(
            "            let status = match generated::{}({}) {{ Ok(()) => 0.0, Err(generated::Error::NonFinite {{ .. }}) => 1.0, Err(generated::Error::Quaternion {{ .. }}) => 2.0, Err(generated::Error::Singular) => 3.0 }};\n",
            f.algorithm.name(),
            args.join(", ")
        );
        s += "            w.write_all(&f64::to_le_bytes(status)).unwrap();\n";
        for it in flat {
            s += &format!(
                "            for v in {it} {{ w.write_all(&v.to_le_bytes()).unwrap(); }}\n"
            );
        }
        s += "        }\n";
    }
    s += "    }\n}\n";
    s
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("codegen")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(cmd: &mut Command) {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?}:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Runs `exe` on the states and returns, per state and function, `(status, outputs)`.
fn execute(exe: &Path, program: &Program, states: &[[Vec<f64>; 4]]) -> Vec<Vec<(f64, Vec<f64>)>> {
    let mut child = Command::new(exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = Vec::new();
    for x in states {
        for v in x.iter().flatten() {
            input.extend(v.to_le_bytes());
        }
    }
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(&input).unwrap());
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert!(out.status.success());
    let all: Vec<f64> = out
        .stdout
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect();
    let mut at = 0;
    let mut result = Vec::new();
    for _ in states {
        let mut per = Vec::new();
        for f in &program.functions {
            let n: usize = f.outputs.iter().map(|(_, s)| s.len()).sum();
            per.push((all[at], all[at + 1..at + 1 + n].to_vec()));
            at += 1 + n;
        }
        result.push(per);
    }
    assert_eq!(at, all.len());
    result
}

/// States for the compiled code: random ones, plus one with a NaN in each input and one with a
/// quaternion of norm 2 (free-flyer).
fn test_states(model: &Model, count: usize) -> Vec<[Vec<f64>; 4]> {
    let mut rng = Rng(99);
    let mut states: Vec<[Vec<f64>; 4]> = (0..count).map(|_| state(model, &mut rng)).collect();
    for k in 0..4 {
        let mut x = state(model, &mut rng);
        if let Some(v) = x[k].last_mut() {
            *v = f64::NAN;
        }
        states.push(x);
    }
    if let Some(i) = model.quaternion_indices().next() {
        let mut x = state(model, &mut rng);
        for v in &mut x[0][i..i + 4] {
            *v *= 2.0;
        }
        states.push(x);
    }
    states
}

fn compare(
    name: &str,
    model: &Model,
    program: &Program,
    results: &[Vec<(f64, Vec<f64>)>],
    states: &[[Vec<f64>; 4]],
) {
    for (x, per) in states.iter().zip(results) {
        for (f, (status, got)) in program.functions.iter().zip(per) {
            match generic(model, program, f, x) {
                Ok(want) => {
                    assert_eq!(
                        *status,
                        0.0,
                        "{name} {}: refused a state the generic path takes",
                        f.algorithm.name()
                    );
                    check(name, f, got, &want);
                }
                Err(e) => {
                    let expected = match e {
                        DynamicsError::Input(InputError::NonFinite { .. }) => 1.0,
                        DynamicsError::Input(InputError::Quaternion { .. }) => 2.0,
                        DynamicsError::Singular { .. } => 3.0,
                        ref other => panic!("{name}: unexpected {other}"),
                    };
                    assert_eq!(
                        *status,
                        expected,
                        "{name} {}: the generic path says {e}",
                        f.algorithm.name()
                    );
                }
            }
        }
    }
}

fn compiled_c(name: &str, model: &Model, program: &Program, count: usize) {
    let dir = scratch(&codegen::emit_c::identifier(name));
    let prefix = codegen::emit_c::identifier(model.name());
    let prov = Provenance {
        source: name.to_string(),
        sha256: "0".repeat(64),
        model_options: String::new(),
    };
    let (h, c) = codegen::emit_c(program, &prov, &prefix);
    std::fs::write(dir.join(format!("{prefix}.h")), h).unwrap();
    std::fs::write(dir.join(format!("{prefix}.c")), c).unwrap();
    std::fs::write(dir.join("main.c"), c_harness(program, &prefix)).unwrap();
    let exe = dir.join("harness");
    run(Command::new("cc")
        .args([
            "-std=c99",
            "-O1",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-o",
        ])
        .arg(&exe)
        .arg(dir.join(format!("{prefix}.c")))
        .arg(dir.join("main.c"))
        .arg("-lm"));
    let states = test_states(model, count);
    compare(
        &format!("{name} (C)"),
        model,
        program,
        &execute(&exe, program, &states),
        &states,
    );
}

fn compiled_rust(name: &str, model: &Model, program: &Program, count: usize) {
    compiled_rust_on(name, model, program, &test_states(model, count));
}

fn compiled_rust_on(name: &str, model: &Model, program: &Program, states: &[[Vec<f64>; 4]]) {
    let dir = scratch(&format!("{}_rs", codegen::emit_c::identifier(name)));
    let prov = Provenance {
        source: name.to_string(),
        sha256: "0".repeat(64),
        model_options: String::new(),
    };
    for (path, text) in codegen::emit_rust(program, &prov, model.name()) {
        if path == "src/lib.rs" {
            std::fs::write(dir.join("lib.rs"), text).unwrap();
        }
    }
    std::fs::write(dir.join("main.rs"), rust_harness(program)).unwrap();
    let exe = dir.join("harness");
    run(
        Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
            .args([
                "--edition",
                "2021",
                "-C",
                "opt-level=1",
                // With debug info, as a user's debug build compiles the crate (a `let` per
                // value once overflowed rustc's stack there).
                "-C",
                "debuginfo=2",
                "-D",
                "warnings",
                "-o",
            ])
            .arg(&exe)
            .arg(dir.join("main.rs")),
    );
    compare(
        &format!("{name} (Rust)"),
        model,
        program,
        &execute(&exe, program, states),
        states,
    );
}

/// A planar 2R arm whose only mass is a point at the tip: M(q) is singular exactly where
/// sin q₂ = 0, so the generated ABA and M⁻¹ must refuse those states (their pivot guards).
const TIP_MASS: &str = r#"<robot name="tip_mass">
  <link name="base"/><link name="upper"/>
  <link name="fore"><inertial><origin xyz="0.7 0 0"/><mass value="2"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow" type="continuous"><origin xyz="1 0 0"/><parent link="upper"/><child link="fore"/><axis xyz="0 0 1"/></joint>
</robot>"#;

#[test]
fn generated_pivot_tests_refuse_the_singular_states() {
    let model = urdyn::model_from_str(TIP_MASS, &BuildOptions::default())
        .unwrap()
        .model;
    let options = Options {
        algorithms: vec![
            Algorithm::Aba,
            Algorithm::Minv,
            Algorithm::AbaDerivatives,
            Algorithm::Rnea,
        ],
        ..Default::default()
    };
    let program = codegen::generate(&model, &options).unwrap();
    let mut states = test_states(&model, 50);
    let mut rng = Rng(8);
    for elbow in [0.0, 1e-9, -1e-10, std::f64::consts::PI] {
        let mut x = state(&model, &mut rng);
        x[0][1] = elbow;
        states.push(x);
    }
    let mut data = urdyn::Data::new(&model);
    let singular = states
        .iter()
        .filter(|x| {
            urdyn::aba(&model, &mut data, &x[0], &x[1], &x[3])
                .is_err_and(|e| matches!(e, DynamicsError::Singular { .. }))
        })
        .count();
    assert!(
        singular >= 2,
        "the generic ABA refuses {singular} of the states"
    );
    let dir = scratch("tip_mass_c");
    let (h, c) = codegen::emit_c(
        &program,
        &Provenance {
            source: "tip".into(),
            sha256: "0".repeat(64),
            model_options: String::new(),
        },
        "tip_mass",
    );
    std::fs::write(dir.join("tip_mass.h"), h).unwrap();
    std::fs::write(dir.join("tip_mass.c"), c).unwrap();
    std::fs::write(dir.join("main.c"), c_harness(&program, "tip_mass")).unwrap();
    let exe = dir.join("harness");
    run(Command::new("cc")
        .args(["-std=c99", "-O1", "-o"])
        .arg(&exe)
        .arg(dir.join("tip_mass.c"))
        .arg(dir.join("main.c"))
        .arg("-lm"));
    compare(
        "tip_mass (C)",
        &model,
        &program,
        &execute(&exe, &program, &states),
        &states,
    );
    compiled_rust_on("tip_mass", &model, &program, &states);
}

#[test]
fn emitted_c_and_rust_compute_what_the_generic_path_computes() {
    let mut models = Vec::new();
    for (name, text) in [
        ("branched", urdyn::robots::BRANCHED),
        ("planar_3r", urdyn::robots::PLANAR_3R),
    ] {
        for floating_base in [false, true] {
            let opts = BuildOptions {
                floating_base,
                ..Default::default()
            };
            models.push((
                format!("{name}_ff{}", u8::from(floating_base)),
                urdyn::model_from_str(text, &opts).unwrap().model,
            ));
        }
    }
    let mut rng = Rng(3);
    for k in 0..3 {
        let opts = BuildOptions {
            floating_base: k == 1,
            ..Default::default()
        };
        models.push((
            format!("tree{k}"),
            random_tree(&mut rng, 5, true, true).build(&opts).unwrap(),
        ));
    }
    for (name, model) in &models {
        let program = generate_all(name, model, JacobianConvention::Local);
        compiled_c(name, model, &program, 200);
        compiled_rust(name, model, &program, 200);
    }
}

/// ur5, panda (with its mimic finger and with independent fingers) and solo12 (fixed and
/// free-flyer) from example-robot-data (`URDYN_TEST_ROBOTS` = its `robots/` directory; CI
/// sets it once the Pinocchio venv exists): the emitted C on 1000 random states each.
#[test]
fn example_robot_data_robots_in_c() {
    let Ok(dir) = std::env::var("URDYN_TEST_ROBOTS") else {
        eprintln!("URDYN_TEST_ROBOTS is not set: example-robot-data robots not tested");
        return;
    };
    let dir = Path::new(&dir);
    let cases = [
        (
            "ur5",
            "ur_description/urdf/ur5_robot.urdf",
            false,
            urdyn::MimicMode::Follow,
        ),
        (
            "panda_mimic",
            "panda_description/urdf/panda.urdf",
            false,
            urdyn::MimicMode::Follow,
        ),
        (
            "panda",
            "panda_description/urdf/panda.urdf",
            false,
            urdyn::MimicMode::Independent,
        ),
        (
            "solo12",
            "solo_description/robots/solo12.urdf",
            false,
            urdyn::MimicMode::Follow,
        ),
        (
            "solo12_ff",
            "solo_description/robots/solo12.urdf",
            true,
            urdyn::MimicMode::Follow,
        ),
    ];
    for (name, file, floating_base, mimic) in cases {
        let text =
            std::fs::read_to_string(dir.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let opts = BuildOptions {
            floating_base,
            mimic,
            ..Default::default()
        };
        let model = urdyn::model_from_str(&text, &opts).unwrap().model;
        assert_eq!(
            name == "panda_mimic",
            !model.mimic().is_identity(),
            "{name}"
        );
        let program = generate_all(name, &model, JacobianConvention::WorldAligned);
        assert_eq!(program.functions.len(), Algorithm::ALL.len(), "{name}");
        compiled_c(name, &model, &program, 1000);
    }
}
