//! The algorithms allocate nothing: a counting global allocator sees zero allocations across
//! every algorithm call once `Model` and `Data` exist.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};
use urdyn::{BuildOptions, Data, JacobianConvention};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Only the measuring thread counts: the test harness's own threads may allocate at any
    /// time (that once made this test fail on a loaded machine).
    static MEASURING: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if MEASURING.try_with(Cell::get).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn algorithms_do_not_allocate() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    // branched.urdf has a mimic joint, so forward dynamics takes the CRBA + Cholesky path too.
    for (file, floating) in [
        ("branched.urdf", false),
        ("branched.urdf", true),
        ("planar_3r.urdf", false),
    ] {
        let model = urdyn::model_from_file(
            dir.join(file),
            &BuildOptions {
                floating_base: floating,
                ..Default::default()
            },
        )
        .unwrap()
        .model;
        let mut data = Data::new(&model);
        let q = model.random_configuration(|| 0.37);
        let qd: Vec<f64> = (0..model.nv()).map(|k| 0.1 * k as f64 - 0.2).collect();
        let qdd: Vec<f64> = (0..model.nv()).map(|k| 0.3 - 0.05 * k as f64).collect();
        let mut q_next = vec![0.0; model.nq()];
        // The frame deepest in the tree (the last link frame), so every column loop runs.
        let frame = model.link_frames().last().map(|(i, _)| i).unwrap();
        assert!(
            model.frames()[frame].body > 1,
            "{file}: a frame deep in the tree"
        );
        let plane = urdyn::MotionPlane::of(&model).ok();
        let mut second = urdyn::RneaSecondOrder::new(&model).unwrap();
        // A contact of the deepest frame and, on the floating models, a weld of the root.
        let mut specs = vec![urdyn::ConstraintSpec::contact(
            &model.frames()[frame].name,
            urdyn::ConstraintKind::Point,
        )];
        if floating {
            specs.push(urdyn::ConstraintSpec::contact(
                model.root_link(),
                urdyn::ConstraintKind::Frame,
            ));
        }
        let set = urdyn::ConstraintSet::new(&model, &specs).unwrap();
        let mut cd = urdyn::ConstrainedDynamics::new(&model, &set);
        let damped = urdyn::ProximalSettings {
            mu: 1e-6,
            ..Default::default()
        };
        let mut v_next = vec![0.0; model.nv()];
        let mut stepper = urdyn::ContactStepper::new(
            &model,
            &[urdyn::ContactPoint {
                frame: model.frames()[frame].name.clone(),
                offset: urdyn::Vector3::zeros(),
            }],
            urdyn::Ground::horizontal(10.0),
            &[],
            urdyn::SteppingSettings::default(),
        )
        .unwrap();
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        MEASURING.with(|m| m.set(true));
        for _ in 0..3 {
            urdyn::forward_kinematics(&model, &mut data, &q).unwrap();
            urdyn::compute_joint_jacobians(&model, &mut data, &q).unwrap();
            for conv in [
                JacobianConvention::World,
                JacobianConvention::Local,
                JacobianConvention::WorldAligned,
            ] {
                urdyn::frame_jacobian(&model, &mut data, &q, frame, conv).unwrap();
                urdyn::compute_joint_jacobians(&model, &mut data, &q).unwrap();
                urdyn::frame_jacobian_from_joint_jacobians(&model, &mut data, frame, conv).unwrap();
            }
            urdyn::body_placements(&model, &mut data, &q).unwrap();
            urdyn::update_frame_placements(&model, &mut data).unwrap();
            urdyn::frame_placement(&model, &data, frame).unwrap();
            if let Some(plane) = &plane {
                urdyn::planar_jacobian(&model, &mut data, plane, &q, frame).unwrap();
            }
            urdyn::aba(&model, &mut data, &q, &qd, &qdd).unwrap();
            urdyn::rnea(&model, &mut data, &q, &qd, &qdd).unwrap();
            urdyn::nonlinear_effects(&model, &mut data, &q, &qd).unwrap();
            urdyn::gravity_torques(&model, &mut data, &q).unwrap();
            urdyn::mass_matrix(&model, &mut data, &q).unwrap();
            urdyn::coriolis_matrix(&model, &mut data, &q, &qd).unwrap();
            urdyn::forward_dynamics(&model, &mut data, &q, &qd, &qdd).unwrap();
            urdyn::kinetic_energy(&model, &mut data, &q, &qd).unwrap();
            urdyn::potential_energy(&model, &mut data, &q).unwrap();
            urdyn::rnea_derivatives(&model, &mut data, &q, &qd, &qdd).unwrap();
            urdyn::rnea_vjp(&model, &mut data, &q, &qd, &qdd, &qdd).unwrap();
            urdyn::gravity_derivatives(&model, &mut data, &q).unwrap();
            urdyn::mass_matrix_inverse(&model, &mut data, &q).unwrap();
            urdyn::aba_derivatives(&model, &mut data, &q, &qd, &qdd).unwrap();
            urdyn::center_of_mass(&model, &mut data, &q).unwrap();
            urdyn::center_of_mass_velocity(&model, &mut data, &q, &qd).unwrap();
            urdyn::jacobian_center_of_mass(&model, &mut data, &q).unwrap();
            urdyn::ccrba(&model, &mut data, &q, &qd).unwrap();
            for conv in [
                JacobianConvention::World,
                JacobianConvention::Local,
                JacobianConvention::WorldAligned,
            ] {
                urdyn::frame_velocity(&model, &mut data, &q, &qd, frame, conv).unwrap();
                urdyn::frame_acceleration(&model, &mut data, &q, &qd, &qdd, frame, conv).unwrap();
                urdyn::frame_classical_acceleration(&model, &mut data, &q, &qd, &qdd, frame, conv)
                    .unwrap();
                urdyn::frame_jacobian_time_variation(&model, &mut data, &q, &qd, frame, conv)
                    .unwrap();
            }
            urdyn::joint_torque_regressor(&model, &mut data, &q, &qd, &qdd).unwrap();
            urdyn::kinetic_energy_regressor(&model, &mut data, &q, &qd).unwrap();
            urdyn::potential_energy_regressor(&model, &mut data, &q).unwrap();
            second.compute(&model, &q, &qd, &qdd).unwrap();
            model.integrate(&q, &qd, 1e-3, &mut q_next).unwrap();
            // Damped: a planar model's 3-D contact has a redundant row.
            cd.forward(&model, &mut data, &set, &q, &qd, &qdd, &damped)
                .unwrap();
            cd.impulse(&model, &mut data, &set, &q, &qd, 0.5, &damped)
                .unwrap();
            stepper
                .step(&model, &mut data, &q, &qd, &qdd, &mut q_next, &mut v_next)
                .unwrap();
        }
        MEASURING.with(|m| m.set(false));
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(
            plane.is_some(),
            file.starts_with("planar"),
            "{file}: planar or not"
        );
        assert_eq!(
            after - before,
            0,
            "{file} (floating = {floating}): the algorithms allocated {} times",
            after - before
        );
    }
}

