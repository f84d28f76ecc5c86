//! The identities of the recursive algorithms on the shipped robots and on random trees.

mod common;

use common::{Rng, check_model, options, random_tree};
use proptest::prelude::*;
use urdyn::{BuildOptions, MimicMode};

fn robots() -> Vec<std::path::PathBuf> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    v.sort();
    v
}

#[test]
fn shipped_robots_satisfy_identities() {
    let mut rng = Rng(7);
    for path in robots() {
        // On a floating base the planar arms are singular: their base link is massless and the
        // first joint axis passes through its origin, so base yaw and joint 1 are the same motion.
        let singular_floating = path
            .file_name()
            .is_some_and(|f| f.to_string_lossy().starts_with("planar_"));
        for floating in [false, true] {
            if floating && singular_floating {
                continue;
            }
            for mimic in [MimicMode::Follow, MimicMode::Independent] {
                let opts = BuildOptions {
                    floating_base: floating,
                    mimic,
                    gravity: nalgebra::Vector3::new(0.3, -9.81, -1.0),
                };
                let model = urdyn::model_from_file(&path, &opts).unwrap().model;
                check_model(&model, &mut rng, 5);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: proptest::test_runner::RngSeed::Fixed(20261212), ..ProptestConfig::default() })]

    #[test]
    fn random_trees_satisfy_identities(seed in any::<u64>(), n in 1usize..9, floating in any::<bool>(), mimic in any::<bool>()) {
        let mut rng = Rng(seed);
        let builder = random_tree(&mut rng, n, mimic, !floating);
        let model = builder.build(&options(floating)).unwrap();
        check_model(&model, &mut rng, 2);
    }
}
