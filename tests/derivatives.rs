//! Derivatives, M⁻¹, centre of mass, centroidal momentum and frame motion against
//! independent computations: central finite differences in the tangent space (`q ⊕ δ`),
//! `M⁻¹ M = 1`, the COM from the per-link masses of the URDF, momenta
//! summed body by body. Random trees with floating bases, planar, helical and mimic joints,
//! and the shipped robots.

mod common;

use common::{Rng, options, random_tree};
use nalgebra::{DMatrix, DVector, Vector3};
use urdyn::{BuildOptions, Data, JacobianConvention, MimicMode, Model};

/// `q ⊕ t·dir` (dir in velocity space).
fn step(model: &Model, q: &[f64], dir: &[f64], t: f64) -> Vec<f64> {
    let mut out = vec![0.0; model.nq()];
    model.integrate(q, dir, t, &mut out).unwrap();
    out
}

fn unit(n: usize, k: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[k] = 1.0;
    e
}

/// Central difference of a vector function along q ⊕ h e_k, column by column.
fn fd_q(model: &Model, q: &[f64], f: &mut dyn FnMut(&[f64]) -> DVector<f64>) -> DMatrix<f64> {
    let n = model.nv();
    let h = 1e-6;
    let m = f(q).len();
    let mut out = DMatrix::zeros(m, n);
    for k in 0..n {
        let e = unit(n, k);
        let d = (f(&step(model, q, &e, h)) - f(&step(model, q, &e, -h))) / (2.0 * h);
        out.set_column(k, &d);
    }
    out
}

fn fd_v(n: usize, v: &[f64], f: &mut dyn FnMut(&[f64]) -> DVector<f64>) -> DMatrix<f64> {
    let h = 1e-6;
    let m = f(v).len();
    let mut out = DMatrix::zeros(m, n);
    for k in 0..n {
        let (mut p, mut mm) = (v.to_vec(), v.to_vec());
        p[k] += h;
        mm[k] -= h;
        out.set_column(k, &((f(&p) - f(&mm)) / (2.0 * h)));
    }
    out
}

fn close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>, rtol: f64) {
    let scale = 1.0 + want.abs().max();
    let err = (got - want).abs().max();
    assert!(
        err <= rtol * scale,
        "{what}: error {err:e} (scale {scale:e})\ngot {got}\nwant {want}"
    );
}

fn col(x: &DVector<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(x.len(), 1, x.as_slice())
}

fn dv(x: &DVector<f64>) -> DVector<f64> {
    x.clone()
}

