//! Forward dynamics `q̈ = FD(q, q̇, τ)`, the solution of `M(q) q̈ + h(q, q̇) = τ`.
//!
//! [`aba`] is Featherstone's articulated-body algorithm, O(n), with every body's quantities
//! in **world axes about the body's own origin** `pᵢ` (as CRBA's; see
//! `place_body_with_offset`): moving a quantity from a body to its parent is then a
//! translation by the offset `dᵢ = pᵢ − p_λ` alone (formed from the joint's placement, so
//! nothing depends on where the robot is), never a rotation — the 6 × 6 congruence of the
//! articulated inertia is `Xᵀ Iᵃ X` with `X = [[1, −[d]], [0, 1]]` (54 multiplications, where
//! a body-frame ABA rotates and translates, ~200).
//! Pass 1 `vᵢ = v_λ(at pᵢ) + Sᵢq̇ᵢ`, `cᵢ = vᵢ ×ₘ Sᵢq̇ᵢ (+ Ṡᵢq̇ᵢ)`, `Iᴬᵢ = Iᵢ`, `pᴬᵢ = vᵢ ×* Iᵢvᵢ`;
//! pass 2 (leaves to root) `Uᵢ = IᴬᵢSᵢ`, `Dᵢ = SᵢᵀUᵢ`, `uᵢ = τᵢ − Sᵢᵀpᴬᵢ`,
//! `Iᵃ = Iᴬᵢ − UᵢDᵢ⁻¹Uᵢᵀ`, `pᵃ = pᴬᵢ + Iᵃcᵢ + UᵢDᵢ⁻¹uᵢ`, `Iᴬ_λ += Xᵀ Iᵃ X`,
//! `pᴬ_λ += [f; n + dᵢ × f]`;
//! pass 3 (root to leaves, `a₀ = [−g; 0]`) `a′ = a_λ(at pᵢ) + cᵢ`, `q̈ᵢ = Dᵢ⁻¹(uᵢ − Uᵢᵀa′)`,
//! `aᵢ = a′ + Sᵢq̈ᵢ`. 1-DoF joints take their step here with world-axes columns; the other
//! kinds (free, spherical, planar, …) take their own (`JointModel::aba_backward`,
//! `aba_forward`) in their child frame, rotated there and back. One singularity rule for all:
//! [`PIVOT_TOLERANCE`].
//!
//! [`forward_dynamics`] uses ABA, except for models with mimic joints in reduced coordinates
//! (a mimic coupling is a constraint ABA's recursion cannot absorb): there it solves
//! `M q̈ = τ − h` by a Cholesky factorization (faer) of the CRBA mass matrix.

use crate::Data;
use crate::crba::{crba, require_dense};
use crate::kinematics::{block3, place_body_with_offset, shifted, skew_times, times_skew};
use crate::rnea::{Generalized, rnea_core};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Vector3, Vector6};
use urdyn_model::internals::{backward_one, columns_times, forward_one, pivot_scale, regular};
use urdyn_model::{DynamicsError, JointModel, Model};
use urdyn_spatial::{Force, Motion, Real, Transform};

pub use urdyn_model::joint::PIVOT_TOLERANCE;

