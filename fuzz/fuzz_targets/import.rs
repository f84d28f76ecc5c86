//! The URDF importer (and the shapes reader of `urdyn view`) on arbitrary bytes: it returns a
//! model or an error, never panics; on whatever loads, every algorithm runs on the neutral
//! state without panicking.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // The shapes, as `urdyn view` reads them: a result or an error, never a panic.
    let _ = urdyn::geometry::geometry_from_str(text);
    for floating_base in [false, true] {
        let options = urdyn::BuildOptions {
            floating_base,
            ..Default::default()
        };
        let Ok(import) = urdyn::model_from_str(text, &options) else {
            continue;
        };
        let _ = import.report.to_string();
        let _ = urdyn::lint(&import.model);
        let m = &import.model;
        if m.nv() > 200 {
            continue;
        }
        let mut d = urdyn::Data::new(m);
        let q = m.neutral_configuration();
        let v = vec![0.1; m.nv()];
        let _ = urdyn::forward_kinematics(m, &mut d, &q);
        let _ = urdyn::mass_matrix(m, &mut d, &q);
        let _ = urdyn::coriolis_matrix(m, &mut d, &q, &v);
        let _ = urdyn::rnea(m, &mut d, &q, &v, &v);
        let _ = urdyn::forward_dynamics(m, &mut d, &q, &v, &v);
        for f in 0..m.frames().len() {
            let _ = urdyn::frame_jacobian(m, &mut d, &q, f, urdyn::JacobianConvention::World);
        }
        if let Ok(plane) = urdyn::MotionPlane::of(m) {
            let _ = urdyn::planar_jacobian(m, &mut d, &plane, &q, 0);
        }
        // The derivatives, M⁻¹, the centre of mass, the centroidal momentum and the frame
        // motion quantities.
        let _ = urdyn::rnea_derivatives(m, &mut d, &q, &v, &v);
        let _ = urdyn::gravity_derivatives(m, &mut d, &q);
        let _ = urdyn::aba_derivatives(m, &mut d, &q, &v, &v);
        let _ = urdyn::mass_matrix_inverse(m, &mut d, &q);
        let _ = urdyn::center_of_mass(m, &mut d, &q);
        let _ = urdyn::center_of_mass_velocity(m, &mut d, &q, &v);
        let _ = urdyn::jacobian_center_of_mass(m, &mut d, &q);
        let _ = urdyn::ccrba(m, &mut d, &q, &v);
        let _ = urdyn::kinetic_energy(m, &mut d, &q, &v);
        let _ = urdyn::potential_energy(m, &mut d, &q);
        for f in 0..m.frames().len().min(8) {
            for c in [
                urdyn::JacobianConvention::World,
                urdyn::JacobianConvention::Local,
                urdyn::JacobianConvention::WorldAligned,
            ] {
                let _ = urdyn::frame_velocity(m, &mut d, &q, &v, f, c);
                let _ = urdyn::frame_acceleration(m, &mut d, &q, &v, &v, f, c);
                let _ = urdyn::frame_classical_acceleration(m, &mut d, &q, &v, &v, f, c);
                let _ = urdyn::frame_jacobian_time_variation(m, &mut d, &q, &v, f, c);
            }
        }
        // A random state too (within the sampling window of wide limits).
        let mut seed = urdyn::SplitMix64(data.len() as u64);
        let qr = m.random_configuration(|| seed.next_f64());
        let _ = urdyn::mass_matrix(m, &mut d, &qr);
        let _ = urdyn::rnea_derivatives(m, &mut d, &qr, &v, &v);
    }
});
