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
//! `O(nv·depth²)` in all. The first joint of every path hangs from the world, so `ψ̇ = 0` on
//! its columns (a free-flyer's six): the terms built from it are skipped rather than
//! multiplied by zero, which is most of the work of a floating-base robot. Entries off the
//! paths are never written (they keep the zeros of [`RneaSecondOrder::new`]).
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
    /// `Ḃ(Iᶜᵢ, sₗ)ᵀsᵢ − c sₗ ×* uᵢ` for the factors `c` = 1 (`t1`) and 2 (`t2`) of
    /// `∂(φ̇ₖ + ψ̇ₖ)/∂q̇ₗ = c sₗ × sₖ` (1 when `L = K`, 2 when `L ≺ K`).
    t1: Force<S>,
    t2: Force<S>,
    /// `c Iᶜ(sₗ × sᵢ) + Ḃ(Iᶜ, sₗ)sᵢ`, `c` = 1, 2.
    x1: Force<S>,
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
            t1: z,
            t2: z,
            x1: z,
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
    /// Per tree column: the first column of its joint.
    first_col: Vec<usize>,
    path_start: Vec<usize>,
    /// Per tree column: the number of columns of the first joint on its path (a child of the
    /// world, so `ψ̇ = 0` on them).
    root_len: Vec<usize>,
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
        let (mut body_of, mut first_col) = (vec![0; nvt], vec![0; nvt]);
        for i in 1..nb {
            let j = &model.joints()[i];
            for k in 0..j.nv() {
                body_of[j.idx_v_tree() + k] = i;
                first_col[j.idx_v_tree() + k] = j.idx_v_tree();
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
        let root_len = (0..nvt)
            .map(|c| model.joints()[body_of[path[path_start[c]]]].nv())
            .collect();
        let mimic = !model.mimic().is_identity();
        let cube = nv * nv * nv;
        let tree_cube = if mimic { nvt * nvt * nvt } else { 0 };
        Ok(Self {
            model_id: model.id(),
            nv,
            nvt,
            data: Data::new(model),
            body_of,
            first_col,
            path_start,
            root_len,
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
    /// input checks as [`rnea_derivatives`](crate::rnea_derivatives()).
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
    fn pair_forces(&mut self) {
        let two = S::from_f64(2.0);
        let n = self.nvt;
        for i in 0..n {
            let body = self.body_of[i];
            let (ic, bc) = (self.ic[body], self.bc[body]);
            let (si, ui, bcsi, zi, hi) = (self.s[i], self.u[i], self.bcs[i], self.z[i], self.h[i]);
            let psid_i = self.psid[i];
            let e_i = ic.apply(&psid_i);
            // N₁ᵢ = sᵢ×* Iᶜ − Iᶜ sᵢ× and N₂ᵢ = 2(sᵢ×* B − B sᵢ×) + Ḃ(Iᶜ, ψ̇ᵢ) as 6 × 6 matrices
            // (force ← motion), where Ḃ(I, x) = x×* I − I x× + (Ix)×̄*; only for a body below
            // another (the pairs with L ≺ I use them).
            let range = self.path_start[i]..self.path_start[i + 1];
            let strict = self.path[range.clone()]
                .first()
                .is_some_and(|&l| self.body_of[l] != body);
            let (n1, n2) = if strict {
                let (icm, bcm) = (ic.matrix(), bc.matrix() * two);
                let (sx, sxf) = (si.cross_matrix(), si.cross_force_matrix());
                let n1 = sxf * icm - icm * sx;
                let mut n2 = sxf * bcm - bcm * sx + psid_i.cross_force_matrix() * icm
                    - icm * psid_i.cross_matrix();
                // y ↦ y ×* e for y = [v; ω], e = [f; n]: [[0, −[f]], [−[f], −[n]]].
                let (fx, nx) = (
                    urdyn_spatial::skew(&e_i.linear),
                    urdyn_spatial::skew(&e_i.angular),
                );
                for r in 0..3 {
                    for c in 0..3 {
                        n2[(r, 3 + c)] -= fx[(r, c)];
                        n2[(3 + r, c)] -= fx[(r, c)];
                        n2[(3 + r, 3 + c)] -= nx[(r, c)];
                    }
                }
                (n1, n2)
            } else {
                (nalgebra::Matrix6::zeros(), nalgebra::Matrix6::zeros())
            };
            let apply2 = |x: &Motion<S>, y: &Motion<S>| {
                Force::from_vector(&(n1 * x.to_vector() + n2 * y.to_vector()))
            };
            let path = &self.path[range.clone()];
            // The path's first joint hangs from the world: ψ̇ₗ = 0 on its columns, and every
            // term built from it vanishes (skipped there).
            let root_len = self.root_len[i];
            for (pos, &l) in path.iter().enumerate() {
                let root = pos < root_len;
                let (sl, psid_l, psidd_l) = (self.s[l], self.psid[l], self.psidd[l]);
                // Ḃ(Iᶜ, ψ̇ₗ)ᵀsᵢ = −g + pu − se and 2Iᶜ(ψ̇ₗ × sᵢ) + Ḃ(Iᶜ, ψ̇ₗ)sᵢ = g + pu + se;
                // likewise with sₗ for ψ̇ₗ.
                let (alpha, y, pu, e) = if root {
                    let z = Force::zero();
                    (z, z, z, z)
                } else {
                    let g = ic.apply(&psid_l.cross(&si));
                    let e = ic.apply(&psid_l);
                    let pu = psid_l.cross_force(&ui);
                    let se = si.cross_force(&e);
                    (pu - g - se, g + pu + se, pu, e)
                };
                let x = ic.apply(&sl.cross(&si));
                let k_l = ic.apply(&sl);
                let u1 = sl.cross_force(&ui);
                let sk = si.cross_force(&k_l);
                let mut f = PairForces {
                    p: if root {
                        -psidd_l.cross_force(&ui)
                    } else {
                        -(psidd_l.cross_force(&ui) + psid_l.cross_force(&bcsi))
                    },
                    q: alpha - pu * two,
                    y,
                    u1,
                    u2: sl.cross_force(&bcsi) + alpha,
                    // Ḃ(Iᶜ, sₗ)ᵀsᵢ = u1 − x − sk, Ḃ(Iᶜ, sₗ)sᵢ = u1 − x + sk.
                    t1: -x - sk,
                    t2: -x - sk - u1,
                    x1: u1 + sk,
                    x2: u1 + sk + x,
                    v5: sl.cross_force(&zi) + y,
                    ..Default::default()
                };
                if self.body_of[l] == body && root {
                    // As below with ψ̇ₗ = ψ̇ᵢ = 0.
                    f.r = sl.cross_force(&hi)
                        + si.cross_force(&ic.apply(&psidd_l))
                        + ic.apply(&psidd_l.cross(&si));
                } else if self.body_of[l] == body {
                    // ∂hᵢ/∂qₗ within one joint, the turn of the subtree left out.
                    let doy_psid_psid_i = psid_l.cross_force(&e_i)
                        - ic.apply(&psid_l.cross(&psid_i))
                        + psid_i.cross_force(&e);
                    f.r = sl.cross_force(&hi)
                        + si.cross_force(&(ic.apply(&psidd_l) + bc.apply(&psid_l) * two))
                        + ic.apply(&(psidd_l.cross(&si) + psid_l.cross(&psid_i) * two))
                        + bc.apply(&psid_l.cross(&si)) * two
                        + doy_psid_psid_i;
                } else {
                    f.r = if root {
                        Force::from_vector(&(n1 * psidd_l.to_vector()))
                    } else {
                        apply2(&psidd_l, &psid_l)
                    };
                    f.r2 = apply2(&self.w[l], &sl);
                    f.w = sl.cross_force(&hi) + f.r;
                    f.k = sk + x;
                }
                self.pairs[i * n + l] = f;
            }
        }
    }

    /// Every entry from the triples of columns on a path (see the module documentation).
    fn triples(&self, t: &mut [Vec<S>; 4]) {
        let n = self.nvt;
        // No fill: the entries written are the same every call (they depend on the tree
        // only), so the others keep the zeros of `new`.
        for c in 0..n {
            let path = &self.path[self.path_start[c]..self.path_start[c + 1]];
            let body_c = self.body_of[c];
            // The first joint of every path hangs from the world (ψ̇ = 0 on its columns).
            let root_len = self.root_len[c];
            for (bi, &b) in path.iter().enumerate() {
                if b > c {
                    break;
                }
                // path[split..=bi]: the columns of b's joint up to b; before: bodies above.
                let split = bi - (b - self.first_col[b]);
                let (above, same) = path[..=bi].split_at(split);
                // The columns of the path's first joint (a child of the world) come first.
                let root = root_len.min(above.len());
                let (above_root, above) = above.split_at(root);
                let same_root = split < root_len;
                if self.body_of[b] == body_c {
                    for &a in above_root {
                        self.triple::<false, true, true>(t, a, b, c);
                    }
                    for &a in above {
                        self.triple::<false, true, false>(t, a, b, c);
                    }
                    for &a in same {
                        if same_root {
                            self.triple::<true, true, true>(t, a, b, c);
                        } else {
                            self.triple::<true, true, false>(t, a, b, c);
                        }
                    }
                } else {
                    for &a in above_root {
                        self.triple::<false, false, true>(t, a, b, c);
                    }
                    for &a in above {
                        self.triple::<false, false, false>(t, a, b, c);
                    }
                    for &a in same {
                        if same_root {
                            self.triple::<true, false, true>(t, a, b, c);
                        } else {
                            self.triple::<true, false, false>(t, a, b, c);
                        }
                    }
                }
            }
        }
    }

    /// The entries of the triple `a ≤ b ≤ c` on one path; `AB`: `a` and `b` on one body,
    /// `BC`: `b` and `c`; `ROOT`: `a`'s joint hangs from the world, so `ψ̇ₐ = 0` and the
    /// forces of the pairs `(·, a)` built from it vanish (`q`, `y`), as do those of `b` and
    /// `c` on the same joint — terms skipped, not multiplied by zero.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn triple<const AB: bool, const BC: bool, const ROOT: bool>(
        &self,
        t: &mut [Vec<S>; 4],
        a: usize,
        b: usize,
        c: usize,
    ) {
        let n = self.nvt;
        let (ab_same, bc_same) = (AB, BC);
        let [d2q, d2v, dqv, dm] = t;
        let at = |i: usize, j: usize, k: usize| (i * n + j) * n + k;
        let pair = |i: usize, l: usize| &self.pairs[i * n + l];
        let (sc, psid_c) = (self.s[c], self.psid[c]);
        let (sb, psid_b) = (self.s[b], self.psid[b]);
        let (cb, bcp) = (pair(c, b), pair(b, c));
        let (sa, wa) = (self.s[a], self.w[a]);
        let ca = pair(c, a);
        // ∂²τᵢ/∂qⱼ∂qₖ at [i][j][k] = ∂(∂τᵢ/∂qⱼ)/∂qₖ: symmetric in j, k except for two
        // columns of one joint whose directions do not commute (a free-flyer's
        // rotations), where both orders are computed.
        let ac_same = ab_same && bc_same;
        let psid_a = self.psid[a];
        let c_b_a = plus::<S, ROOT>(pdot(&sb, &ca.p), || pdot(&psid_b, &ca.q));
        let c_a_b = if ab_same {
            plus::<S, ROOT>(pdot(&sa, &cb.p), || pdot(&psid_a, &cb.q))
        } else {
            c_b_a
        };
        let (b_c_a, b_a_c) = if bc_same {
            let ba = pair(b, a);
            let v = plus::<S, ROOT>(pdot(&sc, &ba.p), || pdot(&psid_c, &ba.q));
            let w = if ac_same {
                plus::<S, ROOT>(pdot(&sa, &bcp.p), || pdot(&psid_a, &bcp.q))
            } else {
                v
            };
            (v, w)
        } else {
            let v = pdot(&sb, &ca.r);
            (v, v)
        };
        let (a_c_b, a_b_c) = match (ab_same, bc_same) {
            (true, true) => {
                let (ab, ac) = (pair(a, b), pair(a, c));
                (
                    plus::<S, ROOT>(pdot(&sc, &ab.p), || pdot(&psid_c, &ab.q)),
                    plus::<S, ROOT>(pdot(&sb, &ac.p), || pdot(&psid_b, &ac.q)),
                )
            }
            (false, true) => (pdot(&sa, &cb.r), pdot(&sa, &bcp.r)),
            (true, false) => {
                let v = pdot(&sa, &cb.r);
                (v, v)
            }
            (false, false) => {
                let v = pdot(&sa, &cb.w);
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
        let dc = pdot(&sb, if ab_same { &ca.t1 } else { &ca.t2 });
        let db = pdot(&sb, if ac_same { &ca.x1 } else { &ca.x2 });
        let da = pdot(&sa, if bc_same { &cb.x1 } else { &cb.x2 });
        for (i, j, k, v) in [(c, a, b, dc), (b, a, c, db), (a, b, c, da)] {
            d2v[at(i, j, k)] = v;
            d2v[at(i, k, j)] = v;
        }
        // ∂²τᵢ/∂qₗ∂q̇ₖ at [i][l][k].
        let m_cab = zero_if_root::<S, ROOT>(|| pdot(&sb, &ca.q));
        let m_cba = if ab_same {
            zero_if_root::<S, ROOT>(|| pdot(&sa, &cb.q))
        } else {
            pdot(&wa, &cb.u1) + pdot(&sa, &cb.u2)
        };
        let m_bac = zero_if_root::<S, ROOT>(|| pdot(&sb, &ca.y));
        let m_bca = match (ab_same, bc_same) {
            (true, true) => zero_if_root::<S, ROOT>(|| pdot(&sb, &pair(a, c).y)),
            (false, true) => pdot(&wa, &bcp.u1) + pdot(&sa, &bcp.u2),
            (_, false) => pdot(&sb, &ca.r2),
        };
        let m_abc = if ab_same {
            zero_if_root::<S, ROOT>(|| pdot(&sa, &cb.y))
        } else {
            pdot(&sa, &cb.v5)
        };
        let m_acb = match (ab_same, bc_same) {
            (_, false) => pdot(&sa, &cb.r2),
            (true, true) => zero_if_root::<S, ROOT>(|| pdot(&sa, &bcp.y)),
            (false, true) => pdot(&sa, &bcp.v5),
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
        let m_ac_b = if ab_same {
            S::zero()
        } else {
            pdot(&sa, &cb.u1)
        };
        let m_ab_c = match (ab_same, bc_same) {
            (_, false) => pdot(&sa, &cb.k),
            (true, true) => S::zero(),
            (false, true) => pdot(&sa, &bcp.u1),
        };
        for (i, j, k, v) in [(b, c, a, S::zero()), (a, c, b, m_ac_b), (a, b, c, m_ab_c)] {
            dm[at(i, j, k)] = v;
            dm[at(j, i, k)] = v;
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

/// `x + y()`, or `x` when `ROOT` (`y()` is then a term that vanishes: not computed).
#[cfg_attr(not(debug_assertions), inline(always))]
fn plus<S: Real, const ROOT: bool>(x: S, y: impl FnOnce() -> S) -> S {
    if ROOT { x } else { x + y() }
}

/// `y()`, or zero when `ROOT` (`y()` then vanishes: not computed).
#[cfg_attr(not(debug_assertions), inline(always))]
fn zero_if_root<S: Real, const ROOT: bool>(y: impl FnOnce() -> S) -> S {
    if ROOT { S::zero() } else { y() }
}

/// The pairing `⟨m, f⟩` summed as `(m₀f₀ + m₂f₂ + m₄f₄) + (m₁f₁ + m₃f₃ + m₅f₅)` over the
/// `[linear; angular]` entries, so that the two halves are two lanes of one packed product.
#[cfg_attr(not(debug_assertions), inline(always))]
fn pdot<S: Real>(m: &Motion<S>, f: &Force<S>) -> S {
    let (ml, ma, fl, fa) = (&m.linear, &m.angular, &f.linear, &f.angular);
    (ml[0] * fl[0] + ml[2] * fl[2] + ma[1] * fa[1])
        + (ml[1] * fl[1] + ma[0] * fa[0] + ma[2] * fa[2])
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
