//! Load a URDF and print M, C and g at a state.
//!
//! `cargo run --example dynamics_of_a_urdf -- robots/planar_3r.urdf 0.3 -0.5 0.8`

use urdyn::{BuildOptions, Data};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .unwrap_or_else(|| "robots/planar_3r.urdf".into());
    let q: Vec<f64> = args.map(|a| a.parse()).collect::<Result<_, _>>()?;
    // Default options: fixed base, gravity (0, 0, -9.81); the shipped arms stand in the
    // vertical (x, z)-plane, so they feel it.
    let options = BuildOptions::default();
    let import = urdyn::model_from_file(&path, &options)?;
    let model = import.model;
    let q = if q.is_empty() {
        model.neutral_configuration()
    } else {
        q
    };
    let qd = vec![0.1; model.nv()];
    let mut data = Data::new(&model);
    println!("joints (velocity order): {:?}", model.coordinate_names());
    println!("M(q) = {}", urdyn::mass_matrix(&model, &mut data, &q)?);
    println!(
        "C(q, q̇) = {}",
        urdyn::coriolis_matrix(&model, &mut data, &q, &qd)?
    );
    println!("g(q) = {}", urdyn::gravity_torques(&model, &mut data, &q)?);
    Ok(())
}
