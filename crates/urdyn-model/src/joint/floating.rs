//! Floating (free-flyer) joint: `q = [x, y, z, qx, qy, qz, qw]` (position of the child in the
//! parent frame, m; unit quaternion, **scalar last**), velocity `v = [v; ω]` of the child
//! body in the **child** frame (Pinocchio's `JointModelFreeFlyer`). nq = 7, nv = 6, `S = 1₆`.
//! The configuration space is SE(3) (`ℝ³ × S³`): integrate and difference use its
//! exponential, `X(q ⊕ v) = X(q) exp(v)`.

use super::axis::principal_column;
use super::lie::{coeff4, coeff5, cosc, sinc3};
use super::{
    ArticulatedStep, JointLimits, JointModel, MotionGeometry, RateMatrix, ToParent,
    ldlt_solve_tested,
};
use nalgebra::{Matrix3, Matrix6, Quaternion, UnitQuaternion, Vector3, Vector6};
use urdyn_spatial::{Force, Motion, Transform, skew};

/// Free motion (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Floating;

fn rotation_of(q: &[f64]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[6], q[3], q[4], q[5]))
}

/// The rotation matrix of the quaternion `q[3..7]` (x, y, z, w) normalised, as
/// `R = 1 + s(w[u] + [u]²)` with `u = (x, y, z)`, `s = 2/|q|²` (the normalisation costs one
/// division, no square root).
#[inline(always)]
fn rotation_matrix_of(q: &[f64]) -> Matrix3<f64> {
    let (x, y, z, w) = (q[3], q[4], q[5], q[6]);
    let s = 2.0 / (x * x + y * y + z * z + w * w);
    let (xs, ys, zs) = (x * s, y * s, z * s);
    let (wx, wy, wz) = (w * xs, w * ys, w * zs);
    let (xx, xy, xz) = (x * xs, x * ys, x * zs);
    let (yy, yz, zz) = (y * ys, y * zs, z * zs);
    #[rustfmt::skip]
    let r = Matrix3::new(
        1.0 - (yy + zz), xy - wz,         xz + wy,
        xy + wz,         1.0 - (xx + zz), yz - wx,
        xz - wy,         yz + wx,         1.0 - (xx + yy),
    );
    r
}

impl Floating {
    /// `X_J(q)`: translation `q[0..3]`, rotation of the quaternion `q[3..7]`.
    #[inline(always)]
    pub(crate) fn motion_transform(q: &[f64]) -> Transform {
        Transform::new(rotation_matrix_of(q), Vector3::new(q[0], q[1], q[2]))
    }
}

/// `V(φ) = I + (1 − cos θ)/θ² [φ] + (θ − sin θ)/θ³ [φ]²`, the left Jacobian of SO(3).
fn left_so3(phi: &Vector3<f64>) -> Matrix3<f64> {
    let t = phi.norm();
    let k = skew(phi);
    Matrix3::identity() + k * cosc(t) + k * k * sinc3(t)
}

/// `exp([ρ; φ])` as a transform: `(exp(φ), V(φ) ρ)`.
fn exp6(v: &[f64]) -> Transform {
    let rho = Vector3::new(v[0], v[1], v[2]);
    let phi = Vector3::new(v[3], v[4], v[5]);
    Transform::new(
        UnitQuaternion::from_scaled_axis(phi)
            .to_rotation_matrix()
            .into_inner(),
        left_so3(&phi) * rho,
    )
}

/// The left Jacobian of SE(3) at `[ρ; φ]` (linear first): `[[J(φ), Q(ρ, φ)], [0, J(φ)]]`
/// (Barfoot's form); the right Jacobian is `J_l(−ξ)`.
fn left_se3(v: &[f64; 6]) -> Matrix6<f64> {
    let rho = Vector3::new(v[0], v[1], v[2]);
    let phi = Vector3::new(v[3], v[4], v[5]);
    let t = phi.norm();
    let (p, r) = (skew(&phi), skew(&rho));
    let q = r * 0.5
        + (p * r + r * p + p * r * p) * sinc3(t)
        + (p * p * r + r * p * p - p * r * p * 3.0) * coeff4(t)
        + (p * r * p * p + p * p * r * p) * coeff5(t);
    let j = left_so3(&phi);
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&j);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&j);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&q);
    out
}

