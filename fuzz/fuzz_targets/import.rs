//! The URDF importer on arbitrary bytes: it returns a model or an error, never panics; on
//! whatever loads, every algorithm runs on the neutral state without panicking.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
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
    }
});
