//! Closed form against the recursive algorithms on random planar chains and trees: 1–8 links,
//! random lengths, masses, centre-of-mass offsets (along and across the link), joint angle and
//! position offsets, revolute (±z) and prismatic (in-plane) joints, gravity in the plane.

mod support;

use proptest::prelude::*;
use support::{random_embedded_planar_on, random_planar};
use urdyn_model::BuildOptions;
use urdyn_reference::{PlanarSystem, compare, derive};

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, rng_seed: proptest::test_runner::RngSeed::Fixed(20261212), ..ProptestConfig::default() })]

    #[test]
    fn random_planar_models_agree(seed in any::<u64>(), n in 1usize..=8, branch in any::<bool>()) {
        let model = random_planar(seed, n, branch);
        let cf = derive(&PlanarSystem::numeric(&model).unwrap(), true);
        let c = compare(&model, &cf, 5, seed).unwrap();
        prop_assert!(c.passed(1e-12), "{:?}", c.quantities);
        let cf = derive(&PlanarSystem::symbolic(&model).unwrap(), false);
        let c = compare(&model, &cf, 5, seed).unwrap();
        prop_assert!(c.passed(1e-12), "symbolic: {:?}", c.quantities);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: proptest::test_runner::RngSeed::Fixed(20261215), ..ProptestConfig::default() })]

    /// Planar models in any plane, with mounts, welded links, axes along arbitrary local axes,
    /// planar and mimic joints, planar roots and gravity in any direction: the numeric and the symbolic
    /// closed form equal the recursive algorithms.
    #[test]
    fn embedded_planar_models_agree(seed in any::<u64>(), n in 1usize..=6, branch in any::<bool>(), mimic in any::<bool>(), root in any::<bool>()) {
        let model = random_embedded_planar_on(seed, n, branch, mimic, root);
        let cf = derive(&PlanarSystem::numeric(&model).unwrap(), true);
        let c = compare(&model, &cf, 4, seed).unwrap();
        prop_assert!(c.passed(1e-12) && c.complete(), "numeric: {:?}", c.quantities);
        let sys = PlanarSystem::symbolic(&model).unwrap();
        let cf = derive(&sys, false);
        let c = compare(&model, &cf, 4, seed).unwrap();
        prop_assert!(c.passed(1e-12) && c.complete(), "symbolic: {:?}", c.quantities);
    }
}

#[test]
fn non_planar_models_are_rejected_with_a_reason() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots");
    let m = urdyn_urdf::model_from_file(dir.join("branched.urdf"), &BuildOptions::default())
        .unwrap()
        .model;
    let e = PlanarSystem::numeric(&m).unwrap_err().to_string();
    assert!(e.contains("not planar") && e.contains("joint '"), "{e}");
    let m = urdyn_urdf::model_from_file(
        dir.join("planar_2r.urdf"),
        &BuildOptions {
            floating_base: true,
            ..Default::default()
        },
    )
    .unwrap()
    .model;
    assert!(
        PlanarSystem::numeric(&m)
            .unwrap_err()
            .to_string()
            .contains("floating")
    );
}
