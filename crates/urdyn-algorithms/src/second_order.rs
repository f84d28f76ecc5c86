//! Second-order derivatives of inverse dynamics `τ = ID(q, q̇, q̈)`: the three nv × nv × nv
//! tensors `∂²τ/∂q²`, `∂²τ/∂q̇²`, `∂²τ/∂q∂q̇`, and `∂M/∂q` (= `∂²τ/∂q̈∂q`), the outputs of
//! Pinocchio's `ComputeRNEASecondOrderDerivatives`, by a recursion of their own.
//!
//! # The recursion
//! Every quantity is in one frame with world axes and its origin at body 1's origin (so a
//! floating base far from the world origin loses no digits). Per body: velocity `vᵢ`,
//! acceleration `aᵢ` (with the gravity offset), inertia `Iᵢ`, net force
//! `fᵢ = Iᵢaᵢ + vᵢ ×* Iᵢvᵢ`, and `Ḃᵢ = 2 B(Iᵢ, vᵢ)` (the body Coriolis matrix doubled:
//! `(v×*)I − I(v×) + (Iv)×̄*`); per subtree composites `Iᶜ`, `Ḃᶜ`, `Fᶜ` (plain sums).
//! Per column `k` of the joint of body `K` with parent `λ`: the axis `sₖ`,
//! `ψ̇ₖ = v_λ × sₖ`, `ψ̈ₖ = a_λ × sₖ + v_λ × ψ̇ₖ`, `φ̇ₖ = v_K × sₖ`.
//!
//! A perturbation of `qₗ` moves the subtree of `L` rigidly along `sₗ` (`q ⊕ δ`, as for the
//! first derivatives): every axis, inertia and force of the subtree turns with it
//! (`∂sₖ = sₗ × sₖ`, `∂Iᶜ = sₗ ×* Iᶜ − Iᶜ sₗ×`, `∂F = sₗ ×* F + …`), and on top
//! `∂v = ψ̇ₗ`, `∂a = ψ̈ₗ + ψ̇ₗ × v` for each body below `L`. Differentiating the first
//! derivatives
//! * `∂τᵢ/∂qₖ = sᵢᵀ(Iᶜᵢ ψ̈ₖ + Ḃᶜᵢ ψ̇ₖ)` for `K ⪯ I`, `sᵢᵀ(sₖ ×* Fᶜₖ + Iᶜₖ ψ̈ₖ + Ḃᶜₖ ψ̇ₖ)` for `K ≻ I`,
//! * `∂τᵢ/∂q̇ₖ = sᵢᵀ(Iᶜₘ (φ̇ₖ + ψ̇ₖ) + Ḃᶜₘ sₖ)` with `m` the deeper of `I`, `K`,
//! * `Mᵢₖ = sᵢᵀ Iᶜₘ sₖ`
//!
//! with those rules (products of turning quantities whose turns cancel are left out: a scalar
//! of the subtree does not change when the whole subtree turns) gives each entry as a pairing
//! of an axis with a force that depends on two of the three columns. Every non-zero entry
//! has its three columns on one root-to-leaf path; for each ordered triple `a ≤ b ≤ c` on a
//! path, the forces of the pairs `(c, a)`, `(c, b)`, `(b, a)` (computed once per pair,
//! `O(nv·depth)` of them) give all entries of the triple in `O(1)` dot products each:
//! `O(nv·depth²)` in all.
//!
//! Mimic joints in follow mode: the tensors of the tree, reduced in each index by `G`.
//!
//! # Layout
//! Each tensor is stored row-major as `nv³` numbers: entry `[i][j][k]` at `(i nv + j) nv + k`,
//! * `d2tau_dq2[i][j][k] = ∂²τᵢ/∂qⱼ∂qₖ`,
//! * `d2tau_dqd2[i][j][k] = ∂²τᵢ/∂q̇ⱼ∂q̇ₖ`,
//! * `d2tau_dqdqd[i][j][k] = ∂²τᵢ/∂qⱼ∂q̇ₖ`,
//! * `dm_dq[i][j][k] = ∂Mᵢⱼ/∂qₖ = ∂²τᵢ/∂q̈ⱼ∂qₖ`
//!
//! — Pinocchio's `(i, j, k)` indices of its `Eigen::Tensor`s (`d2tau_dqdq`, `d2tau_dvdv`,
//! `dtau_dqdv`, `dtau_dadq`), which store them column-major. `q` directions are tangent
//! (`q ⊕ δ`, the floating base's `δ` in the base frame).

