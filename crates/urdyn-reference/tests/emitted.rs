//! The emitted code, compiled and run: C with the system `cc` (C99, `-Wall -Wextra -Werror
//! -pedantic`), Rust with `rustc` (`-D warnings`), Python with `python3` (numpy or not), on
//! every planar fixture and shipped planar arm and on 64 random planar models (trees, planar
//! roots with any axis, prismatic and mimic joints, welded links, any plane and gravity), in
//! numbers and in symbols. At 50 random states per model each language's M, C, g, h, T, V,
//! FK and task Jacobian equal urdyn's recursive algorithms to 1e-12 relative. Mutation tests
//! drop one term of M, and halve one shared Christoffel symbol of C, and expect the check to
//! fail.

mod support;

use nalgebra::{DMatrix, DVector};
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;
use urdyn_algorithms as algo;
use urdyn_model::{BuildOptions, Model, SplitMix64};
use urdyn_reference::{EmitOptions, Language, PlanarSystem, derive, emit, velocity_map};

const STATES: usize = 50;
const TOLERANCE: f64 = 1e-12;

/// One model in one form, with its emitted name (the C prefix and module name).
struct Case {
    label: String,
    id: String,
    model: Model,
    symbolic: bool,
    /// The frame of fk and jacobian.
    frame: String,
    /// Coordinates, their rates, urdyn's velocities, one per state.
    states: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)>,
    /// The closed form, derived once.
    closed: urdyn_reference::ClosedForm,
}

fn fixture_models() -> Vec<(String, Model)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files: Vec<std::path::PathBuf> = std::fs::read_dir(root.join("tests/fixtures/planar"))
        .unwrap()
        .chain(std::fs::read_dir(root.join("robots")).unwrap())
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    files.sort();
    let mut out = Vec::new();
    for f in files {
        let model = urdyn_urdf::model_from_file(&f, &BuildOptions::default())
            .unwrap()
            .model;
        let name = f.file_stem().unwrap().to_string_lossy().into_owned();
        match PlanarSystem::numeric(&model) {
            Ok(_) => out.push((name, model)),
            // The fixtures that are not planar on purpose, and the shipped 3-D robot.
            Err(_) => assert!(
                ["acrobot_tilted", "branched"].contains(&name.as_str()),
                "{name} should be planar"
            ),
        }
    }
    assert!(out.len() >= 12, "{} planar files", out.len());
    // Names that try to end a comment, a docstring or a string literal in every language.
    let text = std::fs::read_to_string(root.join("robots/planar_2r.urdf")).unwrap();
    let hostile = r#"x&#10;*/ &quot;&quot;&quot; \&quot; '' `\n"#;
    let text = ["link1", "link2", "joint1", "joint2", "tool", "planar_2r"]
        .iter()
        .fold(text, |t, n| {
            t.replace(&format!("\"{n}\""), &format!("\"{n}{hostile}\""))
        });
    let model = urdyn_urdf::model_from_str(&text, &BuildOptions::default())
        .unwrap()
        .model;
    assert!(model.name().contains("*/"));
    out.push(("planar_2r with hostile names".into(), model));
    out
}

fn cases() -> Vec<Case> {
    let mut models = fixture_models();
    let mut r = SplitMix64(20261217);
    for k in 0..64 {
        let seed = (r.next_f64() * (1u64 << 53) as f64) as u64;
        // 1–4 links (up to 12 coordinates with planar joints): the size of the equations grows
        // like n⁵, and compiling them is what this test spends its time on.
        let n = 1 + (r.next_f64() * 4.0) as usize;
        let branch = r.next_f64() < 0.6;
        let mimic = r.next_f64() < 0.4;
        // Every third model stands on a planar root (a hopper, a biped).
        let root = k % 3 == 0;
        models.push((
            format!("random {k} (seed {seed}, {n} links, branch {branch}, mimic {mimic}, planar root {root})"),
            support::random_embedded_planar_on(seed, n, branch, mimic, root),
        ));
    }
    let mut cases = Vec::new();
    for (i, (label, model)) in models.into_iter().enumerate() {
        let mut rng = SplitMix64(i as u64 + 1);
        let states: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = (0..STATES)
            .map(|_| {
                let q = model.random_configuration(|| rng.next_f64());
                let v: Vec<f64> = (0..model.nv()).map(|_| rng.uniform(-2.0, 2.0)).collect();
                let (s, _) = velocity_map(&model, &q, &v);
                let qd: Vec<f64> = (&s * DVector::from_column_slice(&v))
                    .iter()
                    .copied()
                    .collect();
                (q, qd, v)
            })
            .collect();
        let frames: Vec<String> = model.link_frames().map(|(_, f)| f.name.clone()).collect();
        // A frame on a moving body for the random models (their last link frame is `tool`).
        let frame = frames.last().unwrap().clone();
        for symbolic in [false, true] {
            let sys = if symbolic {
                PlanarSystem::symbolic(&model)
            } else {
                PlanarSystem::numeric(&model)
            }
            .unwrap();
            cases.push(Case {
                closed: derive(&sys, !symbolic),
                label: format!("{label}{}", if symbolic { " symbolic" } else { "" }),
                id: format!("m{i}_{}", if symbolic { "s" } else { "n" }),
                model: model.clone(),
                symbolic,
                frame: frame.clone(),
                states: states.clone(),
            });
        }
    }
    cases
}