/// The batch path allocates nothing per call once its engine has made the workers' buffers
/// (one chunk, on the calling thread: the counter sees only this thread).
#[test]
fn batches_do_not_allocate() {
    use urdyn::batch::{BatchAlgorithm, BatchEngine, CHUNK_BLOCKS};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    for (file, floating) in [("branched.urdf", false), ("branched.urdf", true)] {
        let model = urdyn::model_from_file(
            dir.join(file),
            &BuildOptions {
                floating_base: floating,
                ..Default::default()
            },
        )
        .unwrap()
        .model;
        let engine = BatchEngine::new(&model);
        // One chunk (so no worker thread), not a multiple of the lane width.
        let n = CHUNK_BLOCKS * engine.lanes() - 1;
        let mut q = Vec::new();
        for k in 0..n {
            q.extend(model.random_configuration(|| (k as f64 * 0.137).fract()));
        }
        let v = vec![0.3; n * model.nv()];
        let frame = model.frames().len() - 1;
        for alg in [
            BatchAlgorithm::Rnea,
            BatchAlgorithm::Nle,
            BatchAlgorithm::Gravity,
            BatchAlgorithm::Crba,
            BatchAlgorithm::Aba,
            BatchAlgorithm::RneaDerivatives,
            BatchAlgorithm::RneaVjp,
            BatchAlgorithm::AbaDerivatives,
            BatchAlgorithm::Minv,
            BatchAlgorithm::FramePlacement { frame },
            BatchAlgorithm::FrameJacobian {
                frame,
                convention: JacobianConvention::Local,
            },
        ] {
            let inputs: Vec<&[f64]> = [&q[..], &v, &v, &v][..alg.inputs().len()].to_vec();
            let mut outs: Vec<Vec<f64>> = alg
                .outputs(&model)
                .iter()
                .map(|o| vec![0.0; o.1 * n])
                .collect();
            let mut views: Vec<&mut [f64]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
            engine.run(alg, n, &inputs, &mut views).unwrap(); // makes the worker's buffers
            ALLOCATIONS.store(0, Ordering::SeqCst);
            MEASURING.with(|m| m.set(true));
            let r = engine.run(alg, n, &inputs, &mut views);
            MEASURING.with(|m| m.set(false));
            r.unwrap();
            assert_eq!(ALLOCATIONS.load(Ordering::SeqCst), 0, "{file} {alg:?}");
        }
    }
}
