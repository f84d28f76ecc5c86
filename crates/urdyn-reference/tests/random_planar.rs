//! Closed form against the recursive algorithms on random planar chains and trees: 1–8 links,
//! random lengths, masses, centre-of-mass offsets (along and across the link), joint angle and
//! position offsets, revolute (±z) and prismatic (in-plane) joints, gravity in the plane.

use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use urdyn_model::{BuildOptions, JointLimits, JointSpec, JointType, ModelBuilder, SplitMix64};
use urdyn_reference::{PlanarSystem, compare, derive};
use urdyn_spatial::{SpatialInertia, Transform, rotation_about_axis};

fn random_planar(seed: u64, n: usize, branch: bool) -> urdyn_model::Model {
    let mut r = SplitMix64(seed);
    let mut b = ModelBuilder::new("random_planar");
    b.link("base", None);
    for i in 1..=n {
        let parent = if branch && i > 1 {
            format!("l{}", (r.next_f64() * i as f64) as usize).replace("l0", "base")
        } else if i == 1 {
            "base".into()
        } else {
            format!("l{}", i - 1)
        };
        let mass = r.uniform(0.1, 3.0);
        let com = Vector3::new(
            r.uniform(-0.5, 1.0),
            r.uniform(-0.3, 0.3),
            r.uniform(-0.1, 0.1),
        );
        let izz = r.uniform(0.0, 0.2);
        let ic = Matrix3::new(
            izz + 0.01,
            0.0,
            0.002,
            0.0,
            izz + 0.02,
            0.0,
            0.002,
            0.0,
            izz,
        );
        b.link(
            format!("l{i}"),
            Some(SpatialInertia::from_mass_com_inertia(mass, com, ic)),
        );
        let origin = Transform::new(
            rotation_about_axis(&Vector3::z(), r.uniform(-3.0, 3.0)),
            Vector3::new(
                r.uniform(-1.0, 1.0),
                r.uniform(-1.0, 1.0),
                r.uniform(-0.2, 0.2),
            ),
        );
        let limits = JointLimits {
            lower: -2.0,
            upper: 2.0,
            effort: 1.0,
            velocity: 1.0,
        };
        let joint_type = if r.next_f64() < 0.25 {
            let a = r.uniform(0.0, 6.28);
            JointType::Prismatic {
                axis: Vector3::new(a.cos(), a.sin(), 0.0),
                limits,
            }
        } else {
            let sign = if r.next_f64() < 0.3 { -1.0 } else { 1.0 };
            JointType::Revolute {
                axis: Vector3::new(0.0, 0.0, sign),
                limits,
            }
        };
        b.joint(JointSpec {
            name: format!("j{i}"),
            parent,
            child: format!("l{i}"),
            origin,
            joint_type,
            mimic: None,
        });
    }
    b.link("tool", None);
    b.joint(JointSpec {
        name: "tool_joint".into(),
        parent: format!("l{n}"),
        child: "tool".into(),
        origin: Transform::new(
            rotation_about_axis(&Vector3::z(), 0.4),
            Vector3::new(0.3, 0.1, 0.0),
        ),
        joint_type: JointType::Fixed,
        mimic: None,
    });
    let ga = r.uniform(0.0, 6.28);
    let opts = BuildOptions {
        gravity: Vector3::new(9.81 * ga.cos(), 9.81 * ga.sin(), -1.0),
        ..BuildOptions::default()
    };
    b.build(&opts).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, rng_seed: proptest::test_runner::RngSeed::Fixed(20261212), ..ProptestConfig::default() })]

    #[test]
    fn random_planar_models_agree(seed in any::<u64>(), n in 1usize..=8, branch in any::<bool>()) {
        let model = random_planar(seed, n, branch);
        let cf = derive(&PlanarSystem::numeric(&model).unwrap(), true);
        let c = compare(&model, &cf, 5, seed);
        prop_assert!(c.passed(1e-12), "{:?}", c.quantities);
    }
}

#[test]
fn non_planar_models_are_rejected_with_a_reason() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots");
    let m = urdyn_urdf::model_from_file(dir.join("branched.urdf"), &BuildOptions::default())
        .unwrap()
        .model;
    let e = PlanarSystem::numeric(&m).unwrap_err().to_string();
    assert!(e.contains("left_shoulder") && e.contains("xy-plane"), "{e}");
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
            .contains("floating base")
    );
}
