//! Spatial (6-D) algebra in the Featherstone/Pinocchio style, as small `Copy` value types.
//!
//! # Conventions (hold for every type in this crate)
//! * A spatial vector is stored **linear part first, angular part second**:
//!   a motion is `[v; ω]` (m/s, rad/s), a force is `[f; n]` (N, N·m). This is Pinocchio's order.
//! * A motion (or force) is always *expressed in* some frame `A`: `v` is the velocity of the
//!   point of the body that coincides with the origin of `A`, and both parts use `A`'s axes.
//! * [`Transform`] `a_x_b` holds the placement of frame `B` in frame `A`: rotation `R = ᴬR_B` and
//!   translation `p = ᴬp_B` (origin of `B` in `A` coordinates), so a point maps as `x_A = R x_B + p`.
//! * [`SpatialInertia`] is stored as mass `m`, first moment `h = m c` and rotational inertia `Ī`
//!   about the **frame origin** (not the centre of mass); composite inertias are plain sums.

/// The constructors, the 6-vector conversions and `+`, `+=`, `−`, unary `−`, `· f64` of a
/// spatial vector type with fields `linear` and `angular` (motions and forces are a vector space
/// each; they are never added to each other).
macro_rules! spatial_vector {
    ($t:ident, $what:literal, $parts:literal) => {
        impl $t {
            #[doc = concat!("The zero ", $what, ".")]
            #[inline]
            pub fn zero() -> Self {
                Self {
                    linear: Vector3::zeros(),
                    angular: Vector3::zeros(),
                }
            }

            #[doc = concat!("Builds a ", $what, " from its linear and angular parts.")]
            #[inline]
            pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Self {
                Self { linear, angular }
            }

            #[doc = concat!("Builds a ", $what, " from a 6-vector `", $parts, "`.")]
            #[inline]
            pub fn from_vector(v: &Vector6<f64>) -> Self {
                Self {
                    linear: Vector3::new(v[0], v[1], v[2]),
                    angular: Vector3::new(v[3], v[4], v[5]),
                }
            }

            #[doc = concat!("The 6-vector `", $parts, "`.")]
            #[inline]
            pub fn to_vector(&self) -> Vector6<f64> {
                Vector6::new(
                    self.linear.x,
                    self.linear.y,
                    self.linear.z,
                    self.angular.x,
                    self.angular.y,
                    self.angular.z,
                )
            }
        }

        impl std::ops::Add for $t {
            type Output = $t;
            #[inline]
            fn add(self, o: $t) -> $t {
                $t {
                    linear: self.linear + o.linear,
                    angular: self.angular + o.angular,
                }
            }
        }

        impl std::ops::AddAssign for $t {
            #[inline]
            fn add_assign(&mut self, o: $t) {
                self.linear += o.linear;
                self.angular += o.angular;
            }
        }

        impl std::ops::Sub for $t {
            type Output = $t;
            #[inline]
            fn sub(self, o: $t) -> $t {
                $t {
                    linear: self.linear - o.linear,
                    angular: self.angular - o.angular,
                }
            }
        }

        impl std::ops::Neg for $t {
            type Output = $t;
            #[inline]
            fn neg(self) -> $t {
                $t {
                    linear: -self.linear,
                    angular: -self.angular,
                }
            }
        }

        impl std::ops::Mul<f64> for $t {
            type Output = $t;
            #[inline]
            fn mul(self, s: f64) -> $t {
                $t {
                    linear: self.linear * s,
                    angular: self.angular * s,
                }
            }
        }
    };
}
pub(crate) use spatial_vector;

mod body_coriolis;
mod force;
mod inertia;
mod motion;
mod transform;

pub use body_coriolis::BodyCoriolis;
pub use force::Force;
pub use inertia::SpatialInertia;
pub use motion::{Motion, dot6};
pub use nalgebra::{Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};
pub use transform::{
    Transform, mul_axis_rotation, mul_principal_rotation, principal_rotation, rotation_about_axis,
    rpy_to_matrix, sin_cos, skew,
};