/// Forward dynamics `q̈` (length nv) for `τ` (length nv), written to and returned as
/// `data.qdd()`. Uses [`aba`], or CRBA + Cholesky when the model has mimic joints (then
/// `data.mass_matrix()` and `data.nle()` hold `M` and `h` at this state).
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // Released from horizontal, the point mass falls: q̈ = −g/L·(−1) about +y … = +9.81 rad/s².
/// let qdd = urdyn_algorithms::forward_dynamics(&model, &mut data, &[0.0], &[0.0], &[0.0]).unwrap();
/// assert!((qdd[0] - 9.81).abs() < 1e-12);
/// ```
pub fn forward_dynamics<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<&'d DVector<S>, DynamicsError> {
    if model.mimic().is_identity() {
        return aba(model, data, q, qd, tau);
    }
    check(model, data, q, qd, tau)?;
    require_dense(data)?;
    crba(model, data, q);
    crate::tree::on_tree(model, data, q, Some(qd), None, |data, q, qd, _| {
        rnea_core(model, data, q, qd, &[], Generalized::Nle)
    });
    let nv = model.nv();
    let Data {
        mass_matrix,
        nle,
        cholesky,
        qdd,
        ..
    } = data;
    for c in 0..nv {
        for r in 0..nv {
            cholesky.factor[(r, c)] = mass_matrix[(r, c)];
        }
        cholesky.rhs[c] = tau[c] - nle[c];
    }
    let res = crate::dense::cholesky_in_place(&mut cholesky.factor, &mut cholesky.stack);
    let joint_of = |index: usize| {
        model
            .coordinate_bodies()
            .iter()
            .map(|&b| &model.joints()[b])
            .find(|j| index >= j.idx_v() && index < j.idx_v() + j.nv())
            .map_or_else(|| format!("#{index}"), |j| j.name().to_string())
    };
    // The pivot at column k: M_kk minus the squares of the factor's row k so far.
    let pivot_at = |factor: &DMatrix<S>, k: usize| {
        (mass_matrix[(k, k)] - (0..k).map(|j| factor[(k, j)] * factor[(k, j)]).sum::<S>()).re()
    };
    if let Err(index) = res {
        return Err(DynamicsError::Singular {
            joint: joint_of(index),
            pivot: pivot_at(&cholesky.factor, index),
        });
    }
    for k in 0..nv {
        let lkk = cholesky.factor[(k, k)];
        if !regular(lkk * lkk, mass_matrix[(k, k)]) {
            return Err(DynamicsError::Singular {
                joint: joint_of(k),
                pivot: (lkk * lkk).re(),
            });
        }
    }
    crate::dense::cholesky_solve_in_place(
        &cholesky.factor,
        cholesky.rhs.as_mut_slice(),
        1,
        &mut cholesky.stack,
    );
    for r in 0..nv {
        qdd[r] = cholesky.rhs[r];
    }
    Ok(&data.qdd)
}

/// [`forward_dynamics`] of a model with mimic joints, for the batch kernels (`crate::batch`),
/// inlined into them (compiled for wider instruction sets than the rest): the same body, with
/// the mimic map applied by [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a
/// closure. Only the mimic branch of [`aba_inline`] calls it; a model without mimic joints,
/// which `forward_dynamics` hands to [`aba`], never comes here.
#[cfg_attr(not(debug_assertions), inline(always))]
fn forward_dynamics_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<&'d DVector<S>, DynamicsError> {
    debug_assert!(!model.mimic().is_identity());
    check(model, data, q, qd, tau)?;
    require_dense(data)?;
    crba(model, data, q);
    crate::tree::on_tree_inlined!(model, data, q, Some(qd), None, |data, q, qd, _| {
        rnea_core(model, data, q, qd, &[], Generalized::Nle)
    });
    let nv = model.nv();
    let Data {
        mass_matrix,
        nle,
        cholesky,
        qdd,
        ..
    } = data;
    for c in 0..nv {
        for r in 0..nv {
            cholesky.factor[(r, c)] = mass_matrix[(r, c)];
        }
        cholesky.rhs[c] = tau[c] - nle[c];
    }
    let res = crate::dense::cholesky_in_place(&mut cholesky.factor, &mut cholesky.stack);
    let joint_of = |index: usize| {
        model
            .coordinate_bodies()
            .iter()
            .map(|&b| &model.joints()[b])
            .find(|j| index >= j.idx_v() && index < j.idx_v() + j.nv())
            .map_or_else(|| format!("#{index}"), |j| j.name().to_string())
    };
    // The pivot at column k: M_kk minus the squares of the factor's row k so far.
    let pivot_at = |factor: &DMatrix<S>, k: usize| {
        (mass_matrix[(k, k)] - (0..k).map(|j| factor[(k, j)] * factor[(k, j)]).sum::<S>()).re()
    };
    if let Err(index) = res {
        return Err(DynamicsError::Singular {
            joint: joint_of(index),
            pivot: pivot_at(&cholesky.factor, index),
        });
    }
    for k in 0..nv {
        let lkk = cholesky.factor[(k, k)];
        if !regular(lkk * lkk, mass_matrix[(k, k)]) {
            return Err(DynamicsError::Singular {
                joint: joint_of(k),
                pivot: (lkk * lkk).re(),
            });
        }
    }
    crate::dense::cholesky_solve_in_place(
        &cholesky.factor,
        cholesky.rhs.as_mut_slice(),
        1,
        &mut cholesky.stack,
    );
    for r in 0..nv {
        qdd[r] = cholesky.rhs[r];
    }
    Ok(&data.qdd)
}