/// The values each language prints per state, in this order.
const QUANTITIES: [&str; 8] = ["M", "C", "g", "h", "T", "V", "FK", "J"];

fn sizes(n: usize) -> [usize; 8] {
    [n * n, n * n, n, n, 1, 1, 3, 3 * n]
}

fn emitted(case: &Case, lang: Language) -> urdyn_reference::Emitted {
    emit(
        &case.closed,
        lang,
        &EmitOptions {
            frame: Some(&case.frame),
            robot: &case.id,
            source: &case.label,
            c_header: None,
        },
    )
    .unwrap()
}

fn run(cmd: &mut Command, what: &str) -> String {
    let t0 = std::time::Instant::now();
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot run {:?}: {e}", cmd.get_program()));
    assert!(
        out.status.success(),
        "{what} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
            .lines()
            .take(40)
            .collect::<Vec<_>>()
            .join("\n")
    );
    eprintln!("{what}: {:.1} s", t0.elapsed().as_secs_f64());
    String::from_utf8(out.stdout).unwrap()
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Per case, the printed numbers.
type Printed = Vec<Vec<f64>>;

fn parse(out: &str, cases: &[Case]) -> Printed {
    let mut lines = out.lines();
    cases
        .iter()
        .map(|c| {
            let line = lines
                .next()
                .unwrap_or_else(|| panic!("no output for {}", c.label));
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|t| {
                    t.parse()
                        .unwrap_or_else(|_| panic!("{}: bad number {t}", c.label))
                })
                .collect();
            let per_state: usize = sizes(c.model.nv()).iter().sum();
            assert_eq!(v.len(), per_state * c.states.len(), "{}", c.label);
            v
        })
        .collect()
}