use crate::Data;
use crate::kinematics::{move_body, place_body};
use urdyn_model::{DynamicsError, InputError, JointModel, Model};
use urdyn_spatial::{BodyCoriolis, Force, Motion, Real, SpatialInertia, Transform};

/// Largest nv [`RneaSecondOrder::new`] accepts: four `nv³` tensors of `f64` are 67 MB at 128.
pub const SECOND_ORDER_NV_LIMIT: usize = 128;

/// The forces of one pair of columns `(i, l)` with `L ⪯ I` (see the module documentation);
/// each is paired with an axis (or `ψ̇`, `φ̇ + ψ̇`) of a third column.
#[derive(Clone, Copy)]
struct PairForces<S: Real> {
    /// `−ψ̈ₗ ×* uᵢ − ψ̇ₗ ×* Ḃᶜᵀsᵢ`: with `sₖ` (and `q` below) `∂²τᵢ/∂qₖ∂qₗ`, `L ⪯ K ⪯ I`.
    p: Force<S>,
    /// `−2ψ̇ₗ ×* uᵢ + Ḃ(Iᶜᵢ, ψ̇ₗ)ᵀsᵢ`.
    q: Force<S>,
    /// `2Iᶜ(ψ̇ₗ × sᵢ) + Ḃ(Iᶜ, ψ̇ₗ)sᵢ`.
    y: Force<S>,
    /// `sₗ ×* uᵢ` (`uᵢ = Iᶜᵢsᵢ`).
    u1: Force<S>,
    /// `sₗ ×* Ḃᶜᵀsᵢ + Ḃ(Iᶜᵢ, ψ̇ₗ)ᵀsᵢ`.
    u2: Force<S>,
    /// `Ḃ(Iᶜᵢ, sₗ)ᵀsᵢ`.
    beta: Force<S>,
    /// `Iᶜ(sₗ × sᵢ)`.
    x: Force<S>,
    /// `Ḃ(Iᶜ, sₗ)sᵢ`.
    x2: Force<S>,
    /// `sₗ ×* zᵢ + y` (`zᵢ = Iᶜ(φ̇ᵢ + ψ̇ᵢ) + Ḃᶜsᵢ`).
    v5: Force<S>,
    /// `L ≺ I`: `N₁ᵢψ̈ₗ + N₂ᵢψ̇ₗ` with `N₁ᵢ y = sᵢ ×* Iᶜy − Iᶜ(sᵢ × y)` (the turn of `Iᶜᵢ`) and
    /// `N₂ᵢ y = sᵢ ×* Ḃᶜy − Ḃᶜ(sᵢ × y) + Ḃ(Iᶜ, ψ̇ᵢ)y` (the change of `Ḃᶜᵢ`);
    /// `L = I`: `sₗ ×* hᵢ + ∂hᵢ/∂qₗ` without the turn (`hᵢ = sᵢ ×* Fᶜ + Iᶜψ̈ᵢ + Ḃᶜψ̇ᵢ`).
    r: Force<S>,
    /// `L ≺ I`: `N₁ᵢ(φ̇ₗ + ψ̇ₗ) + N₂ᵢsₗ`.
    r2: Force<S>,
    /// `L ≺ I`: `sₗ ×* hᵢ + r`.
    w: Force<S>,
    /// `L ≺ I`: `N₁ᵢsₗ`.
    k: Force<S>,
}

impl<S: Real> Default for PairForces<S> {
    fn default() -> Self {
        let z = Force::zero();
        Self {
            p: z,
            q: z,
            y: z,
            u1: z,
            u2: z,
            beta: z,
            x: z,
            x2: z,
            v5: z,
            r: z,
            r2: z,
            w: z,
            k: z,
        }
    }
}

