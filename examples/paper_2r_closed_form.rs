//! The paper's 2R arm: derive its closed form symbolically, print it, and check it against
//! the recursive algorithms (RNEA, CRBA) at one state.
//!
//! `cargo run --example paper_2r_closed_form`

use urdyn::closed_form::{PlanarSystem, Style, derive};
use urdyn::{BuildOptions, Data};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/planar_2r.urdf");
    // Default gravity (0, 0, -9.81): the shipped arms stand in the vertical (x, z)-plane.
    let options = BuildOptions::default();
    let model = urdyn::model_from_file(path, &options)?.model;
    let closed = derive(&PlanarSystem::symbolic(&model)?, false);
    println!("{}", closed.render(Style::Text));

    let (q, qd, qdd) = ([0.4, -1.1], [0.7, 0.2], [0.3, -0.5]);
    let p = &closed.system.symbols.values;
    let mut data = Data::new(&model);
    let tau = urdyn::rnea(&model, &mut data, &q, &qd, &qdd)?.clone();
    for i in 0..2 {
        // τ = M q̈ + C q̇ + g from the closed form.
        let mut t = closed.gravity[i].eval(p, &q, &qd);
        for j in 0..2 {
            t += closed.mass_matrix[i][j].eval(p, &q, &qd) * qdd[j]
                + closed.coriolis[i][j].eval(p, &q, &qd) * qd[j];
        }
        println!(
            "τ{} closed form {t:+.15} vs RNEA {:+.15} (difference {:.1e})",
            i + 1,
            tau[i],
            (t - tau[i]).abs()
        );
    }
    Ok(())
}