fn c_program(cases: &[Case], dir: &Path, mutate: &dyn Fn(&str) -> String) -> Printed {
    let mut driver = String::from("#include <stdio.h>\n");
    let mut sources = Vec::new();
    for c in cases {
        let e = emitted(c, Language::C);
        let h = e.header_name.clone().unwrap();
        std::fs::write(dir.join(&h), e.header.as_ref().unwrap()).unwrap();
        let src = dir.join(format!("{}.c", c.id));
        std::fs::write(&src, mutate(&e.main)).unwrap();
        sources.push(src);
        writeln!(driver, "#include \"{h}\"").unwrap();
    }
    driver += "static void put(const double *x, int k) { for (int i = 0; i < k; i++) printf(\"%.17g \", x[i]); }\nint main(void) {\n    double out[4096];\n";
    for c in cases {
        let n = c.model.nv();
        let id = &c.id;
        let qs: Vec<f64> = c.states.iter().flat_map(|s| s.0.clone()).collect();
        let qds: Vec<f64> = c.states.iter().flat_map(|s| s.1.clone()).collect();
        let p = if c.symbolic {
            format!(", &{id}_default_params")
        } else {
            String::new()
        };
        writeln!(
            driver,
            "    {{\n    static const double q[] = {{{}}};\n    static const double qd[] = {{{}}};",
            list(&qs),
            list(&qds)
        )
        .unwrap();
        writeln!(driver, "    for (int s = 0; s < {}; s++) {{\n        const double *x = q + s * {n}, *xd = qd + s * {n};", c.states.len()).unwrap();
        writeln!(
            driver,
            "        {id}_mass_matrix(x{p}, out); put(out, {});",
            n * n
        )
        .unwrap();
        writeln!(
            driver,
            "        {id}_coriolis(x, xd{p}, out); put(out, {});",
            n * n
        )
        .unwrap();
        writeln!(driver, "        {id}_gravity(x{p}, out); put(out, {n});").unwrap();
        writeln!(driver, "        {id}_nle(x, xd{p}, out); put(out, {n});").unwrap();
        writeln!(
            driver,
            "        out[0] = {id}_kinetic_energy(x, xd{p}); put(out, 1);"
        )
        .unwrap();
        writeln!(
            driver,
            "        out[0] = {id}_potential_energy(x{p}); put(out, 1);"
        )
        .unwrap();
        writeln!(driver, "        {id}_fk(x{p}, out); put(out, 3);").unwrap();
        writeln!(
            driver,
            "        {id}_jacobian(x{p}, out); put(out, {});",
            3 * n
        )
        .unwrap();
        driver += "    }\n    printf(\"\\n\");\n    }\n";
    }
    driver += "    return 0;\n}\n";
    let main = dir.join("driver.c");
    std::fs::write(&main, driver).unwrap();
    let exe = dir.join("driver_c");
    run(
        Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
            .args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-O0",
                "-o",
            ])
            .arg(&exe)
            .arg(&main)
            .args(&sources)
            .arg("-lm"),
        "cc",
    );
    parse(&run(&mut Command::new(&exe), "the C program"), cases)
}

fn rust_program(cases: &[Case], dir: &Path, mutate: &dyn Fn(&str) -> String) -> Printed {
    let mut main = String::from("#![deny(warnings)]\n");
    for c in cases {
        let e = emitted(c, Language::Rust);
        std::fs::write(dir.join(format!("{}.rs", c.id)), mutate(&e.main)).unwrap();
        writeln!(main, "mod {};", c.id).unwrap();
    }
    main += "fn put(s: &mut String, x: &[f64]) { for v in x { s.push_str(&format!(\"{v:?} \")); } }\nfn main() {\n    let mut s = String::new();\n";
    for c in cases {
        let n = c.model.nv();
        let id = &c.id;
        let p = if c.symbolic {
            format!(", &{id}::Params::default()")
        } else {
            String::new()
        };
        let qs: Vec<String> = c
            .states
            .iter()
            .map(|s| format!("([{}], [{}])", list(&s.0), list(&s.1)))
            .collect();
        writeln!(
            main,
            "    let states: [([f64; {n}], [f64; {n}]); {}] = [{}];",
            c.states.len(),
            qs.join(", ")
        )
        .unwrap();
        writeln!(main, "    for (x, xd) in &states {{").unwrap();
        writeln!(
            main,
            "        for row in {id}::mass_matrix(x{p}) {{ put(&mut s, &row); }}"
        )
        .unwrap();
        writeln!(
            main,
            "        for row in {id}::coriolis(x, xd{p}) {{ put(&mut s, &row); }}"
        )
        .unwrap();
        writeln!(main, "        put(&mut s, &{id}::gravity(x{p}));").unwrap();
        writeln!(main, "        put(&mut s, &{id}::nle(x, xd{p}));").unwrap();
        writeln!(
            main,
            "        put(&mut s, &[{id}::kinetic_energy(x, xd{p}), {id}::potential_energy(x{p})]);"
        )
        .unwrap();
        writeln!(main, "        put(&mut s, &{id}::fk(x{p}));").unwrap();
        writeln!(
            main,
            "        for row in {id}::jacobian(x{p}) {{ put(&mut s, &row); }}"
        )
        .unwrap();
        main += "    }\n    s.push('\\n');\n";
    }
    main += "    print!(\"{s}\");\n}\n";
    let src = dir.join("main.rs");
    std::fs::write(&src, main).unwrap();
    let exe = dir.join("driver_rust");
    run(
        Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
            .args([
                "--edition",
                "2021",
                "-D",
                "warnings",
                "-C",
                "opt-level=0",
                "-o",
            ])
            .arg(&exe)
            .arg(&src),
        "rustc",
    );
    parse(&run(&mut Command::new(&exe), "the Rust program"), cases)
}

