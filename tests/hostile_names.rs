//! Names from a robot file never add code to what urdyn generates: arbitrary Unicode robot,
//! link, joint and source names (with the fragments that end comments, splice lines, open
//! Markdown code or flip text direction mixed in) go through `urdyn codegen`'s C and Rust
//! and `urdyn derive --emit`'s C, Rust and Python, and
//!
//! * the C compiles with `-std=c99 -Wall -Wextra -Werror -pedantic -trigraphs`, defines
//!   exactly the expected symbols (`nm`), and its machine code is as large as that of the same
//!   robot with plain names (an injected statement would change it);
//! * the generated Rust crate builds and tests with `-D warnings` (rustdoc too) and has no doc
//!   test, and derive's Rust compiles with `-D warnings`;
//! * derive's Python parses to the same syntax tree, strings aside, as with plain names.

use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::process::Command;
use urdyn::BuildOptions;
use urdyn::closed_form::{EmitOptions, Language, PlanarSystem, derive, emit};
use urdyn::codegen::{self, Algorithm, Options, Provenance};

/// Fragments that mean something to a compiler, a preprocessor, Markdown, TOML or a shell.
const NASTY: &[&str] = &[
    "*/",
    "/*",
    "//",
    "??/",
    "\\",
    "\n",
    "\r",
    "\r\n",
    "\u{2028}",
    "\u{85}",
    "```",
    "\"\"\"",
    "\"",
    "'",
    "#include <stdlib.h>",
    "#define",
    "\u{202e}",
    "\u{2066}",
    "{",
    "}",
    "[x]",
    "<script>",
    "&amp;",
    "\t",
    "fn",
    "__",
    "-",
    "$(id)",
    "`id`",
    "    let x = 1;",
    "=",
    "%s",
    "\u{feff}",
    "é",
    "日本",
    "\u{1f916}",
    "0",
    "_",
];

/// A name: arbitrary Unicode, or a string of nasty fragments and arbitrary text.
fn name() -> impl Strategy<Value = String> {
    prop_oneof![
        1 => any::<String>(),
        3 =>
        prop::collection::vec(
            prop_oneof![
                prop::sample::select(NASTY).prop_map(str::to_string),
                "\\PC{0,4}"
            ],
            0..8
        )
        .prop_map(|v| v.concat()),
    ]
}

/// `s` as an XML attribute value: what XML cannot hold at all becomes U+FFFD, the rest is
/// escaped so the parser returns `s` itself (line ends included).
fn attr(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        let legal = matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{d7ff}' | '\u{e000}'..='\u{fffd}')
            || c >= '\u{10000}';
        match c {
            _ if !legal => out.push('\u{fffd}'),
            '&' => out += "&amp;",
            '<' => out += "&lt;",
            '>' => out += "&gt;",
            '"' => out += "&quot;",
            c if !(' '..='~').contains(&c) => out += &format!("&#x{:x};", c as u32),
            c => out.push(c),
        }
    }
    out
}

/// The robot name urdyn imports for the name `s` written by [`attr`].
fn as_parsed(s: &str) -> String {
    let model = urdyn::model_from_str(&arm(s, "a", "b", "c", "d"), &BuildOptions::default())
        .unwrap()
        .model;
    model.name().to_string()
}

/// A planar 2R arm (motion in the xy plane) with the given names.
fn arm(robot: &str, l1: &str, l2: &str, j1: &str, j2: &str) -> String {
    let link = |n: &str, x: f64| {
        format!(
            r#"<link name="{}"><inertial><origin xyz="{x} 0 0"/><mass value="1.5"/>
            <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>"#,
            attr(n)
        )
    };
    format!(
        r#"<robot name="{}"><link name="base"/>{}{}
        <joint name="{}" type="continuous"><parent link="base"/><child link="{}"/><axis xyz="0 0 1"/></joint>
        <joint name="{}" type="continuous"><origin xyz="0.8 0 0"/><parent link="{}"/><child link="{}"/><axis xyz="0 0 1"/></joint>
        </robot>"#,
        attr(robot),
        link(&format!("L1:{l1}"), 0.4),
        link(&format!("L2:{l2}"), 0.3),
        attr(&format!("J1:{j1}")),
        attr(&format!("L1:{l1}")),
        attr(&format!("J2:{j2}")),
        attr(&format!("L1:{l1}")),
        attr(&format!("L2:{l2}")),
    )
}