#[cfg_attr(not(debug_assertions), inline(always))]
fn check<S: Real>(
    model: &Model<S>,
    data: &Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<(), DynamicsError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("tau", tau)?;
    Ok(())
}

/// The articulated-body algorithm (see the module documentation). Returns `data.qdd()`.
/// Fails with [`DynamicsError::Singular`] when a joint sees no inertia (e.g. a massless leaf
/// link). For models with mimic joints in reduced coordinates, which ABA's recursion cannot
/// absorb, it hands over to [`forward_dynamics`] (CRBA + Cholesky). Also fills the world body
/// placements (`data.world_x_body()`).
pub fn aba<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<&'d DVector<S>, DynamicsError> {
    check(model, data, q, qd, tau)?;
    if !model.mimic().is_identity() {
        return forward_dynamics(model, data, q, qd, tau);
    }
    aba_forward_pass(model, data, q, qd);
    aba_backward_pass(model, data, tau)?;
    aba_acceleration_pass(model, data);
    Ok(&data.qdd)
}

/// [`aba`] for the batch kernels (`crate::batch`), inlined into them (compiled for
/// wider instruction sets than the rest): the same body, with the mimic map applied by
/// [`on_tree_inlined!`](crate::tree::on_tree_inlined) instead of a closure.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn aba_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> Result<&'d DVector<S>, DynamicsError> {
    check(model, data, q, qd, tau)?;
    if !model.mimic().is_identity() {
        return forward_dynamics_inline(model, data, q, qd, tau);
    }
    aba_forward_pass(model, data, q, qd);
    aba_backward_pass(model, data, tau)?;
    aba_acceleration_pass(model, data);
    Ok(&data.qdd)
}

/// Pass 1 (root to leaves), world axes at each body's origin: `⁰R_i`, the offset `dᵢ`,
/// `vᵢ = v_λ(at pᵢ) + Sᵢq̇ᵢ`, `cᵢ`, `Iᴬᵢ = Iᵢ`, `pᴬᵢ = vᵢ ×* Iᵢvᵢ`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn aba_forward_pass<S: Real>(model: &Model<S>, data: &mut Data<S>, q: &[S], qd: &[S]) {
    let joints = model.joints();
    data.world_x_body[0] = Transform::identity();
    data.aba.velocity[0] = Motion::zero();
    for i in 1..model.nbodies() {
        let (axes, d) = place_body_with_offset(model, data, i, q);
        let r = &axes.rotation;
        let joint = &joints[i];
        let kind = joint.kind();
        let ws = &mut data.aba;
        let qdi = joint.v_of(qd);
        let vj = if joint.nv() == 1 {
            let s = kind.column_rotated(0, r);
            ws.axis[i] = s;
            s * qdi[0]
        } else {
            rotated_motion(r, &kind.motion(qdi))
        };
        let v = shifted(&ws.velocity[model.parents()[i]], &d) + vj;
        let mut c = v.cross(&vj);
        if kind.has_bias() {
            c += rotated_motion(r, &kind.bias(joint.q_of(q), qdi));
        }
        let inertia = model.inertias()[i].rotated(r);
        ws.velocity[i] = v;
        ws.offsets[i] = d;
        ws.bias_acceleration[i] = c;
        ws.articulated_inertia[i] = inertia.matrix();
        ws.bias_force[i] = v.cross_force(&inertia.apply(&v));
    }
}