fn python_program(cases: &[Case], dir: &Path, mutate: &dyn Fn(&str) -> String) -> Printed {
    let mut main = String::from(
        "import sys\nsys.path.insert(0, sys.argv[1])\nout = []\n\ndef put(x):\n    try:\n        x = x.tolist()\n    except AttributeError:\n        pass\n    if isinstance(x, list):\n        for v in x:\n            put(v)\n    else:\n        out.append(repr(float(x)))\n\n",
    );
    for c in cases {
        let e = emitted(c, Language::Python);
        std::fs::write(dir.join(format!("{}.py", c.id)), mutate(&e.main)).unwrap();
        let id = &c.id;
        writeln!(main, "import {id}").unwrap();
        let qs: Vec<String> = c
            .states
            .iter()
            .map(|s| format!("([{}], [{}])", list(&s.0), list(&s.1)))
            .collect();
        writeln!(main, "for x, xd in [{}]:", qs.join(", ")).unwrap();
        for call in [
            "mass_matrix(x)",
            "coriolis(x, xd)",
            "gravity(x)",
            "nle(x, xd)",
            "kinetic_energy(x, xd)",
            "potential_energy(x)",
            "fk(x)",
            "jacobian(x)",
        ] {
            writeln!(main, "    put({id}.{call})").unwrap();
        }
        main += "print(\" \".join(out))\nout = []\n";
    }
    let src = dir.join("driver.py");
    std::fs::write(&src, main).unwrap();
    parse(
        &run(Command::new("python3").arg(&src).arg(dir), "python3"),
        cases,
    )
}

/// The Python interpreter for the sympy check: `URDYN_TEST_PYTHON` (CI sets it to the venv
/// that has sympy, and then sympy must be there), else `python3` when it has sympy.
fn sympy_python() -> Option<String> {
    let has_sympy = |py: &str| {
        Command::new(py)
            .args(["-c", "import sympy, numpy"])
            .output()
            .is_ok_and(|o| o.status.success())
    };
    match std::env::var("URDYN_TEST_PYTHON") {
        Ok(py) => {
            assert!(
                has_sympy(&py),
                "URDYN_TEST_PYTHON={py} cannot import sympy and numpy"
            );
            Some(py)
        }
        Err(_) => has_sympy("python3").then(|| "python3".to_string()),
    }
}

fn sympy_program(cases: &[Case], dir: &Path, py: &str) -> Printed {
    let mut main = String::from(
        "import sys\nimport numpy as np\nimport sympy\nsys.path.insert(0, sys.argv[1])\n\n",
    );
    for c in cases {
        let e = emitted(c, Language::Sympy);
        std::fs::write(dir.join(format!("{}.py", c.id)), &e.main).unwrap();
        let id = &c.id;
        let qs: Vec<String> = c
            .states
            .iter()
            .map(|s| format!("([{}], [{}])", list(&s.0), list(&s.1)))
            .collect();
        writeln!(main, "import {id}\nd = {id}.matrices()").unwrap();
        main += "parts = [d[k] for k in ('mass_matrix', 'coriolis', 'gravity', 'nle', 'kinetic_energy', 'potential_energy', 'fk', 'jacobian')]\n";
        main += "f = sympy.lambdify(list(d['q']) + list(d['qd']), [sympy.sympify(x).subs(d['parameters']) for x in parts], 'numpy')\n";
        writeln!(main, "out = []\nfor x, xd in [{}]:", qs.join(", ")).unwrap();
        main += "    for v in f(*x, *xd):\n        out.extend(repr(float(t)) for t in np.ravel(np.array(v, dtype=float)))\nprint(' '.join(out))\n";
    }
    let src = dir.join("driver_sympy.py");
    std::fs::write(&src, main).unwrap();
    parse(
        &run(Command::new(py).arg(&src).arg(dir), "the sympy modules"),
        cases,
    )
}

