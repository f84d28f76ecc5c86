//! Planar joint: motion in the joint frame's xy-plane (URDF `planar`, normal along the joint
//! frame's z). `q = [x, y, θ]` (m, m, rad) with `X_J = Trans(x, y, 0) · Rot_z(θ)`; velocity
//! `v = [vx, vy, ω]` in the **child** frame, so `[ẋ, ẏ] = Rot(θ) [vx, vy]` and `θ̇ = ω`
//! (Pinocchio's `JointModelPlanar`). nq = nv = 3; `S` = columns `eₓ`, `e_y` (linear) and `e_z`
//! (angular). The configuration space is SE(2): integrate and difference use its exponential.
//! A URDF planar joint whose axis is not ±z moves in the plane normal to its axis: the builder
//! turns its joint frame so that this plane is the frame's xy-plane
//! ([`planar_joint_frame`](crate::planar_joint_frame)).

use super::lie::{cosc, sinc, sinc3};
use super::{JointLimits, JointModel, MotionGeometry, RateMatrix};
use nalgebra::{Matrix2, Matrix3, Matrix6, Vector2, Vector3};
use urdyn_spatial::{Force, Motion, Transform, sin_cos};

/// Planar motion (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planar;

/// `(R(θ), p)` of an SE(2) element.
fn pose(q: &[f64]) -> (Matrix2<f64>, Vector2<f64>) {
    let (s, c) = q[2].sin_cos();
    (Matrix2::new(c, -s, s, c), Vector2::new(q[0], q[1]))
}

/// `V(w)` with `exp([ρ, w]) = (R(w), V(w) ρ)`.
fn v_matrix(w: f64) -> Matrix2<f64> {
    let (a, b) = (sinc(w), w * cosc(w));
    Matrix2::new(a, -b, b, a)
}

/// `Ad(T)` of `T = (R, t)` on twists `[ρ; w]`: `(R ρ + w (t_y, −t_x), w)`.
fn adjoint(r: &Matrix2<f64>, t: &Vector2<f64>) -> Matrix3<f64> {
    Matrix3::new(
        r[(0, 0)],
        r[(0, 1)],
        t.y,
        r[(1, 0)],
        r[(1, 1)],
        -t.x,
        0.0,
        0.0,
        1.0,
    )
}

/// The right Jacobian of the SE(2) exponential at `[ρ₁, ρ₂, w]`.
fn right_jacobian(v: &[f64]) -> Matrix3<f64> {
    let w = v[2];
    let (a, b, c, d) = (sinc(w), w * cosc(w), cosc(w), w * sinc3(w));
    Matrix3::new(
        a,
        b,
        v[0] * d - v[1] * c,
        -b,
        a,
        v[0] * c + v[1] * d,
        0.0,
        0.0,
        1.0,
    )
}

fn embed(m: &Matrix3<f64>) -> Matrix6<f64> {
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(m);
    out
}