/// Pass 2 (leaves to root): each joint's step, then `Iᵃ`, `pᵃ` taken to the parent's origin
/// (`Iᴬ_λ += Xᵀ Iᵃ X`, `pᴬ_λ += [f; n + d × f]`: a translation only, the axes are shared).
#[cfg_attr(not(debug_assertions), inline(always))]
fn aba_backward_pass<S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    tau: &[S],
) -> Result<(), DynamicsError> {
    let joints = model.joints();
    let crate::data::AbaWorkspace {
        articulated_inertia,
        bias_force,
        bias_acceleration,
        steps,
        axis,
        offsets,
        ..
    } = &mut data.aba;
    for i in (1..model.nbodies()).rev() {
        let joint = &joints[i];
        let p = model.parents()[i];
        let singular = |pivot| DynamicsError::Singular {
            joint: joint.name().to_string(),
            pivot,
        };
        let (ia, pa, c) = (
            &articulated_inertia[i],
            &bias_force[i],
            &bias_acceleration[i],
        );
        let up = if joint.nv() == 1 {
            one_dof_step(
                ia,
                pa,
                c,
                &axis[i],
                joint.v_of(tau)[0],
                &mut steps[i],
                p != 0,
            )
            .map_err(singular)?
        } else {
            // The joint's own step in its child frame (`R = ⁰R_i`), the result back in world
            // axes.
            let r = data.world_x_body[i].rotation;
            let to_child = Transform::new(r.transpose(), nalgebra::Vector3::zeros());
            let to_world = Transform::new(r, nalgebra::Vector3::zeros());
            joint
                .kind()
                .aba_backward(
                    &to_child.act_symmetric_inertia_matrix(ia),
                    &to_child.act_force(pa),
                    &rotated_motion(&to_child.rotation, c),
                    joint.v_of(tau),
                    &mut steps[i],
                    p != 0,
                )
                .map_err(singular)?
                .map(|(iam, pam)| {
                    (
                        to_world.act_symmetric_inertia_matrix(&iam),
                        to_world.act_force(&Force::from_vector(&pam)).to_vector(),
                    )
                })
        };
        if let Some((iam, pam)) = up {
            let d = &offsets[i];
            add_moved_symmetric(&iam, d, &mut articulated_inertia[p]);
            let f = Force::from_vector(&pam);
            bias_force[p] += Force::new(f.linear, f.angular + d.cross(&f.linear));
        }
    }
    Ok(())
}

/// Pass 3 (root to leaves, `a₀ = [−g; 0]`): `a′ = a_λ(at pᵢ) + cᵢ`, `q̈ᵢ = Dᵢ⁻¹(uᵢ − Uᵢᵀa′)`,
/// `aᵢ = a′ + Sᵢq̈ᵢ`.
#[cfg_attr(not(debug_assertions), inline(always))]
fn aba_acceleration_pass<S: Real>(model: &Model<S>, data: &mut Data<S>) {
    let joints = model.joints();
    let ws = &mut data.aba;
    ws.acceleration[0] = Motion::new(-model.gravity(), nalgebra::Vector3::zeros());
    for i in 1..model.nbodies() {
        let joint = &joints[i];
        let a =
            shifted(&ws.acceleration[model.parents()[i]], &ws.offsets[i]) + ws.bias_acceleration[i];
        let k = joint.idx_v_tree();
        let out = &mut data.qdd.as_mut_slice()[k..k + joint.nv()];
        let step = &ws.steps[i];
        ws.acceleration[i] = if joint.nv() == 1 {
            forward_one(ws.axis[i], step, &a, out)
        } else {
            let r = data.world_x_body[i].rotation;
            let child = joint
                .kind()
                .aba_forward(step, &rotated_motion(&r.transpose(), &a), out);
            rotated_motion(&r, &child)
        };
    }
}