/// The workspace and the four tensors (see the module documentation). Made once per model
/// ([`RneaSecondOrder::new`]); [`compute`](RneaSecondOrder::compute) allocates nothing.
pub struct RneaSecondOrder<S: Real = f64> {
    model_id: u64,
    nv: usize,
    nvt: usize,
    data: Data<S>,
    /// Per tree column: its body, and the start of its path in `path`.
    body_of: Vec<usize>,
    path_start: Vec<usize>,
    /// Per tree column `c`: the columns of the bodies from the root to `c`'s body (that body's
    /// columns all included), ascending.
    path: Vec<usize>,
    ov: Vec<Motion<S>>,
    oa: Vec<Motion<S>>,
    ic: Vec<SpatialInertia<S>>,
    /// Half of `Ḃᶜ`.
    bc: Vec<BodyCoriolis<S>>,
    fc: Vec<Force<S>>,
    s: Vec<Motion<S>>,
    psid: Vec<Motion<S>>,
    psidd: Vec<Motion<S>>,
    /// `φ̇ + ψ̇`.
    w: Vec<Motion<S>>,
    u: Vec<Force<S>>,
    bcs: Vec<Force<S>>,
    h: Vec<Force<S>>,
    z: Vec<Force<S>>,
    pairs: Vec<PairForces<S>>,
    tq: Vec<S>,
    tv: Vec<S>,
    ta: Vec<S>,
    /// The tree's tensors (mimic models only: reduced into the outputs).
    tree: [Vec<S>; 4],
    out: [Vec<S>; 4],
}

impl<S: Real> RneaSecondOrder<S> {
    /// The workspace for `model` (allocates `4 nv³` outputs and `O(nv²)` pair forces);
    /// refuses models with more than [`SECOND_ORDER_NV_LIMIT`] velocity coordinates.
    pub fn new(model: &Model<S>) -> Result<Self, InputError> {
        if model.nv() > SECOND_ORDER_NV_LIMIT {
            return Err(InputError::Data(format!(
                "second-order derivatives hold nv³ numbers per tensor: nv = {} is above the limit {SECOND_ORDER_NV_LIMIT}",
                model.nv()
            )));
        }
        let (nv, nvt, nb) = (model.nv(), model.nv_tree(), model.nbodies());
        let mut body_of = vec![0; nvt];
        for i in 1..nb {
            let j = &model.joints()[i];
            for k in 0..j.nv() {
                body_of[j.idx_v_tree() + k] = i;
            }
        }
        let (mut path_start, mut path) = (Vec::with_capacity(nvt + 1), Vec::new());
        for c in 0..nvt {
            path_start.push(path.len());
            let start = path.len();
            let mut b = body_of[c];
            while b != 0 {
                let j = &model.joints()[b];
                path.extend((0..j.nv()).rev().map(|k| j.idx_v_tree() + k));
                b = model.parents()[b];
            }
            path[start..].reverse();
        }
        path_start.push(path.len());
        let mimic = !model.mimic().is_identity();
        let cube = nv * nv * nv;
        let tree_cube = if mimic { nvt * nvt * nvt } else { 0 };
        Ok(Self {
            model_id: model.id(),
            nv,
            nvt,
            data: Data::new(model),
            body_of,
            path_start,
            path,
            ov: vec![Motion::zero(); nb],
            oa: vec![Motion::zero(); nb],
            ic: vec![SpatialInertia::zero(); nb],
            bc: vec![BodyCoriolis::zero(); nb],
            fc: vec![Force::zero(); nb],
            s: vec![Motion::zero(); nvt],
            psid: vec![Motion::zero(); nvt],
            psidd: vec![Motion::zero(); nvt],
            w: vec![Motion::zero(); nvt],
            u: vec![Force::zero(); nvt],
            bcs: vec![Force::zero(); nvt],
            h: vec![Force::zero(); nvt],
            z: vec![Force::zero(); nvt],
            pairs: vec![PairForces::default(); nvt * nvt],
            tq: vec![S::zero(); model.mimic().nq_tree()],
            tv: vec![S::zero(); nvt],
            ta: vec![S::zero(); nvt],
            tree: std::array::from_fn(|_| vec![S::zero(); tree_cube]),
            out: std::array::from_fn(|_| vec![S::zero(); cube]),
        })
    }

