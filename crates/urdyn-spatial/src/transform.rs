//! Rigid transforms (elements of SE(3)) and how they act on points, motions, forces and inertias.

use crate::products::{add3, cross, mul3, sub3, tr_mul3};
use crate::{Force, Motion, Real};
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::ops::Mul;

/// Skew-symmetric matrix `[a]` with `[a] b = a × b`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn skew<S: Real>(a: &Vector3<S>) -> Matrix3<S> {
    let o = S::zero();
    Matrix3::new(o, -a.z, a.y, a.z, o, -a.x, -a.y, a.x, o)
}

/// `(sin x, cos x)` of an angle in rad ([`Real::sin_cos`]; for `f64` within 1 ulp).
///
/// The hot paths evaluate one per revolute joint per call; for `f64` this is the FreeBSD/musl
/// kernel (the `libm` crate), about 25 % cheaper here than the platform `sin` + `cos`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn sin_cos<S: Real>(x: S) -> (S, S) {
    x.sin_cos()
}

/// `r · Rot_k(θ)` for the rotation by `θ` about principal axis `k` (0 = x, 1 = y, 2 = z),
/// given `s = sin θ` and `c = cos θ`: only the two columns of `r` orthogonal to axis `k` mix
/// (12 multiplications instead of 27).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn mul_principal_rotation<S: Real>(r: &Matrix3<S>, k: usize, s: S, c: S) -> Matrix3<S> {
    let (c0, c1, c2) = (
        r.column(0).into_owned(),
        r.column(1).into_owned(),
        r.column(2).into_owned(),
    );
    let (n0, n1, n2) = match k {
        0 => (c0, c1 * c + c2 * s, c2 * c - c1 * s),
        1 => (c0 * c - c2 * s, c1, c0 * s + c2 * c),
        _ => (c0 * c + c1 * s, c1 * c - c0 * s, c2),
    };
    Matrix3::from_columns(&[n0, n1, n2])
}

/// `r · p` for a rotation `p` about principal axis `k`, i.e. with row and column `k` of `p`
/// exactly `e_k` (as URDF `rpy` rotations about a single axis are): only the 2×2 block of `p`
/// orthogonal to `k` enters, so two columns of `r` mix (12 multiplications instead of 27).
/// The result equals the full product up to rounding of the terms that are exact zeros.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn mul_axis_rotation<S: Real>(r: &Matrix3<S>, k: usize, p: &Matrix3<S>) -> Matrix3<S> {
    let c0 = Vector3::new(r[(0, 0)], r[(1, 0)], r[(2, 0)]);
    let c1 = Vector3::new(r[(0, 1)], r[(1, 1)], r[(2, 1)]);
    let c2 = Vector3::new(r[(0, 2)], r[(1, 2)], r[(2, 2)]);
    let (n0, n1, n2) = match k {
        0 => (
            c0,
            c1 * p[(1, 1)] + c2 * p[(2, 1)],
            c1 * p[(1, 2)] + c2 * p[(2, 2)],
        ),
        1 => (
            c0 * p[(0, 0)] + c2 * p[(2, 0)],
            c1,
            c0 * p[(0, 2)] + c2 * p[(2, 2)],
        ),
        _ => (
            c0 * p[(0, 0)] + c1 * p[(1, 0)],
            c0 * p[(0, 1)] + c1 * p[(1, 1)],
            c2,
        ),
    };
    Matrix3::from_columns(&[n0, n1, n2])
}

/// `Rot_k(θ)` about principal axis `k` (0 = x, 1 = y, 2 = z) from `s = sin θ`, `c = cos θ`.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn principal_rotation<S: Real>(k: usize, s: S, c: S) -> Matrix3<S> {
    let (o, l) = (S::zero(), S::one());
    match k {
        0 => Matrix3::new(l, o, o, o, c, -s, o, s, c),
        1 => Matrix3::new(c, o, s, o, l, o, -s, o, c),
        _ => Matrix3::new(c, -s, o, s, c, o, o, o, l),
    }
}