/// The 1-DoF step with world axes: `U = Iᴬs` — a column with an exactly zero half (revolute,
/// prismatic) takes the other half's products only — and its pivot scale, then the joint
/// models' own 1-DoF step (`backward_one`: `D = sᵀU` by the rule of [`PIVOT_TOLERANCE`],
/// `u = τ − sᵀpᴬ`, `Iᵃ`, `pᵃ`).
#[cfg_attr(not(debug_assertions), inline(always))]
fn one_dof_step<S: Real>(
    ia: &Matrix6<S>,
    pa: &Force<S>,
    c: &Motion<S>,
    s: &Motion<S>,
    tau: S,
    step: &mut urdyn_model::joint::ArticulatedStep<S>,
    to_parent: bool,
) -> Result<urdyn_model::joint::ToParent<S>, f64> {
    let zero = Vector3::zeros();
    let sv = s.to_vector();
    let (w, l) = (&s.angular, &s.linear);
    let u: Vector6<S> = if s.linear == zero {
        columns_times(ia, 3, &[w[0], w[1], w[2]])
    } else if s.angular == zero {
        columns_times(ia, 0, &[l[0], l[1], l[2]])
    } else {
        columns_times(ia, 0, &[l[0], l[1], l[2], w[0], w[1], w[2]])
    };
    let scale = pivot_scale(ia, &sv);
    backward_one(&sv, u, scale, s.dot(pa), ia, pa, c, tau, step, to_parent)
}

/// `R m`: a motion in rotated axes, same point.
#[cfg_attr(not(debug_assertions), inline(always))]
fn rotated_motion<S: Real>(r: &Matrix3<S>, m: &Motion<S>) -> Motion<S> {
    Motion::new(r * m.linear, r * m.angular)
}

/// `out += Xᵀ B X` for a **symmetric** force-from-motion matrix `B` given about a point and
/// taken about the point `d` behind it (`X = [[1, −[d]], [0, 1]]`, axes unchanged): with
/// `B = [[A, P], [Pᵀ, D]]`, `E = P − A[d]`, the result is
/// `[[A, E], [Eᵀ, D + [d]P + ([d]P)ᵀ − [d]A[d]]]` (54 multiplications).
#[cfg_attr(not(debug_assertions), inline(always))]
fn add_moved_symmetric<S: Real>(b: &Matrix6<S>, d: &Vector3<S>, out: &mut Matrix6<S>) {
    // Plain arrays and index loops (`kinematics`' block helpers): they inline into the batch
    // kernels, where nalgebra's constructors from rows and columns do not.
    let (a, p) = (block3(b, 0, 0), block3(b, 0, 3));
    let ad = times_skew(&a, d); // A[d]
    let (dp, dad) = (skew_times(d, &p), skew_times(d, &ad)); // [d]P, [d]A[d]
    for r in 0..3 {
        for k in 0..3 {
            let e = p[r][k] - ad[r][k];
            out[(r, k)] += a[r][k];
            out[(r, 3 + k)] += e;
            out[(3 + k, r)] += e;
        }
    }
    for r in 0..3 {
        for k in r..3 {
            let v = b[(3 + r, 3 + k)] + dp[r][k] + dp[k][r] - dad[r][k];
            out[(3 + r, 3 + k)] += v;
            if k != r {
                out[(3 + k, 3 + r)] += v;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Matrix6, Vector3};

    /// The symmetric move against the general congruence `Xᵀ B X` formed as 6 × 6 products.
    #[test]
    fn symmetric_move_is_the_congruence_by_the_offset() {
        let mut k = 0.3f64;
        for case in 0..20 {
            k += 0.71;
            let g = Matrix6::from_fn(|r, c| ((r * 7 + c * 3) as f64 * k).sin());
            let b = g * g.transpose() + Matrix6::identity() * case as f64;
            let d = Vector3::new(k.cos(), -0.4 * k, 1.0 + 0.1 * case as f64);
            let mut x = Matrix6::identity();
            x.fixed_view_mut::<3, 3>(0, 3)
                .copy_from(&-urdyn_spatial::skew(&d));
            let want = x.transpose() * b * x;
            let start = Matrix6::from_fn(|r, c| (r + c) as f64);
            let mut got = start;
            super::add_moved_symmetric(&b, &d, &mut got);
            let err = (got - start - want).norm();
            assert!(err <= 1e-12 * want.norm(), "case {case}: {err:e}");
        }
    }
}