    /// Computes the four tensors at `(q, q̇, q̈)` (read them with the accessors). The same
    /// input checks as [`rnea_derivatives`](crate::rnea_derivatives).
    pub fn compute(
        &mut self,
        model: &Model<S>,
        q: &[S],
        qd: &[S],
        qdd: &[S],
    ) -> Result<(), DynamicsError> {
        if model.id() != self.model_id {
            return Err(
                InputError::Data("this RneaSecondOrder was made for another model".into()).into(),
            );
        }
        model.check_configuration(q)?;
        model.check_velocity("qd", qd)?;
        model.check_velocity("qdd", qdd)?;
        let map = model.mimic();
        let mimic = !map.is_identity();
        let mut tq = std::mem::take(&mut self.tq);
        let mut tv = std::mem::take(&mut self.tv);
        let mut ta = std::mem::take(&mut self.ta);
        let (q, qd, qdd) = if mimic {
            map.expand_configuration(q, &mut tq);
            map.expand_velocity(qd, &mut tv);
            map.expand_velocity(qdd, &mut ta);
            (&tq[..], &tv[..], &ta[..])
        } else {
            (q, qd, qdd)
        };
        self.forward(model, q, qd, qdd);
        self.backward(model);
        self.pair_forces();
        let mut tensors = if mimic {
            std::mem::take(&mut self.tree)
        } else {
            std::mem::take(&mut self.out)
        };
        self.triples(&mut tensors);
        if mimic {
            reduce(model, &tensors, &mut self.out);
            self.tree = tensors;
        } else {
            self.out = tensors;
        }
        self.tq = tq;
        self.tv = tv;
        self.ta = ta;
        Ok(())
    }

    /// Bodies and columns, in the frame centred at body 1 (tree coordinates).
    #[inline(never)]
    fn forward(&mut self, model: &Model<S>, q: &[S], qd: &[S], qdd: &[S]) {
        let data = &mut self.data;
        data.world_x_body[0] = Transform::identity();
        data.v[0] = Motion::zero();
        let minus_g = Motion::new(-model.gravity(), nalgebra::Vector3::zeros());
        data.a[0] = minus_g;
        self.ov[0] = Motion::zero();
        self.oa[0] = minus_g;
        let mut origin = nalgebra::Vector3::zeros();
        for i in 1..model.nbodies() {
            let (x, oxi) = place_body(model, data, i, q);
            if i == 1 {
                origin = oxi.translation;
            }
            let oxc = Transform {
                rotation: oxi.rotation,
                translation: oxi.translation - origin,
            };
            let p = model.parents()[i];
            let joint = &model.joints()[i];
            let kind = joint.kind();
            let (v, vj) = move_body(model, data, i, &x, qd);
            let mut a = x.inv_act_motion(&data.a[p]) + v.cross(&vj) + kind.motion(joint.v_of(qdd));
            if kind.has_bias() {
                a += kind.bias(joint.q_of(q), joint.v_of(qd));
            }
            data.a[i] = a;
            let (ov, oa) = (oxc.act_motion(&v), oxc.act_motion(&a));
            let (ov_p, oa_p) = (self.ov[p], self.oa[p]);
            self.ov[i] = ov;
            self.oa[i] = oa;
            let oy = model.inertias()[i].transformed(&oxc);
            self.fc[i] = oy.apply(&oa) + ov.cross_force(&oy.apply(&ov));
            self.bc[i] = BodyCoriolis::new(&oy, &ov);
            self.ic[i] = oy;
            for k in 0..joint.nv() {
                let c = joint.idx_v_tree() + k;
                let s = kind.column_in(k, &oxc);
                let psid = ov_p.cross(&s);
                self.s[c] = s;
                self.psid[c] = psid;
                self.psidd[c] = oa_p.cross(&s) + ov_p.cross(&psid);
                self.w[c] = ov.cross(&s) + psid;
            }
        }
    }

