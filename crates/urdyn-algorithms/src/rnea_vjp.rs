//! The vector–Jacobian product of inverse dynamics in O(n): for a cotangent `τ̄` (one weight
//! per torque), `(τ̄ᵀ ∂τ/∂q, τ̄ᵀ ∂τ/∂q̇, τ̄ᵀ ∂τ/∂q̈ = M τ̄)` without forming either nv × nv
//! Jacobian — what reverse-mode automatic differentiation (the backward of `urdyn.torch.rnea`,
//! `jax.vjp`) asks of RNEA.
//!
//! It is the contraction of the Carpentier–Mansard derivatives ([`crate::rnea_derivatives()`])
//! with `τ̄`, regrouped so that every sum over rows becomes one spatial vector per body. With
//! the forward pass of those derivatives (world axes about each body's origin: joint columns
//! `S_c`, `∂v/∂q_c`, `∂a/∂q_c`, `∂a/∂q̇_c`; composites `Iᶜ`, `Ḃᶜ`, `fᶜ` in the backward sweep):
//!
//! * `Uᵢ = Σ_{r on the path from the root to i} τ̄_r S_r` — a motion, about body i's origin,
//!   summed top-down; `Wᵢ = U_λ(i)` (the strict ancestors only).
//! * `Aᵢ = Σ_{r strictly below i} τ̄_r Iᶜ_r S_r` and `Bᵢ = Σ_{r strictly below i} τ̄_r Ḃᶜ_rᵀ S_r`
//!   — forces about body i's origin, summed bottom-up.
//!
//! Then for a column `c` of joint `i`, with `∂f/∂q_c = Iᶜᵢ ∂a/∂q_c + Ḃᶜᵢ ∂v/∂q_c` and
//! `∂f/∂q̇_c = Ḃᶜᵢ S_c + Iᶜᵢ ∂a/∂q̇_c`:
//!
//! ```text
//! (τ̄ᵀ ∂τ/∂q)_c  = Uᵢ·∂f/∂q_c + Wᵢ·(S_c ×* fᶜᵢ) + Aᵢ·∂a/∂q_c + Bᵢ·∂v/∂q_c
//! (τ̄ᵀ ∂τ/∂q̇)_c  = Uᵢ·∂f/∂q̇_c + Aᵢ·∂a/∂q̇_c + Bᵢ·S_c
//! (M τ̄)_c       = Uᵢ·Iᶜᵢ S_c + Aᵢ·S_c
//! ```
//!
//! Same conventions as the derivatives: `q` perturbations in the tangent space (`q ⊕ δq`, the
//! floating base's `δq` in the base frame); mimic joints in follow mode give the product in
//! reduced coordinates, `Gᵀ (τ̄_treeᵀ ∂τ_tree/∂q_tree)` with `τ̄_tree = G τ̄`.

use crate::Data;
use crate::kinematics::{shifted, shifted_force};
use crate::rnea_derivatives::{col, derivatives_forward, derivatives_forward_inline};
use nalgebra::DVector;
use urdyn_model::{InputError, Model};
use urdyn_spatial::{Force, Motion, Real};

/// `(τ̄ᵀ ∂τ/∂q, τ̄ᵀ ∂τ/∂q̇, M τ̄)`, each of length nv, borrowed from the `Data`.
pub type VjpProducts<'d, S> = (&'d DVector<S>, &'d DVector<S>, &'d DVector<S>);

/// `(τ̄ᵀ ∂τ/∂q, τ̄ᵀ ∂τ/∂q̇, M τ̄)` of `τ = ID(q, q̇, q̈)` for the cotangent `tau_bar` (length
/// nv), each of length nv, written to and returned as `data.vjp_dq()`, `data.vjp_dqd()`,
/// `data.vjp_dqdd()`. O(n): the nv × nv Jacobians are never formed (see the module
/// documentation); equal, to rounding, to `tau_barᵀ` times [`crate::rnea_derivatives()`]'s
/// matrices and to `M tau_bar`. Works on any `Data` (no dense matrix is used).
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let mut data = urdyn_algorithms::Data::new(&model);
/// // τ = m L² q̈ − m g L cos q: τ̄ ∂τ/∂q = τ̄ m g L sin q, M τ̄ = m L² τ̄.
/// let (dq, _, dqdd) =
///     urdyn_algorithms::rnea_vjp(&model, &mut data, &[0.5], &[0.0], &[0.0], &[3.0]).unwrap();
/// assert!((dq[0] - 3.0 * 2.0 * 9.81 * 0.5f64.sin()).abs() < 1e-12);
/// assert!((dqdd[0] - 3.0 * 2.0).abs() < 1e-12);
/// ```
pub fn rnea_vjp<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    tau_bar: &[S],
) -> Result<VjpProducts<'d, S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    model.check_velocity("tau_bar", tau_bar)?;
    crate::tree::on_tree(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        derivatives_forward(model, data, q, qd, qdd)
    });
    vjp_backward(model, data, tau_bar);
    Ok((&data.vjp[0], &data.vjp[1], &data.vjp[2]))
}

/// [`rnea_vjp`] for the batch kernels (`crate::batch`), inlined into them: the same body.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn rnea_vjp_inline<'d, S: Real>(
    model: &Model<S>,
    data: &'d mut Data<S>,
    q: &[S],
    qd: &[S],
    qdd: &[S],
    tau_bar: &[S],
) -> Result<VjpProducts<'d, S>, InputError> {
    data.check_model(model)?;
    model.check_configuration(q)?;
    model.check_velocity("qd", qd)?;
    model.check_velocity("qdd", qdd)?;
    model.check_velocity("tau_bar", tau_bar)?;
    crate::tree::on_tree_inlined!(model, data, q, Some(qd), Some(qdd), |data, q, qd, qdd| {
        derivatives_forward_inline(model, data, q, qd, qdd)
    });
    vjp_backward_inline(model, data, tau_bar);
    Ok((&data.vjp[0], &data.vjp[1], &data.vjp[2]))
}