fn right_se3(v: &[f64]) -> Matrix6<f64> {
    left_se3(&[-v[0], -v[1], -v[2], -v[3], -v[4], -v[5]])
}

impl JointModel for Floating {
    #[inline(always)]
    fn nq(&self) -> usize {
        7
    }
    #[inline(always)]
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
    fn transform(&self, q: &[f64]) -> Transform {
        Floating::motion_transform(q)
    }
    #[inline]
    fn motion(&self, v: &[f64]) -> Motion {
        Motion::new(
            Vector3::new(v[0], v[1], v[2]),
            Vector3::new(v[3], v[4], v[5]),
        )
    }
    #[inline]
    fn column(&self, k: usize) -> Motion {
        let mut m = Motion::zero();
        if k < 3 {
            m.linear[k] = 1.0;
        } else {
            m.angular[k - 3] = 1.0;
        }
        m
    }
    #[inline(always)]
    fn column_in(&self, k: usize, a_x_child: &Transform) -> Motion {
        // Columns of S = 1₆: the child's axes as translations, then as rotations.
        if k < 3 {
            Motion::new(principal_column(&a_x_child.rotation, k), Vector3::zeros())
        } else {
            let w = principal_column(&a_x_child.rotation, k - 3);
            Motion::new(a_x_child.translation.cross(&w), w)
        }
    }
    #[inline(always)]
    fn columns_in(&self, a_x_child: &Transform, out: &mut [f64]) {
        // Column k < 3: [r_k; 0]; column 3 + k: [p × r_k; r_k], r_k the k-th column of R.
        let (r, p) = (&a_x_child.rotation, &a_x_child.translation);
        let out = &mut out[..36];
        for k in 0..3 {
            let w = principal_column(r, k);
            let pw = p.cross(&w);
            out[6 * k..6 * k + 6].copy_from_slice(&[w.x, w.y, w.z, 0.0, 0.0, 0.0]);
            out[18 + 6 * k..24 + 6 * k].copy_from_slice(&[pw.x, pw.y, pw.z, w.x, w.y, w.z]);
        }
    }
    #[inline]
    fn project(&self, f: &Force, k: usize) -> f64 {
        if k < 3 { f.linear[k] } else { f.angular[k - 3] }
    }
    fn neutral(&self, q: &mut [f64]) {
        q[..7].copy_from_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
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
    fn integrate(&self, q: &[f64], v: &[f64], out: &mut [f64]) {
        let rot = rotation_of(q);
        let e = exp6(v);
        let dp = rot * e.translation;
        let new_rot = rot * UnitQuaternion::from_scaled_axis(Vector3::new(v[3], v[4], v[5]));
        for k in 0..3 {
            out[k] = q[k] + dp[k];
        }
        out[3..7].copy_from_slice(new_rot.coords.as_slice());
    }
    fn difference(&self, q0: &[f64], q1: &[f64], out: &mut [f64]) {
        let (r0, r1) = (rotation_of(q0), rotation_of(q1));
        let rel = r0.inverse() * r1;
        let phi = rel.scaled_axis();
        let t =
            r0.inverse() * (Vector3::new(q1[0], q1[1], q1[2]) - Vector3::new(q0[0], q0[1], q0[2]));
        let rho = left_so3(&phi).try_inverse().map_or(t, |vi| vi * t);
        out[..3].copy_from_slice(rho.as_slice());
        out[3..6].copy_from_slice(phi.as_slice());
    }
    fn integrate_jacobians(&self, _q: &[f64], v: &[f64]) -> (Matrix6<f64>, Matrix6<f64>) {
        // X(q ⊕ v) = X(q) exp(v): ∂/∂q = Ad(exp(v))⁻¹, ∂/∂v = J_r(v).
        (exp6(v).inverse().motion_matrix(), right_se3(v))
    }
    fn difference_jacobians(&self, q0: &[f64], q1: &[f64]) -> (Matrix6<f64>, Matrix6<f64>) {
        // d = log(X₀⁻¹X₁): ∂d/∂q₁ = J_r(d)⁻¹, ∂d/∂q₀ = −J_l(d)⁻¹ = −J_r(−d)⁻¹.
        let mut d = [0.0; 6];
        self.difference(q0, q1, &mut d);
        let inv = |m: Matrix6<f64>| m.try_inverse().unwrap_or_else(Matrix6::zeros);
        (-inv(left_se3(&d)), inv(right_se3(&d)))
    }
    fn unit_quaternion(&self) -> Option<usize> {
        Some(3)
    }
    fn rate_matrix(&self, q: &[f64]) -> RateMatrix {
        // ṗ = R v, and with the quaternion as [x, y, z, w]: q̇ = ½ q ⊗ (ω, 0).
        let r = rotation_of(q).to_rotation_matrix().into_inner();
        let mut m = RateMatrix::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        m.fixed_view_mut::<4, 3>(3, 3)
            .copy_from(&quaternion_rate(q));
        m
    }
    fn rate_matrix_dot(&self, q: &[f64], v: &[f64]) -> RateMatrix {
        // d/dt R = R [ω]; d/dt of the quaternion block is the same block at q̇_quat.
        let r = rotation_of(q).to_rotation_matrix().into_inner();
        let w = Vector3::new(v[3], v[4], v[5]);
        let qd = quaternion_rate(q) * w;
        let dq = [0.0, 0.0, 0.0, qd[0], qd[1], qd[2], qd[3]];
        let mut m = RateMatrix::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(r * skew(&w)));
        m.fixed_view_mut::<4, 3>(3, 3)
            .copy_from(&quaternion_rate(&dq));
        m
    }
    #[inline(always)]
    fn aba_backward(
        &self,
        ia: &Matrix6<f64>,
        pa: &Force,
        _c: &Motion,
        tau: &[f64],
        step: &mut ArticulatedStep,
        to_parent: bool,
    ) -> Result<ToParent, f64> {
        // S = 1₆ (child frame): U = D = Iᴬ and u = τ − pᴬ. The forward step needs only
        // D⁻¹u (q̈ = D⁻¹(u − Uᵀa′) = D⁻¹u − a′), solved here without forming D⁻¹, and the
        // parent receives Iᵃ = Iᴬ − Iᴬ D⁻¹ Iᴬ = 0 and pᵃ = pᴬ + Iᵃc + U D⁻¹ u = τ exactly.
        let tau = Vector6::from_column_slice(&tau[..6]);
        let uvec = tau - pa.to_vector();
        let mut scale = [0.0; 6];
        for k in 0..6 {
            scale[k] = ia[(k, k)];
        }
        step.d_inv_u = ldlt_solve_tested(ia, &uvec, &scale).map_err(|(_, pivot)| pivot)?;
        step.u_vec = uvec;
        Ok(to_parent.then(|| (Matrix6::zeros(), tau)))
    }
    #[inline(always)]
    fn aba_forward(&self, step: &ArticulatedStep, a: &Motion, qdd: &mut [f64]) -> Motion {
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
fn quaternion_rate(q: &[f64]) -> nalgebra::Matrix4x3<f64> {
    let (x, y, z, w) = (q[3], q[4], q[5], q[6]);
    nalgebra::Matrix4x3::new(
        w, -z, y, //
        z, w, -x, //
        -y, x, w, //
        -x, -y, -z,
    ) * 0.5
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
            let expected = rotation_of(&q).to_rotation_matrix().into_inner();
            assert!(
                (rotation_matrix_of(&q) - expected).abs().max() < 1e-14,
                "{q:?}"
            );
        }
    }
}