/// `R M Rᵀ` for a **symmetric** `M`: `R M` in full, then the six distinct entries of the
/// symmetric result (45 multiplications instead of 54).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn rotate_symmetric<S: Real>(r: &Matrix3<S>, m: &Matrix3<S>) -> Matrix3<S> {
    let t = r * m;
    let e =
        |i: usize, j: usize| t[(i, 0)] * r[(j, 0)] + t[(i, 1)] * r[(j, 1)] + t[(i, 2)] * r[(j, 2)];
    let (xx, yy, zz, xy, xz, yz) = (e(0, 0), e(1, 1), e(2, 2), e(0, 1), e(0, 2), e(1, 2));
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// Rotation matrix for a rotation of `angle` rad about the **unit** vector `axis` (Rodrigues).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn rotation_about_axis<S: Real>(axis: &Vector3<S>, angle: S) -> Matrix3<S> {
    let (s, c) = sin_cos(angle);
    let k = skew(axis);
    Matrix3::identity() + k * s + k * k * (S::one() - c)
}

/// URDF roll-pitch-yaw to a rotation matrix: `R = Rz(yaw) · Ry(pitch) · Rx(roll)` (fixed axes
/// x, y, z applied in that order), angles in rad.
pub fn rpy_to_matrix(roll: f64, pitch: f64, yaw: f64) -> Matrix3<f64> {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// Placement `ᴬX_B` of a frame `B` relative to a frame `A`: `x_A = rotation · x_B + translation`.
///
/// Composition reads left to right like the math: `a_x_b * b_x_c = a_x_c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform<S: Real = f64> {
    /// `ᴬR_B`: columns are `B`'s axes in `A` coordinates.
    pub rotation: Matrix3<S>,
    /// `ᴬp_B`: origin of `B` in `A` coordinates, m.
    pub translation: Vector3<S>,
}

impl<S: Real> Default for Transform<S> {
    fn default() -> Self {
        Self::identity()
    }
}

impl<S: Real> Transform<S> {
    /// The identity placement.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn identity() -> Self {
        Self {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// Builds a placement from `ᴬR_B` and `ᴬp_B`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn new(rotation: Matrix3<S>, translation: Vector3<S>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// The inverse placement `ᴮX_A`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn inverse(&self) -> Self {
        let rt = self.rotation.transpose();
        Self {
            rotation: rt,
            translation: -(rt * self.translation),
        }
    }

