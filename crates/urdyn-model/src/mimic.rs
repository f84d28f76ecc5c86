//! The one map between the model's coordinates and the tree's: `q_tree = G q + q₀`,
//! `v_tree = G v`, and its transpose for forces and matrices.
//!
//! Every joint of the tree, mimic joints included, has its own tree coordinates
//! ([`Joint::idx_q_tree`](crate::Joint::idx_q_tree)); the algorithms work there. The model's
//! coordinates are those of the independent joints. `G` (nv_tree × nv) has one non-zero per
//! row: 1 for an independent joint's coordinate, the multiplier `k` of a mimic joint's
//! coupling `q = k q_master + b` in its master's column (`q₀` holds the offsets `b`). Then
//! `τ = Gᵀ τ_tree`, `M = Gᵀ M_tree G`, `C = Gᵀ C_tree G`, `J = J_tree G`. Without mimic joints
//! `G = 1` and the algorithms skip the map.

use urdyn_spatial::Real;

/// `G` and `q₀` (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct MimicMap {
    /// Per tree configuration coordinate: (model coordinate, multiplier, offset).
    q_source: Vec<(usize, f64, f64)>,
    /// Per tree velocity coordinate: (model coordinate, multiplier).
    v_source: Vec<(usize, f64)>,
    identity: bool,
    nq: usize,
    nv: usize,
}

impl MimicMap {
    pub(crate) fn new(
        q_source: Vec<(usize, f64, f64)>,
        v_source: Vec<(usize, f64)>,
        nq: usize,
        nv: usize,
    ) -> MimicMap {
        let identity = q_source.len() == nq && v_source.len() == nv;
        MimicMap {
            q_source,
            v_source,
            identity,
            nq,
            nv,
        }
    }

    /// Whether `G = 1`, `q₀ = 0` (no mimic joints in reduced coordinates).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn is_identity(&self) -> bool {
        self.identity
    }

    /// Number of tree configuration coordinates.
    pub fn nq_tree(&self) -> usize {
        self.q_source.len()
    }

    /// Number of tree velocity coordinates.
    pub fn nv_tree(&self) -> usize {
        self.v_source.len()
    }

    /// The model velocity coordinate and multiplier of tree velocity coordinate `t` (the row
    /// of `G`).
    #[inline]
    pub fn velocity_source(&self, t: usize) -> (usize, f64) {
        self.v_source[t]
    }

    /// `q_tree = G q + q₀` (`q` length nq, `out` length nq_tree).
    pub fn expand_configuration<S: Real>(&self, q: &[S], out: &mut [S]) {
        debug_assert_eq!(q.len(), self.nq);
        for (o, &(i, k, b)) in out.iter_mut().zip(&self.q_source) {
            *o = if k == 1.0 && b == 0.0 {
                q[i]
            } else {
                S::from_f64(k) * q[i] + S::from_f64(b)
            };
        }
    }

    /// `v_tree = G v` for any velocity-space vector (q̇, q̈; `out` length nv_tree).
    pub fn expand_velocity<S: Real>(&self, v: &[S], out: &mut [S]) {
        debug_assert_eq!(v.len(), self.nv);
        for (o, &(i, k)) in out.iter_mut().zip(&self.v_source) {
            *o = if k == 1.0 {
                v[i]
            } else {
                S::from_f64(k) * v[i]
            };
        }
    }

    /// `out = Gᵀ f_tree` for a generalized force (`out` length nv).
    pub fn reduce_force<S: Real>(&self, f_tree: &[S], out: &mut [S]) {
        out.fill(S::zero());
        for (&f, &(i, k)) in f_tree.iter().zip(&self.v_source) {
            out[i] += S::from_f64(k) * f;
        }
    }

    /// `out = A_tree G` for a column-major `rows × nv_tree` matrix `a_tree` (`out`: rows × nv).
    pub fn reduce_columns<S: Real>(&self, rows: usize, a_tree: &[S], out: &mut [S]) {
        out.fill(S::zero());
        for (t, &(i, k)) in self.v_source.iter().enumerate() {
            let src = &a_tree[t * rows..(t + 1) * rows];
            let dst = &mut out[i * rows..(i + 1) * rows];
            for (d, s) in dst.iter_mut().zip(src) {
                *d += S::from_f64(k) * *s;
            }
        }
    }

    /// `out = Gᵀ A_tree G` for a column-major `nv_tree × nv_tree` matrix (`out`: nv × nv).
    pub fn reduce_matrix<S: Real>(&self, a_tree: &[S], out: &mut [S]) {
        let (nt, n) = (self.v_source.len(), self.nv);
        out.fill(S::zero());
        for (c, &(jc, kc)) in self.v_source.iter().enumerate() {
            for (r, &(jr, kr)) in self.v_source.iter().enumerate() {
                out[jc * n + jr] += S::from_f64(kr * kc) * a_tree[c * nt + r];
            }
        }
    }
}