/// Tree column `c` of a 6 × nv_tree matrix of the derivatives' workspace, as a motion.
#[cfg_attr(not(debug_assertions), inline(always))]
fn column<S: Real>(m: &nalgebra::Matrix6xX<S>, c: usize) -> Motion<S> {
    Motion::from_vector(&col(m, c))
}

crate::inlining::with_inlined_twin! {
    /// After the derivatives' forward pass: the top-down sums `U`, then the bottom-up sweep
    /// (composites, `A`, `B`) writing the three products on tree coordinates, then `Gᵀ`.
    fn vjp_backward / vjp_backward_inline<S: Real>(model: &Model<S>, data: &mut Data<S>, tau_bar: &[S]) {
        let mimic = !model.mimic().is_identity();
        let Data {
            deriv, vjp, vjp_ws, ..
        } = data;
        if mimic {
            model.mimic().expand_velocity(tau_bar, &mut vjp_ws.tau_bar);
        }
        let tb: &[S] = if mimic { &vjp_ws.tau_bar } else { tau_bar };
        let joints = model.joints();
        let parents = model.parents();
        // Top-down: Uᵢ = shift(U_λ) + Σ τ̄_r S_r over joint i's columns.
        vjp_ws.up[0] = Motion::zero();
        for i in 1..model.nbodies() {
            let p = parents[i];
            let mut u = if p == 0 {
                Motion::zero()
            } else {
                shifted(&vjp_ws.up[p], &deriv.offsets[i])
            };
            let ji = &joints[i];
            for k in 0..ji.nv() {
                let c = ji.idx_v_tree() + k;
                u += column(&deriv.j, c) * tb[c];
            }
            vjp_ws.up[i] = u;
            vjp_ws.below_a[i] = Force::zero();
            vjp_ws.below_b[i] = Force::zero();
        }
        let (oq, ov, oa) = if mimic {
            let [a, b, c] = &mut vjp_ws.tree;
            (&mut a[..], &mut b[..], &mut c[..])
        } else {
            let [a, b, c] = vjp;
            (a.as_mut_slice(), b.as_mut_slice(), c.as_mut_slice())
        };
        for i in (1..model.nbodies()).rev() {
            let ji = &joints[i];
            let p = parents[i];
            let (oy, doy, of) = (deriv.oy[i], deriv.doy[i], deriv.of[i]);
            let u = vjp_ws.up[i];
            let w = if p == 0 {
                Motion::zero()
            } else {
                shifted(&vjp_ws.up[p], &deriv.offsets[i])
            };
            // Per body, so that each column costs a few dot products:
            // Uᵢ·(Iᶜ x) = (Iᶜ Uᵢ)·x and Uᵢ·(Ḃᶜ x) = (Ḃᶜᵀ Uᵢ)·x, so with `fa = Iᶜ Uᵢ + Aᵢ` and
            // `fb = Ḃᶜᵀ Uᵢ + Bᵢ` the three products of column c are
            // `∂a/∂q_c·fa + ∂v/∂q_c·fb + S_c·z`, `∂a/∂q̇_c·fa + S_c·fb` and `S_c·fa`, where
            // `S_c·z = Wᵢ·(S_c ×* fᶜᵢ)`: for `f = [n; m]` (linear; angular) and `W = [w_v; w_ω]`,
            // `z = [n × w_ω; n × w_v + m × w_ω]`.
            let fa = oy.apply(&u) + vjp_ws.below_a[i];
            let fb = doy.apply_transpose(&u) + vjp_ws.below_b[i];
            let z = Force::new(
                of.linear.cross(&w.angular),
                of.linear.cross(&w.linear) + of.angular.cross(&w.angular),
            );
            let mut own = Motion::zero();
            for k in 0..ji.nv() {
                let c = ji.idx_v_tree() + k;
                let s = column(&deriv.j, c);
                oq[c] = column(&deriv.dadq, c).dot(&fa)
                    + column(&deriv.dvdq, c).dot(&fb)
                    + s.dot(&z);
                ov[c] = column(&deriv.dadv, c).dot(&fa) + s.dot(&fb);
                oa[c] = s.dot(&fa);
                own += s * tb[c];
            }
            if p != 0 {
                // Aᵢ + Iᶜ Σ τ̄_c S_c and Bᵢ + Ḃᶜᵀ Σ τ̄_c S_c, the composites and the net force,
                // to the parent's origin.
                let d = deriv.offsets[i];
                let a_tot = vjp_ws.below_a[i] + oy.apply(&own);
                let b_tot = vjp_ws.below_b[i] + doy.apply_transpose(&own);
                vjp_ws.below_a[p] += shifted_force(&a_tot, &d);
                vjp_ws.below_b[p] += shifted_force(&b_tot, &d);
                deriv.oy[p] += oy.translated(&d);
                deriv.doy[p] += doy.translated(&d);
                deriv.of[p] += shifted_force(&of, &d);
            }
        }
        if mimic {
            let map = model.mimic();
            for (tree, out) in vjp_ws.tree.iter().zip(vjp.iter_mut()) {
                map.reduce_force(tree, out.as_mut_slice());
            }
        }
    }
}
