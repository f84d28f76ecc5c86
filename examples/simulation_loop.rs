//! A simulation loop: semi-implicit Euler on the forward dynamics of the 3R arm released from
//! rest, with a PD controller on joint 1, printing the energy every 100 steps.
//!
//! `cargo run --release --example simulation_loop`

use urdyn::{BuildOptions, Data};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/planar_3r.urdf");
    // Default gravity (0, 0, -9.81): the shipped arms stand in the vertical (x, z)-plane.
    let options = BuildOptions::default();
    let model = urdyn::model_from_file(path, &options)?.model;
    let mut data = Data::new(&model);
    let (mut q, mut v) = (vec![0.5, 0.0, 0.0], vec![0.0; 3]);
    let mut q_next = vec![0.0; model.nq()];
    let dt = 1e-3;
    for step in 0..=2000 {
        // Gravity compensation on all joints plus PD on joint 1 towards 0.
        let mut tau = urdyn::gravity_torques(&model, &mut data, &q)?
            .as_slice()
            .to_vec();
        tau[0] += -20.0 * q[0] - 5.0 * v[0];
        let a = urdyn::forward_dynamics(&model, &mut data, &q, &v, &tau)?.clone();
        for k in 0..model.nv() {
            v[k] += dt * a[k];
        }
        model.integrate(&q, &v, dt, &mut q_next)?;
        q.copy_from_slice(&q_next);
        if step % 100 == 0 {
            let e = urdyn::kinetic_energy(&model, &mut data, &q, &v)?
                + urdyn::potential_energy(&model, &mut data, &q)?;
            println!(
                "t = {:5.2} s  q = [{:+.4}, {:+.4}, {:+.4}]  E = {e:.6} J",
                step as f64 * dt,
                q[0],
                q[1],
                q[2]
            );
        }
    }
    Ok(())
}
