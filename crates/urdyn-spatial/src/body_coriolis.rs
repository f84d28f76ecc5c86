//! The body Coriolis matrix of a moving rigid body, in structured form.

use crate::products::{add_assign33, add3, cross, dot3, mul3, tr_mul3};
use crate::{Force, Motion, Real, SpatialInertia, skew};
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::ops::AddAssign;

/// The body Coriolis matrix `B = ½[(v×*) I − I (v×ₘ) + (I v)×̄*]` of a body of spatial inertia
/// `I` moving with spatial velocity `v` (both in one frame `A`), where `(f×̄*) m := m ×* f`.
/// It satisfies `B v = v ×* I v` and `B + Bᵀ = İ` (the rate of `I` in `A`), which is what the
/// Christoffel Coriolis matrix and the RNEA derivatives need (Echeandia & Wensing 2021).
///
/// As a 6×6 matrix on `[v; ω]` it has a zero top-left block and skew off-diagonal blocks:
/// with `I = [[m 1, −[h]], [[h], Ī]]`, `v = [v; ω]` and `I v = [f; n]`,
/// `B = [[0, [b₁₂]], [[b₂₁], B₂₂]]` where `b₁₂ = −½(ω × h + m v + f)`,
/// `b₂₁ = ½(ω × h + m v − f)` and
/// `B₂₂ = ½([ω]Ī − Ī[ω] − [v][h] − [h][v] − [n])`
/// (from `[a][b] − [b][a] = [a × b]`). It is stored as those 15 numbers, so the composite of
/// a subtree (a plain sum in one frame) and the products `B m`, `Bᵀ m` cost a fraction of
/// the 6×6 forms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyCoriolis<S: Real = f64> {
    /// `b₁₂`: the top-right block is `[b₁₂]`.
    pub b12: Vector3<S>,
    /// `b₂₁`: the bottom-left block is `[b₂₁]`.
    pub b21: Vector3<S>,
    /// The bottom-right block.
    pub b22: Matrix3<S>,
}

impl<S: Real> Default for BodyCoriolis<S> {
    fn default() -> Self {
        Self::zero()
    }
}

impl<S: Real> BodyCoriolis<S> {
    /// The zero matrix (a body at rest, or no body).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn zero() -> Self {
        Self {
            b12: Vector3::zeros(),
            b21: Vector3::zeros(),
            b22: Matrix3::zeros(),
        }
    }

    /// `B` of inertia `inertia` moving with `v` (both in the same frame).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn new(inertia: &SpatialInertia<S>, v: &Motion<S>) -> Self {
        let (w, vl) = (&v.angular, &v.linear);
        let h = &inertia.first_moment;
        let m = inertia.mass;
        let Force {
            linear: f,
            angular: n,
        } = inertia.apply(v); // I v
        let wh_mv = w.cross(h) + vl * m;
        // [ω]Ī − Ī[ω] = A + Aᵀ with A = [ω]Ī (Ī symmetric); [v][h] + [h][v] = h vᵀ + v hᵀ
        // − 2 (v·h) 1 (from [a][b] = b aᵀ − (a·b) 1). Both symmetric; −[n] is the skew part.
        let a = skew(w) * inertia.rotational;
        let d = vl.dot(h);
        let sym = |i: usize, j: usize| a[(i, j)] + a[(j, i)] - (h[i] * vl[j] + vl[i] * h[j]);
        let (xx, yy, zz) = (sym(0, 0) + d + d, sym(1, 1) + d + d, sym(2, 2) + d + d);
        let (xy, xz, yz) = (sym(0, 1), sym(0, 2), sym(1, 2));
        #[rustfmt::skip]
        let b22 = Matrix3::new(
            xx,        xy + n.z,  xz - n.y,
            xy - n.z,  yy,        yz + n.x,
            xz + n.y,  yz - n.x,  zz,
        ) * S::from_f64(0.5);
        Self {
            b12: (wh_mv + f) * S::from_f64(-0.5),
            b21: (wh_mv - f) * S::from_f64(0.5),
            b22,
        }
    }

    /// This matrix (given about a point `B`) taken about `A`, where `d = B − A` and the axes
    /// are the same: `B' = Xᵀ B X` with `X` the motion transform from `A` to `B`, which keeps
    /// `b₁₂`, `b₂₁` and gives `B₂₂' = B₂₂ + [d][b₁₂] − [b₂₁][d]`
    /// `= B₂₂ + b₁₂ dᵀ − d b₂₁ᵀ + (b₂₁·d − b₁₂·d) 1`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn translated(&self, d: &Vector3<S>) -> BodyCoriolis<S> {
        // (B₂₂ + b₁₂ dᵀ) − d b₂₁ᵀ entry by entry, in the order of nalgebra's operators.
        // Entry by entry without a closure (a closure is a function of its own, not inlined
        // into the batch kernels).
        let (b, u, w) = (self.b22.as_slice(), &self.b12, &self.b21);
        let mut e = [S::zero(); 9];
        for j in 0..3 {
            for i in 0..3 {
                e[i + 3 * j] = (b[i + 3 * j] + u[i] * d[j]) - d[i] * w[j];
            }
        }
        let mut b22 = Matrix3::from_column_slice(&e);
        let diag = dot3(&self.b21, d) - dot3(&self.b12, d);
        b22[(0, 0)] += diag;
        b22[(1, 1)] += diag;
        b22[(2, 2)] += diag;
        BodyCoriolis {
            b12: self.b12,
            b21: self.b21,
            b22,
        }
    }

    /// `B m` (a force in the frame of `B`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn apply(&self, m: &Motion<S>) -> Force<S> {
        Force {
            linear: cross(&self.b12, &m.angular),
            angular: add3(&cross(&self.b21, &m.linear), &mul3(&self.b22, &m.angular)),
        }
    }

    /// `Bᵀ m` (a force in the frame of `B`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn apply_transpose(&self, m: &Motion<S>) -> Force<S> {
        Force {
            linear: cross(&m.angular, &self.b21),
            angular: add3(
                &cross(&m.linear, &self.b12),
                &tr_mul3(&self.b22, &m.angular),
            ),
        }
    }

    /// `k B`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn scaled(&self, k: S) -> BodyCoriolis<S> {
        let mut b22 = self.b22;
        for x in b22.as_mut_slice() {
            *x *= k;
        }
        BodyCoriolis {
            b12: crate::products::scale3(&self.b12, k),
            b21: crate::products::scale3(&self.b21, k),
            b22,
        }
    }

    /// The 6×6 matrix acting on `[v; ω]`.
    pub fn matrix(&self) -> Matrix6<S> {
        let mut b = Matrix6::zeros();
        b.fixed_view_mut::<3, 3>(0, 3).copy_from(&skew(&self.b12));
        b.fixed_view_mut::<3, 3>(3, 0).copy_from(&skew(&self.b21));
        b.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.b22);
        b
    }
}