    /// Composites, and the per-column forces of each body once its subtree is complete.
    #[inline(never)]
    fn backward(&mut self, model: &Model<S>) {
        let two = S::from_f64(2.0);
        for i in (1..model.nbodies()).rev() {
            let joint = &model.joints()[i];
            let (ic, bc, fc) = (self.ic[i], self.bc[i], self.fc[i]);
            for k in 0..joint.nv() {
                let c = joint.idx_v_tree() + k;
                let s = self.s[c];
                self.u[c] = ic.apply(&s);
                self.bcs[c] = bc.apply_transpose(&s) * two;
                self.h[c] =
                    s.cross_force(&fc) + ic.apply(&self.psidd[c]) + bc.apply(&self.psid[c]) * two;
                self.z[c] = ic.apply(&self.w[c]) + bc.apply(&s) * two;
            }
            let p = model.parents()[i];
            if p != 0 {
                self.ic[p] += ic;
                self.bc[p] += bc;
                self.fc[p] += fc;
            }
        }
    }

    /// The forces of every pair `(i, l)`, `L ⪯ I`.
    #[inline(never)]
    fn pair_forces(&mut self) {
        let two = S::from_f64(2.0);
        let n = self.nvt;
        for i in 0..n {
            let body = self.body_of[i];
            let (ic, bc) = (self.ic[body], self.bc[body]);
            let (si, ui, bcsi, zi, hi) = (self.s[i], self.u[i], self.bcs[i], self.z[i], self.h[i]);
            // Ḃ(Iᶜ, ψ̇ᵢ) for N₂ᵢ.
            let bpsi = BodyCoriolis::new(&ic, &self.psid[i]);
            let n1 = |y: &Motion<S>| si.cross_force(&ic.apply(y)) - ic.apply(&si.cross(y));
            let n2 = |y: &Motion<S>| {
                (si.cross_force(&bc.apply(y)) - bc.apply(&si.cross(y)) + bpsi.apply(y)) * two
            };
            for &l in &self.path[self.path_start[i]..self.path_start[i + 1]] {
                let (sl, psid_l, psidd_l, wl) = (self.s[l], self.psid[l], self.psidd[l], self.w[l]);
                let b_psid = BodyCoriolis::new(&ic, &psid_l);
                let b_s = BodyCoriolis::new(&ic, &sl);
                let alpha = b_psid.apply_transpose(&si) * two;
                let y = (ic.apply(&psid_l.cross(&si)) + b_psid.apply(&si)) * two;
                let u1 = sl.cross_force(&ui);
                let mut f = PairForces {
                    p: -(psidd_l.cross_force(&ui) + psid_l.cross_force(&bcsi)),
                    q: alpha - psid_l.cross_force(&ui) * two,
                    y,
                    u1,
                    u2: sl.cross_force(&bcsi) + alpha,
                    beta: b_s.apply_transpose(&si) * two,
                    x: ic.apply(&sl.cross(&si)),
                    x2: b_s.apply(&si) * two,
                    v5: sl.cross_force(&zi) + y,
                    ..Default::default()
                };
                if self.body_of[l] == body {
                    // ∂hᵢ/∂qₗ within one joint, the turn of the subtree left out.
                    let psid_i = self.psid[i];
                    f.r = sl.cross_force(&hi)
                        + si.cross_force(&(ic.apply(&psidd_l) + bc.apply(&psid_l) * two))
                        + ic.apply(&(psidd_l.cross(&si) + psid_l.cross(&psid_i) * two))
                        + bc.apply(&psid_l.cross(&si)) * two
                        + b_psid.apply(&psid_i) * two;
                } else {
                    f.r = n1(&psidd_l) + n2(&psid_l);
                    f.r2 = n1(&wl) + n2(&sl);
                    f.w = sl.cross_force(&hi) + f.r;
                    f.k = n1(&sl);
                }
                self.pairs[i * n + l] = f;
            }
        }
    }