impl JointModel for Planar {
    #[inline(always)]
    fn nq(&self) -> usize {
        3
    }
    #[inline(always)]
    fn nv(&self) -> usize {
        3
    }
    fn type_name(&self) -> &'static str {
        "planar"
    }
    fn describe(&self, _num: &dyn Fn(f64) -> String) -> String {
        "plane z=0".into()
    }
    fn coordinate_units(&self) -> &'static [&'static str] {
        &["m", "m", "rad"]
    }
    fn velocity_units(&self) -> &'static [&'static str] {
        &["m/s", "m/s", "rad/s"]
    }
    fn geometry(&self) -> MotionGeometry {
        MotionGeometry::Plane {
            normal: Vector3::z(),
            axes: [Vector3::x(), Vector3::y()],
        }
    }
    fn coordinate_labels(&self) -> &'static [&'static str] {
        &["x", "y", "theta"]
    }
    fn velocity_labels(&self) -> &'static [&'static str] {
        &["vx", "vy", "w"]
    }
    // Out of line: the placements compose it (see `Joint::place_in_world`).
    #[inline(never)]
    fn transform(&self, q: &[f64]) -> Transform {
        let (s, c) = sin_cos(q[2]);
        Transform::new(
            Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
            Vector3::new(q[0], q[1], 0.0),
        )
    }
    #[inline]
    fn motion(&self, v: &[f64]) -> Motion {
        Motion::new(Vector3::new(v[0], v[1], 0.0), Vector3::new(0.0, 0.0, v[2]))
    }
    #[inline]
    fn column(&self, k: usize) -> Motion {
        let mut m = Motion::zero();
        match k {
            0 => m.linear.x = 1.0,
            1 => m.linear.y = 1.0,
            _ => m.angular.z = 1.0,
        }
        m
    }
    #[inline]
    fn project(&self, f: &Force, k: usize) -> f64 {
        match k {
            0 => f.linear.x,
            1 => f.linear.y,
            _ => f.angular.z,
        }
    }
    fn neutral(&self, q: &mut [f64]) {
        q[..3].fill(0.0);
    }
    fn random(&self, _limits: &JointLimits, sample: &mut dyn FnMut() -> f64, q: &mut [f64]) {
        q[0] = 2.0 * sample() - 1.0;
        q[1] = 2.0 * sample() - 1.0;
        q[2] = std::f64::consts::PI * (2.0 * sample() - 1.0);
    }
    fn integrate(&self, q: &[f64], v: &[f64], out: &mut [f64]) {
        let (r, p) = pose(q);
        let d = r * (v_matrix(v[2]) * Vector2::new(v[0], v[1]));
        out[0] = p.x + d.x;
        out[1] = p.y + d.y;
        out[2] = q[2] + v[2];
    }
    fn difference(&self, q0: &[f64], q1: &[f64], out: &mut [f64]) {
        let (r0, p0) = pose(q0);
        let dth = q1[2] - q0[2];
        let w = dth.sin().atan2(dth.cos());
        let t = r0.transpose() * (Vector2::new(q1[0], q1[1]) - p0);
        // V(w) is a scaled rotation with determinant sinc² + (w cosc)² > 0 for |w| ≤ π.
        let vm = v_matrix(w);
        let det = vm[(0, 0)] * vm[(0, 0)] + vm[(1, 0)] * vm[(1, 0)];
        let rho = vm.transpose() * t / det;
        out[0] = rho.x;
        out[1] = rho.y;
        out[2] = w;
    }
    fn integrate_jacobians(&self, _q: &[f64], v: &[f64]) -> (Matrix6<f64>, Matrix6<f64>) {
        // X(q ⊕ v) = X(q) exp(v): ∂/∂q = Ad(exp(v))⁻¹, ∂/∂v = J_r(v).
        let e = {
            let mut out = [0.0; 3];
            self.integrate(&[0.0, 0.0, 0.0], v, &mut out);
            out
        };
        let (r, t) = pose(&e);
        let rt = r.transpose();
        (
            embed(&adjoint(&rt, &(-(rt * t)))),
            embed(&right_jacobian(v)),
        )
    }
    fn difference_jacobians(&self, q0: &[f64], q1: &[f64]) -> (Matrix6<f64>, Matrix6<f64>) {
        // d = log(X₀⁻¹X₁): ∂d/∂q₁ = J_r(d)⁻¹, ∂d/∂q₀ = −J_r(−d)⁻¹.
        let mut d = [0.0; 3];
        self.difference(q0, q1, &mut d);
        let neg = [-d[0], -d[1], -d[2]];
        let inv = |m: Matrix3<f64>| m.try_inverse().unwrap_or_else(Matrix3::zeros);
        (
            embed(&(-inv(right_jacobian(&neg)))),
            embed(&inv(right_jacobian(&d))),
        )
    }
    fn rate_matrix(&self, q: &[f64]) -> RateMatrix {
        let (s, c) = q[2].sin_cos();
        let mut m = RateMatrix::zeros();
        m[(0, 0)] = c;
        m[(0, 1)] = -s;
        m[(1, 0)] = s;
        m[(1, 1)] = c;
        m[(2, 2)] = 1.0;
        m
    }
    fn rate_matrix_dot(&self, q: &[f64], v: &[f64]) -> RateMatrix {
        let (s, c) = q[2].sin_cos();
        let w = v[2];
        let mut m = RateMatrix::zeros();
        m[(0, 0)] = -s * w;
        m[(0, 1)] = -c * w;
        m[(1, 0)] = c * w;
        m[(1, 1)] = -s * w;
        m
    }
}