    /// `self⁻¹ · other` without forming the inverse: from `ᴬX_B` and `ᴬX_C`, returns `ᴮX_C`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn inverse_times(&self, other: &Transform<S>) -> Transform<S> {
        let rt = self.rotation.transpose();
        Transform {
            rotation: rt * other.rotation,
            translation: rt * (other.translation - self.translation),
        }
    }

    /// Maps a point from `B` to `A` coordinates.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn act_point(&self, x: &Vector3<S>) -> Vector3<S> {
        self.rotation * x + self.translation
    }

    /// Maps a point from `A` to `B` coordinates.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn inv_act_point(&self, x: &Vector3<S>) -> Vector3<S> {
        self.rotation.transpose() * (x - self.translation)
    }

    /// Motion expressed in `B` → the same motion expressed in `A`:
    /// `ω_A = R ω_B`, `v_A = R v_B + p × ω_A`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn act_motion(&self, m: &Motion<S>) -> Motion<S> {
        let w = mul3(&self.rotation, &m.angular);
        Motion {
            linear: add3(
                &mul3(&self.rotation, &m.linear),
                &cross(&self.translation, &w),
            ),
            angular: w,
        }
    }

    /// Motion expressed in `A` → the same motion expressed in `B`:
    /// `ω_B = Rᵀ ω_A`, `v_B = Rᵀ (v_A − p × ω_A)`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn inv_act_motion(&self, m: &Motion<S>) -> Motion<S> {
        let r = &self.rotation;
        Motion {
            linear: tr_mul3(r, &sub3(&m.linear, &cross(&self.translation, &m.angular))),
            angular: tr_mul3(r, &m.angular),
        }
    }

    /// Force expressed in `B` → the same force expressed in `A`:
    /// `f_A = R f_B`, `n_A = R n_B + p × f_A`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn act_force(&self, f: &Force<S>) -> Force<S> {
        let lin = mul3(&self.rotation, &f.linear);
        Force {
            linear: lin,
            angular: add3(
                &mul3(&self.rotation, &f.angular),
                &cross(&self.translation, &lin),
            ),
        }
    }

    /// Force expressed in `A` → the same force expressed in `B`:
    /// `f_B = Rᵀ f_A`, `n_B = Rᵀ (n_A − p × f_A)`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn inv_act_force(&self, f: &Force<S>) -> Force<S> {
        let r = &self.rotation;
        Force {
            linear: tr_mul3(r, &f.linear),
            angular: tr_mul3(r, &sub3(&f.angular, &cross(&self.translation, &f.linear))),
        }
    }

    /// The 6×6 motion transform `ᴬX_B` acting on `[v; ω]`: `[[R, [p]R], [0, R]]`.
    pub fn motion_matrix(&self) -> Matrix6<S> {
        let r = self.rotation;
        let pr = crate::skew(&self.translation) * r;
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        x.fixed_view_mut::<3, 3>(0, 3).copy_from(&pr);
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
        x
    }

    /// The twist `ξ = log₆(X)` with `exp₆(ξ) = X` (`[v; ω]`, the placement reached after unit
    /// time at constant body twist ξ): `ω = log₃(R)` (|ω| < π), `v = V(ω)⁻¹ p` with
    /// `V⁻¹ = I − ½[ω] + (1/θ²)(1 − θ sin θ / (2(1 − cos θ)))[ω]²`. Series below 1e-4 rad²
    /// (where the closed forms cancel), and no square root at θ = 0, so derivative types stay
    /// exact at the identity.
    pub fn log6(&self) -> Motion<S> {
        let r = &self.rotation;
        let half = S::from_f64(0.5);
        // sin θ · u and cos θ.
        let w = Vector3::new(
            r[(2, 1)] - r[(1, 2)],
            r[(0, 2)] - r[(2, 0)],
            r[(1, 0)] - r[(0, 1)],
        ) * half;
        let c = (r[(0, 0)] + r[(1, 1)] + r[(2, 2)] - S::one()) * half;
        let s2 = w.dot(&w);
        let omega = if s2.re() < 1e-8 && c.re() > 0.0 {
            // θ / sin θ = 1 + θ²/6 + 7θ⁴/360, θ² ≈ s² (error O(s⁶)).
            w * (S::one() + s2 / S::from_f64(6.0) + s2 * s2 * S::from_f64(7.0 / 360.0))
        } else {
            let s = s2.sqrt();
            w * (s.atan2(c) / s)
        };
        let t2 = omega.dot(&omega);
        let k = if t2.re() < 1e-4 {
            S::from_f64(1.0 / 12.0) + t2 / S::from_f64(720.0) + t2 * t2 / S::from_f64(30240.0)
        } else {
            let t = t2.sqrt();
            let (sn, cs) = (t.sin(), t.cos());
            (S::one() - t * sn / (S::from_f64(2.0) * (S::one() - cs))) / t2
        };
        let p = &self.translation;
        let wp = omega.cross(p);
        let v = p - wp * half + omega.cross(&wp) * k;
        Motion {
            linear: v,
            angular: omega,
        }
    }

    /// Expresses in `A` a **symmetric** 6×6 force-from-motion operator (an articulated-body
    /// inertia) given in `B`, by 3×3 blocks: with `I_B = [[A, B], [Bᵀ, C]]`, `A' = R A Rᵀ`,
    /// `B' = R B Rᵀ`, `C' = R C Rᵀ`, the result is `[[A', B' − A'[p]], [·, C' + [p]B' − B'ᵀ[p] − [p]A'[p]]]`.
    /// Same value as [`Transform::act_inertia_matrix`] at a fraction of the cost.
    pub fn act_symmetric_inertia_matrix(&self, i_b: &Matrix6<S>) -> Matrix6<S> {
        let r = &self.rotation;
        let p = &self.translation;
        let a: Matrix3<S> = i_b.fixed_view::<3, 3>(0, 0).into_owned();
        let b: Matrix3<S> = i_b.fixed_view::<3, 3>(0, 3).into_owned();
        let c: Matrix3<S> = i_b.fixed_view::<3, 3>(3, 3).into_owned();
        let a1 = rotate_symmetric(r, &a);
        let b1 = r * b * r.transpose();
        let c1 = rotate_symmetric(r, &c);
        // A'[p] row by row (row · [p] = (row × p)ᵀ), [p]B' and [p](A'[p]) column by column.
        let a1p = Matrix3::from_rows(&[
            a1.row(0).transpose().cross(p).transpose(),
            a1.row(1).transpose().cross(p).transpose(),
            a1.row(2).transpose().cross(p).transpose(),
        ]);
        let bl = b1 - a1p;
        let pb = Matrix3::from_columns(&[
            p.cross(&b1.column(0)),
            p.cross(&b1.column(1)),
            p.cross(&b1.column(2)),
        ]);
        let pap = Matrix3::from_columns(&[
            p.cross(&a1p.column(0)),
            p.cross(&a1p.column(1)),
            p.cross(&a1p.column(2)),
        ]);
        let cl = c1 + pb + pb.transpose() - pap;
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a1);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&bl);
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&bl.transpose());
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&cl);
        out
    }

    /// Expresses in `A` a 6×6 force-from-motion operator (e.g. an articulated-body inertia)
    /// given in `B`: `I_A = ᴬX*_B · I_B · ᴮX_A`, with `ᴬX*_B = (ᴮX_A)ᵀ`.
    pub fn act_inertia_matrix(&self, i_b: &Matrix6<S>) -> Matrix6<S> {
        // ᴮX_A = inverse().motion_matrix(); ᴬX*_B = its transpose.
        let x_ba = self.inverse().motion_matrix();
        x_ba.transpose() * i_b * x_ba
    }
}

