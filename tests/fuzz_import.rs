//! Fuzzing the importer (bounded, deterministic; cargo-fuzz needs a nightly toolchain this
//! project does not assume): real URDFs mutated by deletions, insertions, duplications and
//! corrupted numbers must import or fail with an error — never panic — and whatever imports
//! must run every algorithm without panicking.

use proptest::prelude::*;
use urdyn::{BuildOptions, Data, JacobianConvention, MimicMode};

fn seeds() -> Vec<String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<_> = std::fs::read_dir(root.join("robots"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.push(root.join("tests/fixtures/messy_but_valid.urdf"));
    files.sort();
    files
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

const ALPHABET: &[u8] = b"<>/\"'= .-+e0123456789abcxyzEnaNinf\n\t&;!?";

fn mutate(text: &str, ops: &[(u8, usize, usize, usize)]) -> String {
    let mut b = text.as_bytes().to_vec();
    for &(kind, a, len, c) in ops {
        if b.is_empty() {
            break;
        }
        let at = a % b.len();
        let len = (len % 40).min(b.len() - at);
        match kind % 4 {
            0 => {
                b.drain(at..at + len);
            }
            1 => {
                let ins: Vec<u8> = (0..len.max(1))
                    .map(|k| ALPHABET[(c + k * 7) % ALPHABET.len()])
                    .collect();
                b.splice(at..at, ins);
            }
            2 => {
                let piece = b[at..at + len].to_vec();
                b.splice(at..at, piece);
            }
            _ => {
                // Corrupt the next number: replace a digit run with garbage.
                if let Some(p) = b[at..].iter().position(|x| x.is_ascii_digit()) {
                    let p = at + p;
                    b[p] = ALPHABET[c % ALPHABET.len()];
                }
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn exercise(text: &str) {
    for mimic in [MimicMode::Follow, MimicMode::Independent] {
        for floating in [false, true] {
            let opts = BuildOptions {
                floating_base: floating,
                mimic,
                ..BuildOptions::default()
            };
            let Ok(import) = urdyn::model_from_str(text, &opts) else {
                continue;
            };
            let model = import.model;
            let _ = import.report.to_string();
            let _ = urdyn::lint(&model);
            let mut data = Data::new(&model);
            let q = model.neutral_configuration();
            let v = vec![0.3; model.nv()];
            let _ = urdyn::rnea(&model, &mut data, &q, &v, &v);
            let _ = urdyn::mass_matrix(&model, &mut data, &q);
            let _ = urdyn::coriolis_matrix(&model, &mut data, &q, &v);
            let _ = urdyn::forward_dynamics(&model, &mut data, &q, &v, &v);
            if !model.frames().is_empty() {
                let _ = urdyn::frame_jacobian(
                    &model,
                    &mut data,
                    &q,
                    model.frames().len() - 1,
                    JacobianConvention::Local,
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() })]

    #[test]
    fn mutated_urdfs_never_panic(seed in 0usize..64, ops in proptest::collection::vec((any::<u8>(), any::<usize>(), any::<usize>(), any::<usize>()), 1..6)) {
        let seeds = seeds();
        let text = mutate(&seeds[seed % seeds.len()], &ops);
        exercise(&text);
    }
}

#[test]
fn pathological_documents_are_errors() {
    for text in [
        "",
        "<",
        "<robot/>",
        "<robot name=\"r\"/>",
        "<robot name=\"r\"><link name=\"a\"/><joint/></robot>",
        "\u{feff}<robot name=\"r\"><link name=\"a\"/></robot>",
    ] {
        let r = urdyn::model_from_str(text, &BuildOptions::default());
        if let Ok(i) = r {
            assert!(i.model.nv() == 0, "{text:?} loaded as a moving model");
        }
    }
}
