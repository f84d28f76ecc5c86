//! The paper's arms: shipped URDFs come from the same parameters, the closed forms agree with
//! the recursive algorithms, the rendered equations are locked by snapshots, and every
//! erratum of the paper is shown by computation.

use nalgebra::Vector3;
use urdyn_model::{BuildOptions, Model};
use urdyn_reference::paper::{PaperArm, paper_coriolis_2r, paper_gravity_2r, paper_mass_matrix_2r};
use urdyn_reference::{ClosedForm, Expr, PlanarSystem, Style, compare, derive, render};

fn robots_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots")
}

fn load(name: &str, gravity: [f64; 3]) -> Model {
    let opts = BuildOptions {
        gravity: Vector3::from(gravity),
        ..BuildOptions::default()
    };
    urdyn_urdf::model_from_file(robots_dir().join(format!("{name}.urdf")), &opts)
        .unwrap()
        .model
}

/// The URDF default: the shipped arms stand in the vertical (x, z)-plane, so it lies in it.
const IN_PLANE: [f64; 3] = [0.0, 0.0, -9.81];

#[test]
fn shipped_urdfs_are_generated_from_the_parameters() {
    for arm in PaperArm::shipped() {
        let path = robots_dir().join(format!("{}.urdf", arm.name));
        if std::env::var_os("URDYN_WRITE_ROBOTS").is_some() {
            std::fs::write(&path, arm.to_urdf()).unwrap();
        }
        let shipped = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            shipped,
            arm.to_urdf(),
            "{} drifted from PaperArm (regenerate with URDYN_WRITE_ROBOTS=1)",
            path.display()
        );
    }
}

#[test]
fn closed_forms_match_the_recursive_algorithms() {
    for arm in PaperArm::shipped() {
        let model = load(&arm.name, IN_PLANE);
        for symbolic in [false, true] {
            let sys = if symbolic {
                PlanarSystem::symbolic(&model).unwrap()
            } else {
                PlanarSystem::numeric(&model).unwrap()
            };
            let cf = derive(&sys, !symbolic);
            let cmp = compare(&model, &cf, 50, 1).unwrap();
            assert!(
                cmp.passed(1e-12),
                "{} (symbolic {symbolic}): {:?}",
                arm.name,
                cmp.quantities
            );
        }
    }
}

#[test]
fn rendered_equations() {
    for arm in PaperArm::shipped() {
        let model = load(&arm.name, IN_PLANE);
        let cf = derive(&PlanarSystem::symbolic(&model).unwrap(), false);
        insta::assert_snapshot!(format!("{}_text", arm.name), cf.render(Style::Text));
        insta::assert_snapshot!(format!("{}_latex", arm.name), cf.render(Style::Latex));
    }
}

fn symbolic_2r(gravity: [f64; 3]) -> ClosedForm {
    derive(
        &PlanarSystem::symbolic(&load("planar_2r", gravity)).unwrap(),
        false,
    )
}

fn mat_vec(c: &[Vec<Expr>], n: usize) -> Vec<Expr> {
    (0..n)
        .map(|i| (0..n).fold(Expr::zero(n), |acc, j| acc + &c[i][j] * &Expr::qd(n, j)))
        .collect()
}

#[test]
fn erratum_eq13_mass_matrix_is_right() {
    let cf = symbolic_2r(IN_PLANE);
    assert_eq!(cf.mass_matrix, paper_mass_matrix_2r(&cf));
}

#[test]
fn erratum_eq14_same_vector_but_not_christoffel() {
    let cf = symbolic_2r(IN_PLANE);
    let paper = paper_coriolis_2r(&cf);
    // Same C q̇ (exactly, symbolically) …
    assert_eq!(mat_vec(&paper, 2), mat_vec(&cf.coriolis, 2));
    // … but Ṁ − 2C is skew only for the Christoffel matrix.
    let mdot: Vec<Vec<Expr>> = cf
        .mass_matrix
        .iter()
        .map(|r| r.iter().map(Expr::time_derivative).collect())
        .collect();
    let skew_defect = |c: &[Vec<Expr>]| -> Vec<Expr> {
        let s = |i: usize, j: usize| &mdot[i][j] - &c[i][j].scale(2.0);
        vec![
            &s(0, 0) + &s(0, 0),
            &s(0, 1) + &s(1, 0),
            &s(1, 1) + &s(1, 1),
        ]
    };
    assert!(skew_defect(&cf.coriolis).iter().all(Expr::is_zero));
    let defect = skew_defect(&paper);
    assert!(!defect.iter().all(Expr::is_zero));
    insta::assert_snapshot!(
        "eq14_skew_defect",
        defect
            .iter()
            .map(|e| render(e, &cf.system.symbols, Style::Text))
            .collect::<Vec<_>>()
            .join("\n")
    );
    // And the Christoffel C of the 2R arm.
    insta::assert_snapshot!(
        "eq14_christoffel",
        cf.coriolis
            .iter()
            .flatten()
            .map(|e| render(e, &cf.system.symbols, Style::Text))
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn erratum_eq15_gravity_convention() {
    // q = 0 pointing along gravity (the arm hangs down): gravity along +x.
    let down = symbolic_2r([9.81, 0.0, 0.0]);
    assert_eq!(down.gravity, paper_gravity_2r(&down));
    // With the shipped convention (gravity −y, q = 0 horizontal) g(q) holds cosines.
    let side = symbolic_2r(IN_PLANE);
    insta::assert_snapshot!(
        "eq15_gravity_shipped_convention",
        side.gravity
            .iter()
            .map(|e| render(e, &side.system.symbols, Style::Text))
            .collect::<Vec<_>>()
            .join("\n")
    );
    // The paper's eq. (12), M q̈ + C q̇ − τ_g = τ, with its τ_g = g(q) would flip gravity:
    // RNEA says τ = M q̈ + C q̇ + g(q).
    let model = load("planar_2r", [9.81, 0.0, 0.0]);
    let mut data = urdyn_algorithms::Data::new(&model);
    let q = [0.4, -0.3];
    let tau = urdyn_algorithms::rnea(&model, &mut data, &q, &[0.0; 2], &[0.0; 2])
        .unwrap()
        .clone();
    let p = &down.system.symbols.values;
    for i in 0..2 {
        assert!((tau[i] - down.gravity[i].eval(p, &q, &[0.0; 2])).abs() < 1e-12);
    }
}

#[test]
fn eqs_2_to_10_forward_kinematics_and_jacobian_of_the_3r_arm() {
    let cf = derive(
        &PlanarSystem::symbolic(&load("planar_3r", IN_PLANE)).unwrap(),
        false,
    );
    let tip = cf.tip().unwrap();
    let s = &cf.system.symbols;
    assert_eq!(
        render(&tip.pose[0], s, Style::Text),
        "L₁c₁ + L₂c₁₂ + L₃c₁₂₃"
    );
    assert_eq!(
        render(&tip.pose[1], s, Style::Text),
        "L₁s₁ + L₂s₁₂ + L₃s₁₂₃"
    );
    let j: Vec<String> = tip
        .jacobian
        .iter()
        .flatten()
        .map(|e| render(e, s, Style::Text))
        .collect();
    assert_eq!(
        j,
        [
            "−L₁s₁ − L₂s₁₂ − L₃s₁₂₃",
            "−L₂s₁₂ − L₃s₁₂₃",
            "−L₃s₁₂₃",
            "L₁c₁ + L₂c₁₂ + L₃c₁₂₃",
            "L₂c₁₂ + L₃c₁₂₃",
            "L₃c₁₂₃",
            "1",
            "1",
            "1"
        ]
    );
}