impl Transform<f64> {
    /// This placement in the scalar `T` (every entry by [`Real::from_f64`]).
    pub fn cast<T: Real>(&self) -> Transform<T> {
        Transform {
            rotation: self.rotation.map(T::from_f64),
            translation: self.translation.map(T::from_f64),
        }
    }
}

impl<S: Real> Mul for Transform<S> {
    type Output = Transform<S>;
    /// `a_x_b * b_x_c = a_x_c`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn mul(self, o: Transform<S>) -> Transform<S> {
        // nalgebra's operators here: written out (`products::mul33`), FK took 5 % more
        // instructions.
        Transform {
            rotation: self.rotation * o.rotation,
            translation: self.rotation * o.translation + self.translation,
        }
    }
}

impl<S: Real> Mul<&Transform<S>> for &Transform<S> {
    type Output = Transform<S>;
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn mul(self, o: &Transform<S>) -> Transform<S> {
        *self * *o
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Transform {
        Transform::new(rpy_to_matrix(0.3, -0.7, 1.1), Vector3::new(0.2, -0.5, 0.9))
    }

    #[test]
    fn actions_match_matrices() {
        let x = sample();
        let m = Motion::new(Vector3::new(1.0, 2.0, 3.0), Vector3::new(-0.4, 0.5, 0.6));
        let f = Force::new(Vector3::new(0.1, -2.0, 0.3), Vector3::new(0.7, 0.5, -0.6));
        let xm = x.motion_matrix();
        assert!((x.act_motion(&m).to_vector() - xm * m.to_vector()).norm() < 1e-14);
        let xf = x.inverse().motion_matrix().transpose();
        assert!((x.act_force(&f).to_vector() - xf * f.to_vector()).norm() < 1e-14);
        let back = x.inv_act_motion(&x.act_motion(&m));
        assert!((back.to_vector() - m.to_vector()).norm() < 1e-14);
        let back = x.inv_act_force(&x.act_force(&f));
        assert!((back.to_vector() - f.to_vector()).norm() < 1e-14);
        // Power is frame independent.
        assert!((x.act_motion(&m).dot(&x.act_force(&f)) - m.dot(&f)).abs() < 1e-13);
    }

    #[test]
    fn rpy_matches_axis_rotations() {
        let r = rpy_to_matrix(0.3, -0.7, 1.1);
        let rz = rotation_about_axis(&Vector3::z(), 1.1);
        let ry = rotation_about_axis(&Vector3::y(), -0.7);
        let rx = rotation_about_axis(&Vector3::x(), 0.3);
        assert!((r - rz * ry * rx).norm() < 1e-14);
    }

    #[test]
    fn cross_matrices_are_dual() {
        let m = Motion::new(Vector3::new(1.0, 2.0, 3.0), Vector3::new(-0.4, 0.5, 0.6));
        assert!((m.cross_force_matrix() + m.cross_matrix().transpose()).norm() < 1e-15);
    }
}
