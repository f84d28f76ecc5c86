//! Spatial inertia of a rigid body.

use crate::products::{add3, cross, mul3, scale3, sub3};
use crate::{Force, Motion, Real, Transform, skew};
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::ops::{Add, AddAssign};

/// Spatial inertia of a rigid body expressed in some frame `A`.
///
/// Stored as mass `m` (kg), first moment `h = m·c` (kg·m, `c` the centre of mass in `A`) and
/// rotational inertia `Ī` (kg·m²) **about the origin of `A`**, in `A`'s axes. In this form the
/// inertia of several bodies expressed in one frame is the plain sum of their inertias.
/// As a 6×6 matrix acting on `[v; ω]`: `[[m 1, −[h]], [[h], Ī]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia<S: Real = f64> {
    /// Mass `m`, kg.
    pub mass: S,
    /// First moment of mass `h = m c`, kg·m.
    pub first_moment: Vector3<S>,
    /// Rotational inertia about the frame origin, `Ī = I_c − m [c]²`, kg·m².
    pub rotational: Matrix3<S>,
}

impl<S: Real> Default for SpatialInertia<S> {
    fn default() -> Self {
        Self::zero()
    }
}

impl<S: Real> SpatialInertia<S> {
    /// The inertia of nothing (zero mass).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn zero() -> Self {
        Self {
            mass: S::zero(),
            first_moment: Vector3::zeros(),
            rotational: Matrix3::zeros(),
        }
    }

    /// From mass (kg), centre of mass `c` (m, in `A`) and rotational inertia `I_c` about the
    /// centre of mass (kg·m², in `A`'s axes).
    pub fn from_mass_com_inertia(mass: S, com: Vector3<S>, inertia_com: Matrix3<S>) -> Self {
        let sc = skew(&com);
        Self {
            mass,
            first_moment: com * mass,
            rotational: inertia_com - sc * sc * mass,
        }
    }

    /// The ten dynamic parameters `[m, hₓ, h_y, h_z, Īxx, Īxy, Īyy, Īxz, Īyz, Īzz]` (mass,
    /// first moment `h = m c`, rotational inertia about the frame origin; Pinocchio's
    /// `toDynamicParameters` order), in which inverse dynamics is linear.
    pub fn to_dynamic_parameters(&self) -> [S; 10] {
        let (h, i) = (&self.first_moment, &self.rotational);
        [
            self.mass,
            h.x,
            h.y,
            h.z,
            i[(0, 0)],
            i[(0, 1)],
            i[(1, 1)],
            i[(0, 2)],
            i[(1, 2)],
            i[(2, 2)],
        ]
    }

    /// The inertia of ten dynamic parameters (the inverse of
    /// [`to_dynamic_parameters`](Self::to_dynamic_parameters)).
    pub fn from_dynamic_parameters(p: &[S; 10]) -> Self {
        Self {
            mass: p[0],
            first_moment: Vector3::new(p[1], p[2], p[3]),
            rotational: Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]),
        }
    }

    /// Centre of mass in `A` (m); `None` for a massless body.
    pub fn com(&self) -> Option<Vector3<S>> {
        (self.mass.re() > 0.0).then(|| self.first_moment / self.mass)
    }

    /// Rotational inertia about the centre of mass, `I_c = Ī + m [c]²` (kg·m²); the zero matrix
    /// for a massless body.
    pub fn inertia_about_com(&self) -> Matrix3<S> {
        match self.com() {
            Some(c) => {
                let sc = skew(&c);
                self.rotational + sc * sc * self.mass
            }
            None => self.rotational,
        }
    }

    /// Momentum `I·m = [m v − h × ω; Ī ω + h × v]` of a body moving with `m` (both in `A`).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn apply(&self, m: &Motion<S>) -> Force<S> {
        Force {
            linear: sub3(
                &scale3(&m.linear, self.mass),
                &cross(&self.first_moment, &m.angular),
            ),
            angular: add3(
                &mul3(&self.rotational, &m.angular),
                &cross(&self.first_moment, &m.linear),
            ),
        }
    }

    /// [`apply`](Self::apply) to a pure rotation `[0; ω]`: `[−h × ω; Ī ω]`, without the
    /// products of the zero half (which IEEE arithmetic does not fold).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn apply_angular(&self, w: &Vector3<S>) -> Force<S> {
        Force {
            linear: -cross(&self.first_moment, w),
            angular: mul3(&self.rotational, w),
        }
    }

    /// [`apply`](Self::apply) to a pure translation `[v; 0]`: `[m v; h × v]`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn apply_linear(&self, v: &Vector3<S>) -> Force<S> {
        Force {
            linear: scale3(v, self.mass),
            angular: cross(&self.first_moment, v),
        }
    }

    /// Kinetic energy `½ mᵀ I m`, J.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn kinetic_energy(&self, m: &Motion<S>) -> S {
        S::from_f64(0.5) * m.dot(&self.apply(m))
    }

    /// This inertia (given about a point `B`) taken about `A`, where `d = B − A` and the axes
    /// are the same: `m' = m`, `h' = h + m d`, `Ī' = Ī − (d wᵀ + w dᵀ) + (2 h·d + m d·d) 1`
    /// with `w = h + ½ m d` (the parallel-axis theorem; [`SpatialInertia::transformed`] by a
    /// pure translation `d`, without the rotation's products).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn translated(&self, d: &Vector3<S>) -> SpatialInertia<S> {
        let m = self.mass;
        let u = self.first_moment;
        let w = u + d * (S::from_f64(0.5) * m);
        let two = S::from_f64(2.0);
        let diag = two * u.dot(d) + m * d.dot(d);
        let i = &self.rotational;
        // The six distinct entries of the symmetric `d wᵀ + w dᵀ` (12 products, not 18).
        let xx = i[(0, 0)] - two * d.x * w.x + diag;
        let yy = i[(1, 1)] - two * d.y * w.y + diag;
        let zz = i[(2, 2)] - two * d.z * w.z + diag;
        let xy = i[(0, 1)] - (d.x * w.y + w.x * d.y);
        let xz = i[(0, 2)] - (d.x * w.z + w.x * d.z);
        let yz = i[(1, 2)] - (d.y * w.z + w.y * d.z);
        SpatialInertia {
            mass: m,
            first_moment: u + d * m,
            rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }

    /// This inertia (given in `B`) in the axes `R = ᴬR_B`, about the same point (`B`'s origin):
    /// `m' = m`, `h' = R h`, `Ī' = R Ī Rᵀ` — [`transformed`](Self::transformed) by a pure
    /// rotation, without the translation's products (which a zero translation would still
    /// compute: `0 · x` is not folded in IEEE arithmetic). 40 multiplications.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn rotated(&self, r: &Matrix3<S>) -> SpatialInertia<S> {
        let half = S::from_f64(0.5);
        let two = S::from_f64(2.0);
        let i = &self.rotational;
        let s22 = i[(2, 2)];
        let (a, b, c, d, e) = (
            i[(0, 0)] - s22,
            i[(0, 1)],
            i[(1, 1)] - s22,
            i[(0, 2)],
            i[(1, 2)],
        );
        let (r0, r1, r2) = (r.column(0), r.column(1), r.column(2));
        let v0 = r0 * (half * a) + r1 * b + r2 * d;
        let v1 = r1 * (half * c) + r2 * e;
        let g = |i: usize, j: usize| r0[i] * v0[j] + r1[i] * v1[j];
        let (xx, yy, zz) = (
            two * g(0, 0) + s22,
            two * g(1, 1) + s22,
            two * g(2, 2) + s22,
        );
        let (xy, xz, yz) = (g(0, 1) + g(1, 0), g(0, 2) + g(2, 0), g(1, 2) + g(2, 1));
        SpatialInertia {
            mass: self.mass,
            first_moment: mul3(r, &self.first_moment),
            rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }

    /// This inertia (given in `B`) expressed in `A`, where `a_x_b` is `B`'s placement in `A`:
    /// `m' = m`, `h' = u + m p` with `u = R h`, and
    /// `Ī' = R Ī Rᵀ − (p wᵀ + w pᵀ) + (2 u·p + m p·p) 1` with `w = u + ½ m p`
    /// (i.e. `R Ī Rᵀ − [u][p] − [p][u] − m[p]²`).
    ///
    /// `R Ī Rᵀ` is formed from the columns `rₖ` of `R` without a matrix product: with
    /// `Ī − Ī₂₂ 1 = [[a, b, d], [b, c, e], [d, e, 0]]` (so `R (Ī − Ī₂₂ 1) Rᵀ = R Ī Rᵀ − Ī₂₂ 1`),
    /// that matrix is `U Vᵀ + V Uᵀ` with `U = [e₀, e₁]`, `V = [½a e₀ + b e₁ + d e₂, ½c e₁ + e e₂]`,
    /// so `R Ī Rᵀ = G + Gᵀ + Ī₂₂ 1` with `G = r₀ v₀ᵀ + r₁ v₁ᵀ`, `vₖ = R Vₖ`. The translation
    /// terms join `G` as `− p wᵀ`: 61 multiplications in all, against 76 for `R Ī` then the
    /// six distinct entries of `(R Ī) Rᵀ`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn transformed(&self, a_x_b: &Transform<S>) -> SpatialInertia<S> {
        let r = &a_x_b.rotation;
        let p = &a_x_b.translation;
        let m = self.mass;
        let u = r * self.first_moment;
        let half = S::from_f64(0.5);
        let w = u + p * (half * m);
        let i = &self.rotational;
        let s22 = i[(2, 2)];
        let (a, b, c, d, e) = (
            i[(0, 0)] - s22,
            i[(0, 1)],
            i[(1, 1)] - s22,
            i[(0, 2)],
            i[(1, 2)],
        );
        let (r0, r1, r2) = (r.column(0), r.column(1), r.column(2));
        let v0 = r0 * (half * a) + r1 * b + r2 * d;
        let v1 = r1 * (half * c) + r2 * e;
        let g = |i: usize, j: usize| r0[i] * v0[j] + r1[i] * v1[j] - p[i] * w[j];
        let two = S::from_f64(2.0);
        let diag = s22 + two * u.dot(p) + m * p.dot(p);
        let (xx, yy, zz) = (
            two * g(0, 0) + diag,
            two * g(1, 1) + diag,
            two * g(2, 2) + diag,
        );
        let (xy, xz, yz) = (g(0, 1) + g(1, 0), g(0, 2) + g(2, 0), g(1, 2) + g(2, 1));
        SpatialInertia {
            mass: m,
            first_moment: u + p * m,
            rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }

    /// The 6×6 matrix `[[m 1, −[h]], [[h], Ī]]` acting on `[v; ω]`.
    pub fn matrix(&self) -> Matrix6<S> {
        let sh = skew(&self.first_moment);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-sh));
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&sh);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rotational);
        m
    }
}

