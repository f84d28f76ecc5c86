//! Floating (free-flyer) joint: `q = [x, y, z, qx, qy, qz, qw]` (position of the child in the
//! parent frame, m; unit quaternion, **scalar last**), velocity `v = [v; ω]` of the child
//! body in the **child** frame (Pinocchio's `JointModelFreeFlyer`). nq = 7, nv = 6, `S = 1₆`.
//! The configuration space is SE(3) (`ℝ³ × S³`): integrate and difference use its
//! exponential, `X(q ⊕ v) = X(q) exp(v)`.

use super::axis::principal_column;
use super::lie::{coeff4, coeff5, cos_of_square, cosc, sinc, sinc3};
use super::{
    ArticulatedStep, JointLimits, JointModel, MotionGeometry, RateMatrix, ToParent,
    ldlt_solve_tested,
};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector4, Vector6};
use urdyn_spatial::{Force, Motion, Real, Transform, inverse3, inverse6, skew};

/// Free motion (see the module documentation).
/// A free-flyer joint (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Floating;

/// The quaternion `[x, y, z, w]` of `q[3..7]` normalised (any non-zero norm).
fn unit_quaternion_of<S: Real>(q: &[S]) -> Vector4<S> {
    let (x, y, z, w) = (q[3], q[4], q[5], q[6]);
    let inv = S::one() / (x * x + y * y + z * z + w * w).sqrt();
    Vector4::new(x * inv, y * inv, z * inv, w * inv)
}

/// Hamilton product `a ⊗ b` of quaternions stored `[x, y, z, w]`.
fn quaternion_product<S: Real>(a: &Vector4<S>, b: &Vector4<S>) -> Vector4<S> {
    let (av, bv) = (
        Vector3::new(a[0], a[1], a[2]),
        Vector3::new(b[0], b[1], b[2]),
    );
    let v = bv * a[3] + av * b[3] + av.cross(&bv);
    Vector4::new(v.x, v.y, v.z, a[3] * b[3] - av.dot(&bv))
}

/// The unit quaternion of the rotation vector `φ` (angle `|φ|` about `φ/|φ|`):
/// `[sin(θ/2) φ/θ, cos(θ/2)]`, from `θ²/4` so that it stays exact for derivative types at 0.
fn quaternion_exp<S: Real>(phi: &Vector3<S>) -> Vector4<S> {
    let h2 = phi.dot(phi) * S::from_f64(0.25); // (θ/2)²
    let v = phi * (sinc(h2) * S::from_f64(0.5)); // sin(θ/2)/θ = ½ sinc(θ/2)
    Vector4::new(v.x, v.y, v.z, cos_of_square(h2))
}

/// The rotation vector of a unit quaternion `[v, w]` (the shortest: `w ≥ 0`):
/// `φ = 2 atan2(|v|, w) v/|v|`, by its series in `|v|²/w²` near the identity.
fn quaternion_log<S: Real>(q: &Vector4<S>) -> Vector3<S> {
    let q = if q[3].re() < 0.0 { -q } else { *q };
    let (v, w) = (Vector3::new(q[0], q[1], q[2]), q[3]);
    let s2 = v.dot(&v);
    let x = s2 / (w * w);
    // atan(s/w)/s = (1/w) Σ (−x)ᵏ/(2k + 1) for x = s²/w² < 0.01 (20 terms: below 1e-40).
    let scale = if w.re() > 0.0 && x.re() < 0.01 {
        let (mut sum, mut power) = (S::zero(), S::one());
        for k in 0..20 {
            let term = power / S::from_f64(f64::from(2 * k + 1));
            sum += if k % 2 == 0 { term } else { -term };
            power *= x;
        }
        sum / w
    } else {
        let s = s2.sqrt();
        s.atan2(w) / s
    };
    v * (scale + scale)
}

/// The rotation matrix of the quaternion in `q[3..7]` (normalised on the way).
#[cfg_attr(not(debug_assertions), inline(always))]
fn rotation_matrix_of<S: Real>(q: &[S]) -> Matrix3<S> {
    let (x, y, z, w) = (q[3], q[4], q[5], q[6]);
    let s = S::from_f64(2.0) / (x * x + y * y + z * z + w * w);
    let (xs, ys, zs) = (x * s, y * s, z * s);
    let (wx, wy, wz) = (w * xs, w * ys, w * zs);
    let (xx, xy, xz) = (x * xs, x * ys, x * zs);
    let (yy, yz, zz) = (y * ys, y * zs, z * zs);
    let l = S::one();
    #[rustfmt::skip]
    let r = Matrix3::new(
        l - (yy + zz), xy - wz,       xz + wy,
        xy + wz,       l - (xx + zz), yz - wx,
        xz - wy,       yz + wx,       l - (xx + yy),
    );
    r
}