/// The emitted sympy modules, evaluated by sympy (`lambdify`), against the recursive
/// algorithms on the same models and states. Needs a Python with sympy (see [`sympy_python`]);
/// `.ci/run` runs it with the venv's.
#[test]
fn emitted_sympy_equals_the_recursive_algorithms() {
    let Some(py) = sympy_python() else {
        eprintln!("skipped: no Python with sympy (set URDYN_TEST_PYTHON)");
        return;
    };
    let cases = cases();
    let dir = tempfile::tempdir().unwrap();
    let printed = sympy_program(&cases, dir.path(), &py);
    let fails = failures(&cases, &printed, "sympy");
    assert!(
        fails.is_empty(),
        "{} failures:\n{}",
        fails.len(),
        fails.join("\n")
    );
}

/// Worst relative difference per quantity of the printed values against the recursive
/// algorithms (the closed form's rates mapped to urdyn's velocities).
fn check(case: &Case, printed: &[f64]) -> Vec<(&'static str, f64)> {
    let model = &case.model;
    let n = model.nv();
    let plane = urdyn_algorithms::MotionPlane::of(model).unwrap();
    let mut data = algo::Data::new(model);
    let frame = model.link_frame_id(&case.frame).unwrap();
    let size = sizes(n);
    let per_state: usize = size.iter().sum();
    let mut worst = vec![(0.0f64, 0.0f64); 8];
    for (k, (q, _qd, v)) in case.states.iter().enumerate() {
        let mut at = k * per_state;
        let mut take = |len: usize| {
            let x = &printed[at..at + len];
            at += len;
            x.to_vec()
        };
        let m = DMatrix::from_row_slice(n, n, &take(n * n));
        let c = DMatrix::from_row_slice(n, n, &take(n * n));
        let g = DVector::from_column_slice(&take(n));
        let h = DVector::from_column_slice(&take(n));
        let t = take(1)[0];
        let vpot = take(1)[0];
        let fk = take(3);
        let j = DMatrix::from_row_slice(3, n, &take(3 * n));
        let (s, sdot) = velocity_map(model, q, v);
        let vv = DVector::from_column_slice(v);
        let st = s.transpose();
        let got: [Vec<f64>; 8] = [
            (&st * &m * &s).iter().copied().collect(),
            (&st * (&c * &s + &m * &sdot)).iter().copied().collect(),
            (&st * &g).iter().copied().collect(),
            (&st * (&h + &m * &sdot * &vv)).iter().copied().collect(),
            vec![t],
            vec![vpot],
            fk.clone(),
            (&j * &s).iter().copied().collect(),
        ];
        algo::forward_kinematics(model, &mut data, q).unwrap();
        let x = data.world_x_frame()[frame];
        let [a, b] = plane.coordinates(&x.translation);
        let phi = plane.angle(&x.rotation);
        // The closed form's angle is the sum of joint angles; the same angle up to turns.
        let d = (fk[2] - phi + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        let want: [Vec<f64>; 8] = [
            algo::mass_matrix(model, &mut data, q)
                .unwrap()
                .iter()
                .copied()
                .collect(),
            algo::coriolis_matrix(model, &mut data, q, v)
                .unwrap()
                .iter()
                .copied()
                .collect(),
            algo::gravity_torques(model, &mut data, q)
                .unwrap()
                .iter()
                .copied()
                .collect(),
            algo::nonlinear_effects(model, &mut data, q, v)
                .unwrap()
                .iter()
                .copied()
                .collect(),
            vec![algo::kinetic_energy(model, &mut data, q, v).unwrap()],
            vec![algo::potential_energy(model, &mut data, q).unwrap()],
            vec![a, b, fk[2] - d],
            algo::planar_jacobian(model, &mut data, &plane, q, frame)
                .unwrap()
                .iter()
                .copied()
                .collect(),
        ];
        for i in 0..8 {
            for (x, y) in got[i].iter().zip(&want[i]) {
                assert!(
                    x.is_finite(),
                    "{}: {} is not finite",
                    case.label,
                    QUANTITIES[i]
                );
                worst[i].0 = worst[i].0.max((x - y).abs());
                worst[i].1 = worst[i].1.max(y.abs());
            }
        }
    }
    QUANTITIES
        .iter()
        .zip(worst)
        .filter(|(_, (diff, scale))| *diff > TOLERANCE * scale.max(1.0) && *diff > 1e-14)
        .map(|(q, (diff, scale))| (*q, diff / scale.max(1e-300)))
        .collect()
}

fn failures(cases: &[Case], printed: &Printed, lang: &str) -> Vec<String> {
    cases
        .iter()
        .zip(printed)
        .flat_map(|(c, p)| {
            check(c, p).into_iter().map(move |(q, rel)| {
                format!("{lang}: {}: {q} differs by {rel:.3e} relative", c.label)
            })
        })
        .collect()
}

#[test]
fn emitted_code_equals_the_recursive_algorithms() {
    let cases = cases();
    let dir = tempfile::tempdir().unwrap();
    let keep = |s: &str| s.to_string();
    let keep = &keep;
    // The compilers run side by side.
    let fails: Vec<String> = std::thread::scope(|scope| {
        let jobs: Vec<_> = [
            (
                "C",
                c_program as fn(&[Case], &Path, &dyn Fn(&str) -> String) -> Printed,
            ),
            ("Rust", rust_program),
            ("Python", python_program),
        ]
        .into_iter()
        .map(|(lang, f)| {
            let (cases, dir) = (&cases, dir.path());
            scope.spawn(move || {
                let sub = dir.join(lang);
                std::fs::create_dir(&sub).unwrap();
                let printed = f(cases, &sub, &keep);
                failures(cases, &printed, lang)
            })
        })
        .collect();
        jobs.into_iter().flat_map(|j| j.join().unwrap()).collect()
    });
    assert!(
        fails.is_empty(),
        "{} failures:\n{}",
        fails.len(),
        fails.join("\n")
    );
}

/// Drops the last term of the first entry of M (`m0_0 = …` in Python and Rust, `out[0] = …` in
/// C's mass_matrix).
fn drop_a_term(src: &str) -> String {
    let start = src
        .find("m0_0 = ")
        .or_else(|| {
            src.find("_mass_matrix(")
                .and_then(|i| src[i..].find("out[0] = ").map(|j| i + j))
        })
        .expect("the first entry of M");
    let end = start + src[start..].find('\n').unwrap();
    let line = &src[start..end];
    let cut = line
        .rfind(" + ")
        .or_else(|| line.rfind(" - "))
        .expect("two terms");
    let tail = if line.ends_with(';') { ";" } else { "" };
    format!("{}{}{tail}{}", &src[..start], &line[..cut], &src[end..])
}

/// Halves the first shared velocity coefficient (`k0`: a Christoffel symbol of C).
fn halve_a_christoffel_symbol(src: &str) -> String {
    let start = src.find("k0 = ").expect("a shared coefficient") + "k0 = ".len();
    let end = start + src[start..].find('\n').unwrap();
    let rhs = &src[start..end];
    let (rhs, tail) = rhs.strip_suffix(';').map_or((rhs, ""), |r| (r, ";"));
    format!("{}0.5 * ({rhs}){tail}{}", &src[..start], &src[end..])
}

#[test]
fn a_dropped_term_fails_the_check() {
    let cases: Vec<Case> = cases()
        .into_iter()
        .filter(|c| c.label == "planar_2r" || c.label == "biped5 symbolic")
        .collect();
    assert_eq!(cases.len(), 2);
    let dir = tempfile::tempdir().unwrap();
    for (lang, f) in [
        (
            "C",
            c_program as fn(&[Case], &Path, &dyn Fn(&str) -> String) -> Printed,
        ),
        ("Rust", rust_program),
        ("Python", python_program),
    ] {
        let sub = dir.path().join(lang);
        std::fs::create_dir(&sub).unwrap();
        let printed = f(&cases, &sub, &drop_a_term);
        for (c, p) in cases.iter().zip(&printed) {
            let bad = check(c, p);
            assert!(
                bad.iter().any(|(q, _)| *q == "M"),
                "{lang}: {}: dropping a term of M went unnoticed ({bad:?})",
                c.label
            );
        }
        let sub = dir.path().join(format!("{lang}_christoffel"));
        std::fs::create_dir(&sub).unwrap();
        let printed = f(&cases, &sub, &halve_a_christoffel_symbol);
        for (c, p) in cases.iter().zip(&printed) {
            let bad = check(c, p);
            assert!(
                bad.iter().any(|(q, _)| *q == "C"),
                "{lang}: {}: halving a Christoffel symbol went unnoticed ({bad:?})",
                c.label
            );
        }
    }
}
