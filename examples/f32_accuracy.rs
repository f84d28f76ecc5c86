//! How far `f32` is from `f64` on a URDF: the largest relative error of M, τ = RNEA and
//! q̈ = ABA over random states (configurations uniform within the limits, q̇ and τ-producing
//! q̈ uniform in ±1.5), each relative to the largest |entry| of the f64 result.
//!
//! `cargo run --release --example f32_accuracy -- ROBOT.urdf [--floating-base] [--states N]`

use urdyn::{BuildOptions, Data};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut path = None;
    let mut floating_base = false;
    let mut states = 1000usize;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--floating-base" => floating_base = true,
            "--states" => states = args.next().ok_or("--states needs a number")?.parse()?,
            _ => path = Some(a),
        }
    }
    let path = path.ok_or("usage: f32_accuracy ROBOT.urdf [--floating-base] [--states N]")?;
    let options = BuildOptions {
        floating_base,
        ..Default::default()
    };
    let model = urdyn::model_from_file(&path, &options)?.model;
    let single = model.cast::<f32>();
    let (mut d64, mut d32) = (Data::new(&model), Data::new(&single));
    // A small deterministic generator (xorshift), so runs repeat.
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let relative = |x: &[f32], y: &[f64]| {
        let scale = y
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        x.iter()
            .zip(y)
            .fold(0.0f64, |m, (a, b)| m.max((f64::from(*a) - b).abs()))
            / scale
    };
    let single_of = |x: &[f64]| x.iter().map(|&v| v as f32).collect::<Vec<f32>>();
    let (mut e_m, mut e_tau, mut e_qdd) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..states {
        let q = model.random_configuration(&mut uniform);
        let qd: Vec<f64> = (0..model.nv()).map(|_| 3.0 * uniform() - 1.5).collect();
        let qdd: Vec<f64> = (0..model.nv()).map(|_| 3.0 * uniform() - 1.5).collect();
        // Both sides get the same (rounded) inputs: the error is the arithmetic's alone.
        let (q32, qd32, qdd32) = (single_of(&q), single_of(&qd), single_of(&qdd));
        let q: Vec<f64> = q32.iter().map(|&v| f64::from(v)).collect();
        let qd: Vec<f64> = qd32.iter().map(|&v| f64::from(v)).collect();
        let qdd: Vec<f64> = qdd32.iter().map(|&v| f64::from(v)).collect();
        let m64 = urdyn::mass_matrix(&model, &mut d64, &q)?.clone();
        let m32 = urdyn::mass_matrix(&single, &mut d32, &q32)?;
        e_m = e_m.max(relative(m32.as_slice(), m64.as_slice()));
        let t64 = urdyn::rnea(&model, &mut d64, &q, &qd, &qdd)?.clone();
        let t32 = urdyn::rnea(&single, &mut d32, &q32, &qd32, &qdd32)?.clone();
        e_tau = e_tau.max(relative(t32.as_slice(), t64.as_slice()));
        let tau: Vec<f64> = t32.iter().map(|&v| f64::from(v)).collect();
        let a64 = urdyn::aba(&model, &mut d64, &q, &qd, &tau)?.clone();
        let a32 = urdyn::aba(&single, &mut d32, &q32, &qd32, t32.as_slice())?;
        e_qdd = e_qdd.max(relative(a32.as_slice(), a64.as_slice()));
    }
    println!(
        "{path}{}: {states} states, max relative error of f32: M {e_m:.1e}, tau {e_tau:.1e}, qdd {e_qdd:.1e}",
        if floating_base {
            " (floating base)"
        } else {
            ""
        }
    );
    Ok(())
}