impl<S: Real> AddAssign for BodyCoriolis<S> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn add_assign(&mut self, o: BodyCoriolis<S>) {
        self.b12 = add3(&self.b12, &o.b12);
        self.b21 = add3(&self.b21, &o.b21);
        add_assign33(&mut self.b22, &o.b22);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

    /// `(v×*)` as a 6×6 matrix on `[f; n]`, from the definition `v ×* f = [ω × f; ω × n + v × f]`.
    fn cross_force_matrix(v: &Motion) -> Matrix6<f64> {
        let mut x = Matrix6::zeros();
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            x.set_column(k, &v.cross_force(&Force::from_vector(&e)).to_vector());
        }
        x
    }

    fn cross_motion_matrix(v: &Motion) -> Matrix6<f64> {
        let mut x = Matrix6::zeros();
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            x.set_column(k, &v.cross(&Motion::from_vector(&e)).to_vector());
        }
        x
    }

    /// `translated`, written out entry by entry, gives nalgebra's operator expression bit for bit.
    #[test]
    fn translated_equals_the_operator_expression_bit_for_bit() {
        for k in 0..50 {
            let (inertia, v) = sample(0.1 + k as f64 * 0.37);
            let b = BodyCoriolis::new(&inertia, &v);
            let d = Vector3::new(0.3 - 0.01 * k as f64, -1.7, 0.05 * k as f64);
            let mut want = b.b22 + b.b12 * d.transpose() - d * b.b21.transpose();
            let diag = b.b21.dot(&d) - b.b12.dot(&d);
            for i in 0..3 {
                want[(i, i)] += diag;
            }
            assert_eq!(
                b.translated(&d).b22.map(f64::to_bits),
                want.map(f64::to_bits)
            );
        }
    }

    fn sample(seed: f64) -> (SpatialInertia, Motion) {
        let c = Vector3::new(0.3 * seed, -0.2, 0.7);
        let ic = Matrix3::new(
            0.5,
            0.01 * seed,
            -0.02,
            0.01 * seed,
            0.4,
            0.03,
            -0.02,
            0.03,
            0.3,
        );
        let inertia = SpatialInertia::from_mass_com_inertia(1.7 + seed, c, ic);
        let v = Motion::new(
            Vector3::new(0.4, -1.1 * seed, 0.9),
            Vector3::new(-0.6, 0.25, 1.3 * seed),
        );
        (inertia, v)
    }

    /// Against the definition, built from 6×6 cross-product matrices column by column (no
    /// block algebra shared with `new`), and the two identities `B v = v ×* I v`, `Bᵀ` products.
    #[test]
    fn matches_the_definition_and_its_identities() {
        for seed in [0.3, -1.2, 2.5] {
            let (inertia, v) = sample(seed);
            let i6 = inertia.matrix();
            let iv = inertia.apply(&v);
            let mut hbar = Matrix6::zeros(); // (I v)×̄*: m ↦ m ×* (I v)
            for k in 0..6 {
                let mut e = Vector6::zeros();
                e[k] = 1.0;
                hbar.set_column(k, &Motion::from_vector(&e).cross_force(&iv).to_vector());
            }
            let expected =
                (cross_force_matrix(&v) * i6 - i6 * cross_motion_matrix(&v) + hbar) * 0.5;
            let b = BodyCoriolis::new(&inertia, &v);
            assert!((b.matrix() - expected).abs().max() < 1e-13, "seed {seed}");
            let bv = b.apply(&v).to_vector();
            assert!((bv - v.cross_force(&iv).to_vector()).abs().max() < 1e-13);
            let m = Motion::new(Vector3::new(0.1, 0.2, -0.3), Vector3::new(-0.7, 0.5, 0.2));
            let bm = b.apply(&m).to_vector();
            assert!((bm - expected * m.to_vector()).abs().max() < 1e-13);
            let btm = b.apply_transpose(&m).to_vector();
            assert!((btm - expected.transpose() * m.to_vector()).abs().max() < 1e-13);
            let other = BodyCoriolis::new(&sample(seed + 1.0).0, &sample(seed + 1.0).1);
            let mut sum = b;
            sum += other;
            sum += other;
            let both = expected + other.matrix() * 2.0;
            assert!((sum.matrix() - both).abs().max() < 1e-12);
        }
    }
}