/// A fresh folder outside the checkout (a crate inside it would belong to its workspace),
/// one per call (the tests run in parallel).
fn scratch(name: &str) -> PathBuf {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir()
        .join(format!("urdyn-hostile-names-{}", std::process::id()))
        .join(format!("{name}-{k}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?}:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr)
}

/// Compiles `c` (with its header beside it) into a shared library; (defined global symbols,
/// size of its code).
fn compile_c(dir: &Path, c: &Path) -> (Vec<String>, u64) {
    let so = dir.join("lib.so");
    run(Command::new("cc")
        .args([
            "-std=c99",
            "-O1",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-trigraphs",
            "-fPIC",
            "-shared",
            "-o",
        ])
        .arg(&so)
        .arg(c)
        .arg("-lm"));
    let nm = run(Command::new("nm")
        .args(["-D", "--defined-only", "--format=posix"])
        .arg(&so));
    let mut symbols: Vec<String> = nm
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            let (name, kind) = (w.next()?, w.next()?);
            // Global code and data (not the loader's own _init/_fini/__bss_start markers).
            (matches!(kind, "T" | "D" | "R" | "B") && !name.starts_with('_'))
                .then(|| name.to_string())
        })
        .collect();
    symbols.sort();
    let size = run(Command::new("size").arg("-A").arg(&so));
    let text = size
        .lines()
        .find(|l| l.starts_with(".text"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|n| n.parse().ok())
        .unwrap();
    (symbols, text)
}

const ALGORITHMS: [Algorithm; 3] = [Algorithm::Rnea, Algorithm::Fk, Algorithm::Aba];

/// `urdyn codegen --lang c` of `urdf` into `dir`: (symbols, code size, prefix).
fn codegen_c(dir: &Path, urdf: &str, source: &str) -> (Vec<String>, u64, String) {
    let model = urdyn::model_from_str(urdf, &BuildOptions::default())
        .unwrap()
        .model;
    let options = Options {
        algorithms: ALGORITHMS.to_vec(),
        ..Default::default()
    };
    let program = codegen::generate(&model, &options).unwrap();
    let prov = Provenance::of_urdf(source, urdf.as_bytes(), source);
    let prefix = codegen::emit_c::identifier(model.name());
    let (h, c) = codegen::emit_c(&program, &prov, &prefix);
    assert!(codegen::is_generated(&h) && codegen::is_generated(&c));
    std::fs::write(dir.join(format!("{prefix}.h")), h).unwrap();
    let path = dir.join(format!("{prefix}.c"));
    std::fs::write(&path, c).unwrap();
    let (symbols, size) = compile_c(dir, &path);
    (symbols, size, prefix)
}

/// `urdyn derive --emit LANG` of `urdf` (numeric or symbolic).
fn derived(
    urdf: &str,
    source: &str,
    lang: Language,
    symbolic: bool,
) -> urdyn::closed_form::Emitted {
    let model = urdyn::model_from_str(urdf, &BuildOptions::default())
        .unwrap()
        .model;
    let system = if symbolic {
        PlanarSystem::symbolic(&model)
    } else {
        PlanarSystem::numeric(&model)
    };
    let options = EmitOptions {
        frame: None,
        robot: model.name(),
        source,
        c_header: None,
    };
    emit(&derive(&system.unwrap(), !symbolic), lang, &options).unwrap()
}

/// `urdyn derive --emit c` of `urdf` into `dir`: (symbols, code size).
fn derive_c(dir: &Path, urdf: &str, source: &str) -> (Vec<String>, u64) {
    let e = derived(urdf, source, Language::C, false);
    std::fs::write(dir.join(e.header_name.as_ref().unwrap()), e.header.unwrap()).unwrap();
    let path = dir.join("derived.c");
    std::fs::write(&path, e.main).unwrap();
    compile_c(dir, &path)
}

/// derive's Python of `urdf`, as a syntax tree with every string constant emptied.
fn derive_python_tree(dir: &Path, urdf: &str, source: &str) -> String {
    let e = derived(urdf, source, Language::Python, true);
    let path = dir.join("derived.py");
    std::fs::write(&path, e.main).unwrap();
    run(Command::new("python3")
        .args([
            "-I",
            "-c",
            "import ast, sys\n\
         t = ast.parse(open(sys.argv[1], encoding='utf-8').read())\n\
         for n in ast.walk(t):\n\
         \x20   if isinstance(n, ast.Constant) and isinstance(n.value, str):\n\
         \x20       n.value = ''\n\
         print(ast.dump(t))",
        ])
        .arg(&path))
}

/// Every fragment of [`NASTY`], one after the other: the case run every time.
fn all_nasty() -> String {
    NASTY.concat()
}

#[test]
fn every_nasty_fragment_at_once() {
    let n = all_nasty();
    check_c(
        &n,
        &format!("a{n}"),
        &format!("b{n}"),
        &n,
        &format!("j{n}"),
        &n,
    )
    .unwrap();
    check_rust(&n, &n, &format!("l{n}"), &n, &n).unwrap();
}

fn check_c(
    robot: &str,
    l1: &str,
    l2: &str,
    j1: &str,
    j2: &str,
    source: &str,
) -> Result<(), TestCaseError> {
    {
        let dir = scratch("c");
        let plain_dir = scratch("c_plain");
        let hostile = arm(robot, l1, l2, j1, j2);
        let plain = arm("robot", "a", "b", "c", "d");
        let (symbols, size, prefix) = codegen_c(&dir, &hostile, source);
        let (plain_symbols, plain_size, _) = codegen_c(&plain_dir, &plain, "plain.urdf");
        let expected: Vec<String> = {
            let mut v: Vec<String> = ALGORITHMS
                .iter()
                .map(|a| format!("{prefix}_{}", a.name()))
                .collect();
            v.sort();
            v
        };
        prop_assert_eq!(&symbols, &expected);
        prop_assert_eq!(plain_symbols.len(), expected.len());
        prop_assert_eq!(
            size,
            plain_size,
            "codegen: the machine code differs from plain names'"
        );

        let (dsymbols, dsize) = derive_c(&dir, &hostile, source);
        let (dplain, dplain_size) = derive_c(&plain_dir, &plain, "plain.urdf");
        prop_assert_eq!(
            dsymbols.len(),
            dplain.len(),
            "{:?} vs {:?}",
            dsymbols,
            dplain
        );
        prop_assert_eq!(
            dsize,
            dplain_size,
            "derive: the machine code differs from plain names'"
        );

        prop_assert_eq!(
            derive_python_tree(&dir, &hostile, source),
            derive_python_tree(&plain_dir, &plain, "plain.urdf")
        );
        let _ = std::fs::remove_dir_all(&dir);
        let _ = std::fs::remove_dir_all(&plain_dir);
        let _ = std::fs::remove_dir(dir.parent().unwrap()); // when the last case is done
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn hostile_names_add_no_c_and_no_python(
        robot in name(), l1 in name(), l2 in name(), j1 in name(), j2 in name(), source in name()
    ) {
        check_c(&robot, &l1, &l2, &j1, &j2, &source)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn hostile_names_make_a_rust_crate_that_builds_and_has_no_doc_test(
        robot in name(), l1 in name(), l2 in name(), source in name(), crate_name in name()
    ) {
        check_rust(&robot, &l1, &l2, &source, &crate_name)?;
    }
}

fn check_rust(
    robot: &str,
    l1: &str,
    l2: &str,
    source: &str,
    crate_name: &str,
) -> Result<(), TestCaseError> {
    {
        let urdf = arm(robot, l1, l2, "x", "y");
        let model = urdyn::model_from_str(&urdf, &BuildOptions::default())
            .unwrap()
            .model;
        let program = codegen::generate(
            &model,
            &Options {
                algorithms: vec![Algorithm::Rnea, Algorithm::Fk],
                ..Default::default()
            },
        )
        .unwrap();
        let prov = Provenance::of_urdf(source, urdf.as_bytes(), source);
        let dir = scratch("rust");
        for (path, text) in codegen::emit_rust(&program, &prov, crate_name) {
            prop_assert!(codegen::is_generated(&text), "{}", path);
            let p = dir.join(path);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, text).unwrap();
        }
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        // One target folder for every case and run (cargo locks it), in the test build's.
        let target = Path::new(env!("CARGO_TARGET_TMPDIR")).join("hostile_names_target");
        let test = |args: &[&str]| {
            run(Command::new(&cargo)
                .args(args)
                .args(["--offline", "-q"])
                .env("CARGO_TARGET_DIR", &target)
                .env("RUSTFLAGS", "-D warnings")
                .env("RUSTDOCFLAGS", "-D warnings")
                .current_dir(&dir))
        };
        let out = test(&["test"]);
        prop_assert!(
            !out.contains("running 1 test") && !out.contains("tests passed"),
            "{}",
            out
        );
        prop_assert!(
            out.lines()
                .filter(|l| l.starts_with("running "))
                .all(|l| l == "running 0 tests"),
            "{}",
            out
        );
        test(&["doc", "--no-deps"]);

        // derive's Rust of the same robot compiles with -D warnings.
        let e = derived(&urdf, source, Language::Rust, false);
        std::fs::write(dir.join("derived.rs"), e.main).unwrap();
        run(
            Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
                .args([
                    "--edition",
                    "2021",
                    "--crate-type",
                    "lib",
                    "-D",
                    "warnings",
                    "-o",
                ])
                .arg(dir.join("libderived.rlib"))
                .arg(dir.join("derived.rs")),
        );
        let _ = std::fs::remove_dir_all(&dir);
        let _ = std::fs::remove_dir(dir.parent().unwrap());
    }
    Ok(())
}

#[test]
fn names_survive_the_xml_round_trip_used_here() {
    // The strategy's names reach urdyn as written (the test would test less otherwise).
    for s in ["a*/b", "x\ny\r\nz", "\u{202e}é\t", "q\"'<>&"] {
        assert_eq!(as_parsed(s), s);
    }
}