    /// Every entry from the triples of columns on a path (see the module documentation).
    #[inline(never)]
    fn triples(&self, t: &mut [Vec<S>; 4]) {
        let n = self.nvt;
        // No fill: the entries written are the same every call (they depend on the tree
        // only), so the others keep the zeros of `new`.
        let [d2q, d2v, dqv, dm] = t;
        let at = |i: usize, j: usize, k: usize| (i * n + j) * n + k;
        let pair = |i: usize, l: usize| &self.pairs[i * n + l];
        let (one, two) = (S::one(), S::from_f64(2.0));
        for c in 0..n {
            let path = &self.path[self.path_start[c]..self.path_start[c + 1]];
            let body_c = self.body_of[c];
            let (sc, psid_c) = (self.s[c], self.psid[c]);
            for (bi, &b) in path.iter().enumerate() {
                if b > c {
                    break;
                }
                let body_b = self.body_of[b];
                let bc_same = body_b == body_c;
                let (sb, psid_b) = (self.s[b], self.psid[b]);
                let (cb, bcp) = (pair(c, b), pair(b, c));
                for &a in &path[..=bi] {
                    let ab_same = self.body_of[a] == body_b;
                    let (sa, wa) = (self.s[a], self.w[a]);
                    let (ca, ba, ab) = (pair(c, a), pair(b, a), pair(a, b));
                    // ∂²τᵢ/∂qⱼ∂qₖ at [i][j][k] = ∂(∂τᵢ/∂qⱼ)/∂qₖ: symmetric in j, k except for two
                    // columns of one joint whose directions do not commute (a free-flyer's
                    // rotations), where both orders are computed.
                    let ac_same = ab_same && bc_same;
                    let psid_a = self.psid[a];
                    let c_b_a = sb.dot(&ca.p) + psid_b.dot(&ca.q);
                    let c_a_b = if ab_same {
                        sa.dot(&cb.p) + psid_a.dot(&cb.q)
                    } else {
                        c_b_a
                    };
                    let (b_c_a, b_a_c) = if bc_same {
                        let v = sc.dot(&ba.p) + psid_c.dot(&ba.q);
                        let w = if ac_same {
                            sa.dot(&bcp.p) + psid_a.dot(&bcp.q)
                        } else {
                            v
                        };
                        (v, w)
                    } else {
                        let v = sb.dot(&ca.r);
                        (v, v)
                    };
                    let (a_c_b, a_b_c) = match (ab_same, bc_same) {
                        (true, true) => {
                            let ac = pair(a, c);
                            (
                                sc.dot(&ab.p) + psid_c.dot(&ab.q),
                                sb.dot(&ac.p) + psid_b.dot(&ac.q),
                            )
                        }
                        (false, true) => (sa.dot(&cb.r), sa.dot(&bcp.r)),
                        (true, false) => {
                            let v = sa.dot(&cb.r);
                            (v, v)
                        }
                        (false, false) => {
                            let v = sa.dot(&cb.w);
                            (v, v)
                        }
                    };
                    for (i, j, k, v) in [
                        (c, b, a, c_b_a),
                        (c, a, b, c_a_b),
                        (b, c, a, b_c_a),
                        (b, a, c, b_a_c),
                        (a, c, b, a_c_b),
                        (a, b, c, a_b_c),
                    ] {
                        d2q[at(i, j, k)] = v;
                    }
                    // ∂²τ/∂q̇²: the factor of ∂(φ̇ₖ + ψ̇ₖ)/∂q̇ₗ = c (sₗ × sₖ), L ⪯ K.
                    let fac = |same: bool| if same { one } else { two };
                    let dc = sb.dot(&(ca.u1 * -fac(ab_same) + ca.beta));
                    let db = sb.dot(&(ca.x * fac(ac_same) + ca.x2));
                    let da = sa.dot(&(cb.x * fac(bc_same) + cb.x2));
                    for (i, j, k, v) in [(c, a, b, dc), (b, a, c, db), (a, b, c, da)] {
                        d2v[at(i, j, k)] = v;
                        d2v[at(i, k, j)] = v;
                    }
                    // ∂²τᵢ/∂qₗ∂q̇ₖ at [i][l][k].
                    let m_cab = sb.dot(&ca.q);
                    let m_cba = if ab_same {
                        sa.dot(&cb.q)
                    } else {
                        wa.dot(&cb.u1) + sa.dot(&cb.u2)
                    };
                    let m_bac = sb.dot(&ca.y);
                    let m_bca = match (ab_same, bc_same) {
                        (true, true) => sb.dot(&pair(a, c).y),
                        (false, true) => wa.dot(&bcp.u1) + sa.dot(&bcp.u2),
                        (_, false) => sb.dot(&ca.r2),
                    };
                    let m_abc = if ab_same {
                        sa.dot(&cb.y)
                    } else {
                        sa.dot(&cb.v5)
                    };
                    let m_acb = match (ab_same, bc_same) {
                        (_, false) => sa.dot(&cb.r2),
                        (true, true) => sa.dot(&bcp.y),
                        (false, true) => sa.dot(&bcp.v5),
                    };
                    for (i, l, k, v) in [
                        (c, a, b, m_cab),
                        (c, b, a, m_cba),
                        (b, a, c, m_bac),
                        (b, c, a, m_bca),
                        (a, b, c, m_abc),
                        (a, c, b, m_acb),
                    ] {
                        dqv[at(i, l, k)] = v;
                    }
                    // ∂Mᵢⱼ/∂qₖ at [i][j][k]; ∂M_bc/∂q_a = 0.
                    let m_ac_b = if ab_same { S::zero() } else { sa.dot(&cb.u1) };
                    let m_ab_c = match (ab_same, bc_same) {
                        (_, false) => sa.dot(&cb.k),
                        (true, true) => S::zero(),
                        (false, true) => sa.dot(&bcp.u1),
                    };
                    for (i, j, k, v) in [(b, c, a, S::zero()), (a, c, b, m_ac_b), (a, b, c, m_ab_c)]
                    {
                        dm[at(i, j, k)] = v;
                        dm[at(j, i, k)] = v;
                    }
                }
            }
        }
    }

