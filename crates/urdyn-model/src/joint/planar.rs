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
use urdyn_spatial::{Force, Motion, Real, Transform, inverse3, sin_cos};

/// Planar motion (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planar;

/// `(R(θ), p)` of an SE(2) element.
fn pose<S: Real>(q: &[S]) -> (Matrix2<S>, Vector2<S>) {
    let (s, c) = (q[2].sin(), q[2].cos());
    (Matrix2::new(c, -s, s, c), Vector2::new(q[0], q[1]))
}

/// `V(w)` with `exp([ρ, w]) = (R(w), V(w) ρ)`.
fn v_matrix<S: Real>(w: S) -> Matrix2<S> {
    let w2 = w * w;
    let (a, b) = (sinc(w2), w * cosc(w2));
    Matrix2::new(a, -b, b, a)
}

/// `Ad(T)` of `T = (R, t)` on twists `[ρ; w]`: `(R ρ + w (t_y, −t_x), w)`.
fn adjoint<S: Real>(r: &Matrix2<S>, t: &Vector2<S>) -> Matrix3<S> {
    let (o, l) = (S::zero(), S::one());
    Matrix3::new(
        r[(0, 0)],
        r[(0, 1)],
        t.y,
        r[(1, 0)],
        r[(1, 1)],
        -t.x,
        o,
        o,
        l,
    )
}

/// The right Jacobian of the SE(2) exponential at `[ρ₁, ρ₂, w]`.
fn right_jacobian<S: Real>(v: &[S]) -> Matrix3<S> {
    let w = v[2];
    let w2 = w * w;
    let (a, b, c, d) = (sinc(w2), w * cosc(w2), cosc(w2), w * sinc3(w2));
    let (o, l) = (S::zero(), S::one());
    Matrix3::new(
        a,
        b,
        v[0] * d - v[1] * c,
        -b,
        a,
        v[0] * c + v[1] * d,
        o,
        o,
        l,
    )
}

fn embed<S: Real>(m: &Matrix3<S>) -> Matrix6<S> {
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(m);
    out
}

impl JointModel for Planar {
    #[cfg_attr(not(debug_assertions), inline(always))]
    fn nq(&self) -> usize {
        3
    }
    #[cfg_attr(not(debug_assertions), inline(always))]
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
    fn transform<S: Real>(&self, q: &[S]) -> Transform<S> {
        let (s, c) = sin_cos(q[2]);
        let (o, l) = (S::zero(), S::one());
        Transform::new(
            Matrix3::new(c, -s, o, s, c, o, o, o, l),
            Vector3::new(q[0], q[1], o),
        )
    }
    #[inline]
    fn motion<S: Real>(&self, v: &[S]) -> Motion<S> {
        let o = S::zero();
        Motion::new(Vector3::new(v[0], v[1], o), Vector3::new(o, o, v[2]))
    }
    #[inline]
    fn column<S: Real>(&self, k: usize) -> Motion<S> {
        let mut m = Motion::zero();
        match k {
            0 => m.linear.x = S::one(),
            1 => m.linear.y = S::one(),
            _ => m.angular.z = S::one(),
        }
        m
    }
    #[inline]
    fn project<S: Real>(&self, f: &Force<S>, k: usize) -> S {
        match k {
            0 => f.linear.x,
            1 => f.linear.y,
            _ => f.angular.z,
        }
    }
    fn neutral<S: Real>(&self, q: &mut [S]) {
        q[..3].fill(S::zero());
    }
    fn random(&self, _limits: &JointLimits, sample: &mut dyn FnMut() -> f64, q: &mut [f64]) {
        q[0] = 2.0 * sample() - 1.0;
        q[1] = 2.0 * sample() - 1.0;
        q[2] = std::f64::consts::PI * (2.0 * sample() - 1.0);
    }
    fn integrate<S: Real>(&self, q: &[S], v: &[S], out: &mut [S]) {
        let (r, p) = pose(q);
        let d = r * (v_matrix(v[2]) * Vector2::new(v[0], v[1]));
        out[0] = p.x + d.x;
        out[1] = p.y + d.y;
        out[2] = q[2] + v[2];
    }
    fn difference<S: Real>(&self, q0: &[S], q1: &[S], out: &mut [S]) {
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
    fn integrate_jacobians<S: Real>(&self, _q: &[S], v: &[S]) -> (Matrix6<S>, Matrix6<S>) {
        // X(q ⊕ v) = X(q) exp(v): ∂/∂q = Ad(exp(v))⁻¹, ∂/∂v = J_r(v).
        let e = {
            let mut out = [S::zero(); 3];
            self.integrate(&[S::zero(); 3], v, &mut out);
            out
        };
        let (r, t) = pose(&e);
        let rt = r.transpose();
        (
            embed(&adjoint(&rt, &(-(rt * t)))),
            embed(&right_jacobian(v)),
        )
    }
    fn difference_jacobians<S: Real>(&self, q0: &[S], q1: &[S]) -> (Matrix6<S>, Matrix6<S>) {
        // d = log(X₀⁻¹X₁): ∂d/∂q₁ = J_r(d)⁻¹, ∂d/∂q₀ = −J_r(−d)⁻¹.
        let mut d = [S::zero(); 3];
        self.difference(q0, q1, &mut d);
        let neg = [-d[0], -d[1], -d[2]];
        let inv = |m: Matrix3<S>| inverse3(&m).unwrap_or_else(Matrix3::zeros);
        (
            embed(&(-inv(right_jacobian(&neg)))),
            embed(&inv(right_jacobian(&d))),
        )
    }
    fn rate_matrix<S: Real>(&self, q: &[S]) -> RateMatrix<S> {
        let (s, c) = (q[2].sin(), q[2].cos());
        let mut m = RateMatrix::zeros();
        m[(0, 0)] = c;
        m[(0, 1)] = -s;
        m[(1, 0)] = s;
        m[(1, 1)] = c;
        m[(2, 2)] = S::one();
        m
    }
    fn rate_matrix_dot<S: Real>(&self, q: &[S], v: &[S]) -> RateMatrix<S> {
        let (s, c) = (q[2].sin(), q[2].cos());
        let w = v[2];
        let mut m = RateMatrix::zeros();
        m[(0, 0)] = -s * w;
        m[(0, 1)] = -c * w;
        m[(1, 0)] = c * w;
        m[(1, 1)] = -s * w;
        m
    }
}