/// The rotation matrix of the rotation vector `φ` (Rodrigues, from `θ²`).
fn rotation_exp<S: Real>(phi: &Vector3<S>) -> Matrix3<S> {
    let t2 = phi.dot(phi);
    let k = skew(phi);
    Matrix3::identity() + k * sinc(t2) + k * k * cosc(t2)
}

impl Floating {
    /// `X_J(q)`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(crate) fn motion_transform<S: Real>(q: &[S]) -> Transform<S> {
        Transform::new(rotation_matrix_of(q), Vector3::new(q[0], q[1], q[2]))
    }
}

/// The left Jacobian of SO(3), `J_l(φ) = 1 + cosc(θ)[φ] + sinc3(θ)[φ]²`.
fn left_so3<S: Real>(phi: &Vector3<S>) -> Matrix3<S> {
    let t2 = phi.dot(phi);
    let k = skew(phi);
    Matrix3::identity() + k * cosc(t2) + k * k * sinc3(t2)
}

/// `exp(v)` of a twist `v = [ρ; φ]` (child frame): `(exp[φ], J_l(φ) ρ)`.
fn exp6<S: Real>(v: &[S]) -> Transform<S> {
    let rho = Vector3::new(v[0], v[1], v[2]);
    let phi = Vector3::new(v[3], v[4], v[5]);
    Transform::new(rotation_exp(&phi), left_so3(&phi) * rho)
}

/// The left Jacobian of SE(3) at `v = [ρ; φ]` (Barfoot's `Q(ρ, φ)` in the top-right block).
fn left_se3<S: Real>(v: &[S; 6]) -> Matrix6<S> {
    let rho = Vector3::new(v[0], v[1], v[2]);
    let phi = Vector3::new(v[3], v[4], v[5]);
    let t2 = phi.dot(&phi);
    let (p, r) = (skew(&phi), skew(&rho));
    let q = r * S::from_f64(0.5)
        + (p * r + r * p + p * r * p) * sinc3(t2)
        + (p * p * r + r * p * p - p * r * p * S::from_f64(3.0)) * coeff4(t2)
        + (p * r * p * p + p * p * r * p) * coeff5(t2);
    let j = left_so3(&phi);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&j);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&j);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&q);
    out
}

/// The right Jacobian of SE(3), `J_r(v) = J_l(−v)`.
fn right_se3<S: Real>(v: &[S]) -> Matrix6<S> {
    left_se3(&[-v[0], -v[1], -v[2], -v[3], -v[4], -v[5]])
}