    /// Number of velocity coordinates (each tensor holds `nv³` numbers).
    pub fn nv(&self) -> usize {
        self.nv
    }
    /// `∂²τᵢ/∂qⱼ∂qₖ` at `[(i nv + j) nv + k]` (tangent space).
    pub fn d2tau_dq2(&self) -> &[S] {
        &self.out[0]
    }
    /// `∂²τᵢ/∂q̇ⱼ∂q̇ₖ` at `[(i nv + j) nv + k]`.
    pub fn d2tau_dqd2(&self) -> &[S] {
        &self.out[1]
    }
    /// `∂²τᵢ/∂qⱼ∂q̇ₖ` at `[(i nv + j) nv + k]`.
    pub fn d2tau_dqdqd(&self) -> &[S] {
        &self.out[2]
    }
    /// `∂Mᵢⱼ/∂qₖ` at `[(i nv + j) nv + k]`.
    pub fn dm_dq(&self) -> &[S] {
        &self.out[3]
    }
}

/// `T[a][b][c] = Σ G_ia G_jb G_kc T_tree[i][j][k]` for each tensor (`G` maps each tree
/// coordinate to one model coordinate with a multiplier).
fn reduce<S: Real>(model: &Model<S>, tree: &[Vec<S>; 4], out: &mut [Vec<S>; 4]) {
    let map = model.mimic();
    let (nt, n) = (map.nv_tree(), model.nv());
    for (t, o) in tree.iter().zip(out.iter_mut()) {
        o.fill(S::zero());
        for i in 0..nt {
            let (ri, mi) = map.velocity_source(i);
            for j in 0..nt {
                let (rj, mj) = map.velocity_source(j);
                let mij = S::from_f64(mi * mj);
                for k in 0..nt {
                    let (rk, mk) = map.velocity_source(k);
                    o[(ri * n + rj) * n + rk] += mij * S::from_f64(mk) * t[(i * nt + j) * nt + k];
                }
            }
        }
    }
}