impl SpatialInertia<f64> {
    /// This inertia in the scalar `T` (every entry by [`Real::from_f64`]).
    pub fn cast<T: Real>(&self) -> SpatialInertia<T> {
        SpatialInertia {
            mass: T::from_f64(self.mass),
            first_moment: self.first_moment.map(T::from_f64),
            rotational: self.rotational.map(T::from_f64),
        }
    }
}

impl<S: Real> Add for SpatialInertia<S> {
    type Output = SpatialInertia<S>;
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn add(self, o: SpatialInertia<S>) -> SpatialInertia<S> {
        SpatialInertia {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

impl<S: Real> AddAssign for SpatialInertia<S> {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn add_assign(&mut self, o: SpatialInertia<S>) {
        self.mass += o.mass;
        self.first_moment += o.first_moment;
        // Entry by entry: nalgebra's `+=` is not inlined into the batch kernels.
        for (a, b) in self.rotational.iter_mut().zip(o.rotational.iter()) {
            *a += *b;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rpy_to_matrix;

    /// `transformed` against the 6×6 congruence `X* I X` on many placements and inertias
    /// (including a point mass, whose Ī about its COM is zero).
    #[test]
    fn transform_matches_congruence_on_many_cases() {
        let mut k = 0.0f64;
        for case in 0..50 {
            k += 0.37;
            let ic = if case % 7 == 0 {
                Matrix3::zeros()
            } else {
                let b = Matrix3::new(
                    k.sin(),
                    0.2,
                    k.cos(),
                    -0.1,
                    0.5 * k.sin(),
                    0.3,
                    0.2,
                    k.cos(),
                    0.4,
                );
                b * b.transpose()
            };
            let i = SpatialInertia::from_mass_com_inertia(
                0.5 + case as f64 * 0.1,
                Vector3::new(k.cos(), -0.3 * k, 0.2),
                ic,
            );
            let x = Transform::new(
                rpy_to_matrix(k, -0.6 * k, 2.0 * k),
                Vector3::new(0.3 * k, -k.sin(), 1.5),
            );
            let direct = i.transformed(&x).matrix();
            let congruence = x.act_inertia_matrix(&i.matrix());
            assert!(
                (direct - congruence).norm() < 1e-12 * (1.0 + congruence.norm()),
                "case {case}"
            );
            // The pure rotation and the pure translation against the same congruence.
            let rotation = Transform::new(x.rotation, Vector3::zeros());
            let congruence = rotation.act_inertia_matrix(&i.matrix());
            let direct = i.rotated(&x.rotation).matrix();
            assert!(
                (direct - congruence).norm() < 1e-12 * (1.0 + congruence.norm()),
                "rotated, case {case}"
            );
            // `translated(d)` takes the inertia about `B` to `A = B − d`: the placement of `B`
            // in `A` is the translation `d`.
            let shift = Transform::new(Matrix3::identity(), x.translation);
            let congruence = shift.act_inertia_matrix(&i.matrix());
            let direct = i.translated(&x.translation).matrix();
            assert!(
                (direct - congruence).norm() < 1e-12 * (1.0 + congruence.norm()),
                "translated, case {case}"
            );
        }
    }

    #[test]
    fn transform_matches_matrix_congruence() {
        let i = SpatialInertia::from_mass_com_inertia(
            2.5,
            Vector3::new(0.1, -0.2, 0.3),
            Matrix3::new(0.3, 0.01, 0.02, 0.01, 0.4, -0.03, 0.02, -0.03, 0.5),
        );
        let x = Transform::new(rpy_to_matrix(0.4, 0.2, -1.3), Vector3::new(1.0, 0.5, -0.25));
        let direct = i.transformed(&x).matrix();
        let congruence = x.act_inertia_matrix(&i.matrix());
        assert!((direct - congruence).norm() < 1e-13);
        // The block formula for symmetric operators, on a general (articulated-like) one.
        let mut g = i.matrix();
        g[(0, 4)] += 0.3;
        g[(4, 0)] += 0.3;
        g[(2, 2)] += 0.7;
        g[(1, 5)] -= 0.2;
        g[(5, 1)] -= 0.2;
        assert!((x.act_symmetric_inertia_matrix(&g) - x.act_inertia_matrix(&g)).norm() < 1e-12);
        let m = Motion::new(Vector3::new(0.3, 0.1, -0.2), Vector3::new(1.0, -2.0, 0.5));
        assert!((i.apply(&m).to_vector() - i.matrix() * m.to_vector()).norm() < 1e-14);
        let v = Motion::new(m.linear, Vector3::zeros());
        let w = Motion::new(Vector3::zeros(), m.angular);
        let (fv, fw) = (i.apply_linear(&m.linear), i.apply_angular(&m.angular));
        assert!((fv.to_vector() - i.matrix() * v.to_vector()).norm() < 1e-14);
        assert!((fw.to_vector() - i.matrix() * w.to_vector()).norm() < 1e-14);
        assert!(
            (i.inertia_about_com() - i.transformed(&Transform::identity()).inertia_about_com())
                .norm()
                < 1e-14
        );
    }
}