fn check(model: &Model, rng: &mut Rng) {
    let n = model.nv();
    if n == 0 {
        return; // only fixed joints: nothing to differentiate (and no eigenvalue of M)
    }
    let mut data = Data::new(model);
    let q = model.random_configuration(|| rng.next_f64());
    let v = rng.vector(n, 1.0);
    let a = rng.vector(n, 1.0);
    let tau = rng.vector(n, 1.0);
    // RNEA derivatives.
    let (dq, dvv) = urdyn::rnea_derivatives(model, &mut data, &q, &v, &a).unwrap();
    let (dq, dvv) = (dq.clone(), dvv.clone());
    let mut d2 = Data::new(model);
    let fq = fd_q(model, &q, &mut |x| {
        dv(urdyn::rnea(model, &mut d2, x, &v, &a).unwrap())
    });
    close("dtau/dq", &dq, &fq, 1e-6);
    let fv = fd_v(n, &v, &mut |x| {
        dv(urdyn::rnea(model, &mut d2, &q, x, &a).unwrap())
    });
    close("dtau/dqd", &dvv, &fv, 1e-6);
    // The O(n) vector–Jacobian product: against the full Jacobians (already checked above) and
    // M, and against central differences of τ̄ᵀ RNEA itself.
    let tau_bar = rng.vector(n, 1.0);
    let (jq, jv, ja) = urdyn::rnea_vjp(model, &mut data, &q, &v, &a, &tau_bar).unwrap();
    let (jq, jv, ja) = (col(jq), col(jv), col(ja));
    let tb = DMatrix::from_column_slice(n, 1, &tau_bar);
    close("vjp dq vs dtau/dq", &jq, &(dq.transpose() * &tb), 1e-12);
    close("vjp dqd vs dtau/dqd", &jv, &(dvv.transpose() * &tb), 1e-12);
    let mm = urdyn::mass_matrix(model, &mut d2, &q).unwrap().clone();
    close("vjp dqdd vs M", &ja, &(&mm * &tb), 1e-12);
    let weighted = |tau: &DVector<f64>| {
        DVector::from_element(1, tau.dot(&DVector::from_column_slice(&tau_bar)))
    };
    let fq = fd_q(model, &q, &mut |x| {
        weighted(urdyn::rnea(model, &mut d2, x, &v, &a).unwrap())
    });
    close("vjp dq vs differences", &jq, &fq.transpose(), 1e-6);
    let fa = fd_v(n, &a, &mut |x| {
        weighted(urdyn::rnea(model, &mut d2, &q, &v, x).unwrap())
    });
    close("vjp dqdd vs differences", &ja, &fa.transpose(), 1e-6);
    let dg = urdyn::gravity_derivatives(model, &mut data, &q)
        .unwrap()
        .clone();
    let fg = fd_q(model, &q, &mut |x| {
        dv(urdyn::gravity_torques(model, &mut d2, x).unwrap())
    });
    close("dg/dq", &dg, &fg, 1e-6);
    // M⁻¹ M = 1.
    let m = urdyn::mass_matrix(model, &mut d2, &q).unwrap().clone();
    match urdyn::mass_matrix_inverse(model, &mut data, &q) {
        Ok(minv) => {
            let cond = m.clone().symmetric_eigenvalues();
            let (lo, hi) = (cond.min(), cond.max());
            if lo > 1e-8 * hi {
                close(
                    "Minv M",
                    &(minv * &m),
                    &DMatrix::identity(n, n),
                    1e-9 * hi / lo,
                );
            }
        }
        Err(e) => panic!("{e}"),
    }
    // ABA derivatives.
    if let Ok((aq, av, minv)) = urdyn::aba_derivatives(model, &mut data, &q, &v, &tau) {
        let (aq, av, minv) = (aq.clone(), av.clone(), minv.clone());
        let faq = fd_q(model, &q, &mut |x| {
            dv(urdyn::forward_dynamics(model, &mut d2, x, &v, &tau).unwrap())
        });
        let fav = fd_v(n, &v, &mut |x| {
            dv(urdyn::forward_dynamics(model, &mut d2, &q, x, &tau).unwrap())
        });
        let ft = fd_v(n, &tau, &mut |x| {
            dv(urdyn::forward_dynamics(model, &mut d2, &q, &v, x).unwrap())
        });
        let cond = m.symmetric_eigenvalues();
        let rel = 1e-6 * (cond.max() / cond.min()).max(1.0).sqrt();
        close("dqdd/dq", &aq, &faq, rel);
        close("dqdd/dqd", &av, &fav, rel);
        close("dqdd/dtau = Minv", &minv, &ft, rel);
    }
    // Centre of mass: from the per-link masses of the links the joints move.
    if model.inertias()[1..].iter().map(|i| i.mass).sum::<f64>() > 0.0 {
        urdyn::forward_kinematics(model, &mut d2, &q).unwrap();
        let (mut mass, mut h) = (0.0, Vector3::zeros());
        for (f, frame) in model.link_frames() {
            if let (Some(i), true) = (frame.inertia, frame.body != 0) {
                let x = d2.world_x_frame()[f];
                mass += i.mass;
                h += x.rotation * i.first_moment + x.translation * i.mass;
            }
        }
        let c = *urdyn::center_of_mass(model, &mut data, &q).unwrap();
        assert!(
            (c - h / mass).norm() <= 1e-10 * (1.0 + c.norm()),
            "com {c} vs {}",
            h / mass
        );
        let jc = urdyn::jacobian_center_of_mass(model, &mut data, &q)
            .unwrap()
            .clone();
        assert!((data.com() - c).norm() <= 1e-10 * (1.0 + c.norm()));
        let fjc = fd_q(model, &q, &mut |x| {
            let c = urdyn::center_of_mass(model, &mut d2, x).unwrap();
            DVector::from_column_slice(c.as_slice())
        });
        close(
            "J_com",
            &DMatrix::from_iterator(3, n, jc.iter().copied()),
            &fjc,
            1e-6,
        );
        let (_, cdot) = urdyn::center_of_mass_velocity(model, &mut data, &q, &v).unwrap();
        let jv = &jc * DVector::from_column_slice(&v);
        assert!((cdot - Vector3::new(jv[0], jv[1], jv[2])).norm() <= 1e-10 * (1.0 + cdot.norm()));
        // Centroidal momentum against body momenta summed in the world and moved to the COM.
        let (ag, hg) = urdyn::ccrba(model, &mut data, &q, &v).unwrap();
        let (ag, hg) = (ag.clone(), *hg);
        urdyn::kinetic_energy(model, &mut d2, &q, &v).unwrap(); // body velocities
        urdyn::forward_kinematics(model, &mut d2, &q).unwrap();
        let (mut p, mut l) = (Vector3::zeros(), Vector3::zeros());
        for b in 1..model.nbodies() {
            let f = d2.world_x_body()[b].act_force(&model.inertias()[b].apply(&d2.v()[b]));
            p += f.linear;
            l += f.angular;
        }
        let l_c = l - c.cross(&p);
        let want = nalgebra::Vector6::new(p.x, p.y, p.z, l_c.x, l_c.y, l_c.z);
        assert!(
            (hg - want).norm() <= 1e-9 * (1.0 + want.norm()),
            "hg {hg} vs {want}"
        );
        let agv = &ag * DVector::from_column_slice(&v);
        assert!(
            (DVector::from_column_slice(hg.as_slice()) - agv).norm() <= 1e-10 * (1.0 + hg.norm())
        );
        let lin = ag.rows(0, 3).clone_owned();
        close(
            "A_g linear = m J_c",
            &DMatrix::from_iterator(3, n, lin.iter().copied()),
            &(DMatrix::from_iterator(3, n, jc.iter().copied()) * mass),
            1e-10,
        );
    }
    // Frame velocity, acceleration, classical acceleration and J̇ against differences of J.
    let frame = model.frames().len() - 1;
    let h = 1e-6;
    for conv in [
        JacobianConvention::World,
        JacobianConvention::Local,
        JacobianConvention::WorldAligned,
    ] {
        let mut jac = |x: &[f64]| {
            let j = urdyn::frame_jacobian(model, &mut d2, x, frame, conv).unwrap();
            DMatrix::from_iterator(6, n, j.iter().copied())
        };
        let j0 = jac(&q);
        let vel = urdyn::frame_velocity(model, &mut data, &q, &v, frame, conv).unwrap();
        let jv = &j0 * DVector::from_column_slice(&v);
        assert!(
            (vel.to_vector() - nalgebra::Vector6::from_column_slice(jv.as_slice())).norm()
                <= 1e-10 * (1.0 + jv.norm())
        );
        let (jp, jm) = (jac(&step(model, &q, &v, h)), jac(&step(model, &q, &v, -h)));
        let jdot_fd = (&jp - &jm) / (2.0 * h);
        let jdot =
            urdyn::frame_jacobian_time_variation(model, &mut data, &q, &v, frame, conv).unwrap();
        close(
            &format!("Jdot {conv:?}"),
            &DMatrix::from_iterator(6, n, jdot.iter().copied()),
            &jdot_fd,
            1e-6,
        );
        // d/dt (J q̇) along q̇ = v, q̈ = a.
        let vp: Vec<f64> = v.iter().zip(&a).map(|(x, y)| x + h * y).collect();
        let vm: Vec<f64> = v.iter().zip(&a).map(|(x, y)| x - h * y).collect();
        let dvel = (&jp * DVector::from_column_slice(&vp) - &jm * DVector::from_column_slice(&vm))
            / (2.0 * h);
        let dvel = nalgebra::Vector6::from_column_slice(dvel.as_slice());
        match conv {
            JacobianConvention::WorldAligned => {
                let ca =
                    urdyn::frame_classical_acceleration(model, &mut data, &q, &v, &a, frame, conv)
                        .unwrap();
                assert!(
                    (ca.to_vector() - dvel).norm() <= 1e-6 * (1.0 + dvel.norm()),
                    "classical {conv:?}"
                );
            }
            _ => {
                let acc =
                    urdyn::frame_acceleration(model, &mut data, &q, &v, &a, frame, conv).unwrap();
                assert!(
                    (acc.to_vector() - dvel).norm() <= 1e-6 * (1.0 + dvel.norm()),
                    "acceleration {conv:?}: {} vs {dvel}",
                    acc.to_vector()
                );
            }
        }
    }
}