impl JointModel for Floating {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn nq(&self) -> usize {
        7
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn nv(&self) -> usize {
        6
    }
    fn type_name(&self) -> &'static str {
        "floating"
    }
    fn describe(&self, _num: &dyn Fn(f64) -> String) -> String {
        "6-DoF".into()
    }
    fn coordinate_units(&self) -> &'static [&'static str] {
        &["m", "m", "m", "1", "1", "1", "1"]
    }
    fn velocity_units(&self) -> &'static [&'static str] {
        &["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"]
    }
    fn geometry(&self) -> MotionGeometry {
        MotionGeometry::Free
    }
    fn coordinate_labels(&self) -> &'static [&'static str] {
        &["x", "y", "z", "qx", "qy", "qz", "qw"]
    }
    fn velocity_labels(&self) -> &'static [&'static str] {
        &["vx", "vy", "vz", "wx", "wy", "wz"]
    }
    // Out of line: the placements compose it (see `Joint::place_in_world`), except
    // `Joint::place_in_world_root`, which inlines `Floating::motion_transform` (a floating
    // joint is a child of the world in every model the importer builds).
    #[inline(never)]
    fn transform<S: Real>(&self, q: &[S]) -> Transform<S> {
        Floating::motion_transform(q)
    }
    #[inline]
    fn motion<S: Real>(&self, v: &[S]) -> Motion<S> {
        Motion::new(
            Vector3::new(v[0], v[1], v[2]),
            Vector3::new(v[3], v[4], v[5]),
        )
    }
    #[inline]
    fn column<S: Real>(&self, k: usize) -> Motion<S> {
        let mut m = Motion::zero();
        if k < 3 {
            m.linear[k] = S::one();
        } else {
            m.angular[k - 3] = S::one();
        }
        m
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_in<S: Real>(&self, k: usize, a_x_child: &Transform<S>) -> Motion<S> {
        // Columns of S = 1₆: the child's axes as translations, then as rotations.
        if k < 3 {
            Motion::new(principal_column(&a_x_child.rotation, k), Vector3::zeros())
        } else {
            let w = principal_column(&a_x_child.rotation, k - 3);
            Motion::new(a_x_child.translation.cross(&w), w)
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn column_rotated<S: Real>(&self, k: usize, a_r_child: &Matrix3<S>) -> Motion<S> {
        if k < 3 {
            Motion::new(principal_column(a_r_child, k), Vector3::zeros())
        } else {
            Motion::new(Vector3::zeros(), principal_column(a_r_child, k - 3))
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn columns_rotated<S: Real>(&self, r: &Matrix3<S>, out: &mut [S]) {
        // Column k < 3: [r_k; 0]; column 3 + k: [0; r_k].
        let out = &mut out[..36];
        let o = S::zero();
        for k in 0..3 {
            let w = principal_column(r, k);
            out[6 * k..6 * k + 6].copy_from_slice(&[w.x, w.y, w.z, o, o, o]);
            out[18 + 6 * k..24 + 6 * k].copy_from_slice(&[o, o, o, w.x, w.y, w.z]);
        }
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn columns_in<S: Real>(&self, a_x_child: &Transform<S>, out: &mut [S]) {
        // Column k < 3: [r_k; 0]; column 3 + k: [p × r_k; r_k], r_k the k-th column of R.
        let (r, p) = (&a_x_child.rotation, &a_x_child.translation);
        let out = &mut out[..36];
        for k in 0..3 {
            let w = principal_column(r, k);
            let pw = p.cross(&w);
            let o = S::zero();
            out[6 * k..6 * k + 6].copy_from_slice(&[w.x, w.y, w.z, o, o, o]);
            out[18 + 6 * k..24 + 6 * k].copy_from_slice(&[pw.x, pw.y, pw.z, w.x, w.y, w.z]);
        }
    }
    #[inline]
    fn project<S: Real>(&self, f: &Force<S>, k: usize) -> S {
        if k < 3 { f.linear[k] } else { f.angular[k - 3] }
    }
    fn neutral<S: Real>(&self, q: &mut [S]) {
        q[..6].fill(S::zero());
        q[6] = S::one();
    }
    fn random(&self, _limits: &JointLimits, sample: &mut dyn FnMut() -> f64, q: &mut [f64]) {
        for k in 0..3 {
            q[k] = 2.0 * sample() - 1.0;
        }
        // Shoemake's uniform random quaternion.
        let (u1, u2, u3) = (sample(), sample(), sample());
        let tau = 2.0 * std::f64::consts::PI;
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        q[3] = a * (tau * u2).sin();
        q[4] = a * (tau * u2).cos();
        q[5] = b * (tau * u3).sin();
        q[6] = b * (tau * u3).cos();
    }
    fn integrate<S: Real>(&self, q: &[S], v: &[S], out: &mut [S]) {
        let rot = unit_quaternion_of(q);
        let e = exp6(v);
        let dp = rotation_matrix_of(q) * e.translation;
        let new_rot = quaternion_product(&rot, &quaternion_exp(&Vector3::new(v[3], v[4], v[5])));
        for k in 0..3 {
            out[k] = q[k] + dp[k];
        }
        out[3..7].copy_from_slice(new_rot.as_slice());
    }
    fn difference<S: Real>(&self, q0: &[S], q1: &[S], out: &mut [S]) {
        let (r0, r1) = (unit_quaternion_of(q0), unit_quaternion_of(q1));
        let r0_inv = Vector4::new(-r0[0], -r0[1], -r0[2], r0[3]);
        let phi = quaternion_log(&quaternion_product(&r0_inv, &r1));
        let t = rotation_matrix_of(q0).transpose()
            * (Vector3::new(q1[0], q1[1], q1[2]) - Vector3::new(q0[0], q0[1], q0[2]));
        let rho = inverse3(&left_so3(&phi)).map_or(t, |vi| vi * t);
        out[..3].copy_from_slice(rho.as_slice());
        out[3..6].copy_from_slice(phi.as_slice());
    }
    fn integrate_jacobians<S: Real>(&self, _q: &[S], v: &[S]) -> (Matrix6<S>, Matrix6<S>) {
        // X(q ⊕ v) = X(q) exp(v): ∂/∂q = Ad(exp(v))⁻¹, ∂/∂v = J_r(v).
        (exp6(v).inverse().motion_matrix(), right_se3(v))
    }
    fn difference_jacobians<S: Real>(&self, q0: &[S], q1: &[S]) -> (Matrix6<S>, Matrix6<S>) {
        // d = log(X₀⁻¹X₁): ∂d/∂q₁ = J_r(d)⁻¹, ∂d/∂q₀ = −J_l(d)⁻¹ = −J_r(−d)⁻¹.
        let mut d = [S::zero(); 6];
        self.difference(q0, q1, &mut d);
        let inv = |m: Matrix6<S>| inverse6(&m).unwrap_or_else(Matrix6::zeros);
        (-inv(left_se3(&d)), inv(right_se3(&d)))
    }
    fn unit_quaternion(&self) -> Option<usize> {
        Some(3)
    }
    fn rate_matrix<S: Real>(&self, q: &[S]) -> RateMatrix<S> {
        // ṗ = R v, and with the quaternion as [x, y, z, w]: q̇ = ½ q ⊗ (ω, 0).
        let r = rotation_matrix_of(q);
        let mut m = RateMatrix::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        m.fixed_view_mut::<4, 3>(3, 3)
            .copy_from(&quaternion_rate(q));
        m
    }
    fn rate_matrix_dot<S: Real>(&self, q: &[S], v: &[S]) -> RateMatrix<S> {
        // d/dt R = R [ω]; d/dt of the quaternion block is the same block at q̇_quat.
        let r = rotation_matrix_of(q);
        let w = Vector3::new(v[3], v[4], v[5]);
        let qd = quaternion_rate(q) * w;
        let o = S::zero();
        let dq = [o, o, o, qd[0], qd[1], qd[2], qd[3]];
        let mut m = RateMatrix::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(r * skew(&w)));
        m.fixed_view_mut::<4, 3>(3, 3)
            .copy_from(&quaternion_rate(&dq));
        m
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn aba_backward<S: Real>(
        &self,
        ia: &Matrix6<S>,
        pa: &Force<S>,
        _c: &Motion<S>,
        tau: &[S],
        step: &mut ArticulatedStep<S>,
        to_parent: bool,
    ) -> Result<ToParent<S>, f64> {
        // S = 1₆ (child frame): U = D = Iᴬ and u = τ − pᴬ. The forward step needs only
        // D⁻¹u (q̈ = D⁻¹(u − Uᵀa′) = D⁻¹u − a′), solved here without forming D⁻¹, and the
        // parent receives Iᵃ = Iᴬ − Iᴬ D⁻¹ Iᴬ = 0 and pᵃ = pᴬ + Iᵃc + U D⁻¹ u = τ exactly.
        let tau = Vector6::from_column_slice(&tau[..6]);
        let uvec = tau - pa.to_vector();
        let scale: [S; 6] = std::array::from_fn(|k| ia[(k, k)]);
        step.d_inv_u = ldlt_solve_tested(ia, &uvec, &scale).map_err(|(_, pivot)| pivot)?;
        step.u_vec = uvec;
        Ok(to_parent.then(|| (Matrix6::zeros(), tau)))
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn aba_forward<S: Real>(
        &self,
        step: &ArticulatedStep<S>,
        a: &Motion<S>,
        qdd: &mut [S],
    ) -> Motion<S> {
        // q̈ = D⁻¹u − a′ and a = a′ + S q̈ = D⁻¹u.
        let y = step.d_inv_u;
        let av = a.to_vector();
        for k in 0..6 {
            qdd[k] = y[k] - av[k];
        }
        Motion::from_vector(&y)
    }
}

/// `∂q̇_quat/∂ω` (4 × 3) for the quaternion `[x, y, z, w]` at `q[3..7]`:
/// `q̇ = ½ q ⊗ (ω, 0)`.
fn quaternion_rate<S: Real>(q: &[S]) -> nalgebra::Matrix4x3<S> {
    let (x, y, z, w) = (q[3], q[4], q[5], q[6]);
    nalgebra::Matrix4x3::new(
        w, -z, y, //
        z, w, -x, //
        -y, x, w, //
        -x, -y, -z,
    ) * S::from_f64(0.5)
}

#[cfg(test)]
mod quaternion_tests {
    use super::*;

    /// The direct formula against nalgebra's normalise-then-convert, on quaternions of norm
    /// near and away from one (the configuration check allows |q| within 1e-3 of 1).
    #[test]
    fn rotation_matrix_matches_nalgebra() {
        let mut r = crate::SplitMix64(7);
        for _ in 0..200 {
            let scale = r.uniform(0.5, 2.0);
            let q: Vec<f64> = (0..7).map(|_| r.uniform(-1.0, 1.0) * scale).collect();
            let expected = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                q[6], q[3], q[4], q[5],
            ))
            .to_rotation_matrix()
            .into_inner();
            assert!(
                (rotation_matrix_of(&q) - expected).abs().max() < 1e-14,
                "{q:?}"
            );
        }
    }
}
