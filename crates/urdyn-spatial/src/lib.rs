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
//! * Every type is generic over the number type `S:` [`Real`] (default `f64`): `f32`,
//!   [`Dual`] numbers for derivatives, or any type implementing [`Real`].

/// The constructors, the 6-vector conversions and `Default` (zero), `+`, `+=`, `−`, unary `−`, `· S` of a
/// spatial vector type with fields `linear` and `angular` (motions and forces are a vector space
/// each; they are never added to each other).
macro_rules! spatial_vector {
    ($t:ident, $what:literal, $parts:literal) => {
        impl<S: $crate::Real> $t<S> {
            #[doc = concat!("The zero ", $what, ".")]
            #[cfg_attr(not(debug_assertions), inline(always))]
            pub fn zero() -> Self {
                Self {
                    linear: nalgebra::Vector3::zeros(),
                    angular: nalgebra::Vector3::zeros(),
                }
            }

            #[doc = concat!("Builds a ", $what, " from its linear and angular parts.")]
            #[cfg_attr(not(debug_assertions), inline(always))]
            pub fn new(linear: nalgebra::Vector3<S>, angular: nalgebra::Vector3<S>) -> Self {
                Self { linear, angular }
            }

            #[doc = concat!("Builds a ", $what, " from a 6-vector `", $parts, "`.")]
            #[cfg_attr(not(debug_assertions), inline(always))]
            pub fn from_vector(v: &nalgebra::Vector6<S>) -> Self {
                Self {
                    linear: nalgebra::Vector3::new(v[0], v[1], v[2]),
                    angular: nalgebra::Vector3::new(v[3], v[4], v[5]),
                }
            }

            #[doc = concat!("The 6-vector `", $parts, "`.")]
            #[cfg_attr(not(debug_assertions), inline(always))]
            pub fn to_vector(&self) -> nalgebra::Vector6<S> {
                nalgebra::Vector6::new(
                    self.linear.x,
                    self.linear.y,
                    self.linear.z,
                    self.angular.x,
                    self.angular.y,
                    self.angular.z,
                )
            }
        }

        impl<S: $crate::Real> Default for $t<S> {
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn default() -> Self {
                Self::zero()
            }
        }

        impl<S: $crate::Real> std::ops::Add for $t<S> {
            type Output = $t<S>;
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn add(self, o: $t<S>) -> $t<S> {
                $t {
                    linear: $crate::products::add3(&self.linear, &o.linear),
                    angular: $crate::products::add3(&self.angular, &o.angular),
                }
            }
        }

        impl<S: $crate::Real> std::ops::AddAssign for $t<S> {
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn add_assign(&mut self, o: $t<S>) {
                self.linear = $crate::products::add3(&self.linear, &o.linear);
                self.angular = $crate::products::add3(&self.angular, &o.angular);
            }
        }

        impl<S: $crate::Real> std::ops::Sub for $t<S> {
            type Output = $t<S>;
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn sub(self, o: $t<S>) -> $t<S> {
                $t {
                    linear: $crate::products::sub3(&self.linear, &o.linear),
                    angular: $crate::products::sub3(&self.angular, &o.angular),
                }
            }
        }

        impl<S: $crate::Real> std::ops::Neg for $t<S> {
            type Output = $t<S>;
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn neg(self) -> $t<S> {
                $t {
                    linear: -self.linear,
                    angular: -self.angular,
                }
            }
        }

        impl<S: $crate::Real> std::ops::Mul<S> for $t<S> {
            type Output = $t<S>;
            #[cfg_attr(not(debug_assertions), inline(always))]
            fn mul(self, s: S) -> $t<S> {
                $t {
                    linear: $crate::products::scale3(&self.linear, s),
                    angular: $crate::products::scale3(&self.angular, s),
                }
            }
        }
    };
}
pub(crate) use spatial_vector;

mod body_coriolis;
mod counted;
mod dual;
mod force;
mod inertia;
mod inverse;
mod lanes;
mod motion;
pub mod products;
mod scalar;
mod transform;

pub use body_coriolis::BodyCoriolis;
pub use counted::{Counted, OpCounts};
pub use dual::Dual;
pub use force::Force;
pub use inertia::SpatialInertia;
pub use inverse::{inverse3, inverse6};
pub use lanes::{Lanes, SIN_COS_KERNEL, SinCosKernel, VECTOR_TRIG_BOUND};
pub use motion::{Motion, dot6};
pub use nalgebra::{Matrix3, Matrix6, UnitQuaternion, Vector3, Vector6};
pub use scalar::{Real, all_lanes, cast_vector3, lane_mask, lane_switch, real_parts};
pub use transform::{
    Transform, mul_axis_rotation, mul_principal_rotation, principal_rotation, rotation_about_axis,
    rpy_to_matrix, sin_cos, skew,
};