#[test]
fn random_trees_match_finite_differences() {
    let mut rng = Rng(2026);
    for k in 0..80 {
        let floating = k % 2 == 1;
        let mimic = k % 3 == 0;
        let builder = random_tree(&mut rng, 1 + k % 8, mimic, !floating);
        let model = builder.build(&options(floating)).unwrap();
        check(&model, &mut rng);
    }
}

#[test]
fn shipped_robots_match_finite_differences() {
    let mut rng = Rng(17);
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots");
    for name in ["branched.urdf", "planar_2r.urdf", "planar_3r.urdf"] {
        for floating in [false, true] {
            if floating && name.starts_with("planar") {
                continue; // singular on a floating base (see identities.rs)
            }
            for mimic in [MimicMode::Follow, MimicMode::Independent] {
                let opts = BuildOptions {
                    floating_base: floating,
                    mimic,
                    ..Default::default()
                };
                let model = urdyn::model_from_file(dir.join(name), &opts).unwrap().model;
                check(&model, &mut rng);
            }
        }
    }
}

/// `chart_jacobian` against central differences of `difference` in the coordinates of `q`,
/// and the chain rule it exists for: `∂τ/∂δ · T` equals the central difference of RNEA in the
/// coordinates (quaternion components moved one by one, off the unit sphere by 1e-6).
#[test]
fn chart_jacobian_turns_tangent_derivatives_into_coordinate_derivatives() {
    let mut rng = Rng(31);
    for k in 0..40 {
        let floating = k % 2 == 0;
        let builder = random_tree(&mut rng, 1 + k % 6, k % 3 == 0, !floating);
        let model = builder.build(&options(floating)).unwrap();
        let (nq, nv) = (model.nq(), model.nv());
        let q = model.random_configuration(|| rng.next_f64());
        let v = rng.vector(nv, 1.0);
        let a = rng.vector(nv, 1.0);
        let mut t = vec![0.0; nv * nq];
        model.chart_jacobian(&q, &mut t).unwrap();
        let t = DMatrix::from_row_slice(nv, nq, &t);
        let h = 1e-6;
        let shifted = |c: usize, s: f64| {
            let mut x = q.clone();
            x[c] += s;
            x
        };
        let mut fd_t = DMatrix::zeros(nv, nq);
        let mut fd_tau = DMatrix::zeros(nv, nq);
        let mut data = Data::new(&model);
        for c in 0..nq {
            let (p, m) = (shifted(c, h), shifted(c, -h));
            let (mut dp, mut dm) = (vec![0.0; nv], vec![0.0; nv]);
            model.difference(&q, &p, &mut dp).unwrap();
            model.difference(&q, &m, &mut dm).unwrap();
            fd_t.set_column(
                c,
                &((DVector::from_vec(dp) - DVector::from_vec(dm)) / (2.0 * h)),
            );
            let tp = urdyn::rnea(&model, &mut data, &p, &v, &a).unwrap().clone();
            let tm = urdyn::rnea(&model, &mut data, &m, &v, &a).unwrap().clone();
            fd_tau.set_column(c, &((tp - tm) / (2.0 * h)));
        }
        close(&format!("tree {k}: chart Jacobian"), &t, &fd_t, 1e-7);
        let (dq, _) = urdyn::rnea_derivatives(&model, &mut data, &q, &v, &a).unwrap();
        let chained = dq * &t;
        close(
            &format!("tree {k}: dtau/dq in coordinates"),
            &chained,
            &fd_tau,
            1e-6,
        );
    }
}
