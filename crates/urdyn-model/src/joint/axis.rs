//! Joint axes, kept specialised when they are a signed principal axis of the joint frame.

use nalgebra::{Matrix3, Vector3};
use urdyn_spatial::{Real, cast_vector3, principal_rotation, rotation_about_axis, sin_cos};

/// A joint axis (unit vector in joint-frame coordinates), kept specialised when it is a
/// (signed) principal axis of the joint frame, which is the case for most joints of real
/// robots and costs less to evaluate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Axis {
    /// `sign · e_index` with `index` 0, 1, 2 for x, y, z and `sign` ±1.
    Principal {
        /// 0 = x, 1 = y, 2 = z.
        index: usize,
        /// +1 or −1.
        sign: f64,
    },
    /// Any other unit vector (in joint-frame coordinates).
    General(Vector3<f64>),
}

impl Axis {
    /// Classifies a **unit** vector: exact principal axes become [`Axis::Principal`].
    pub fn from_unit(a: Vector3<f64>) -> Axis {
        for index in 0..3 {
            let others_zero = (0..3).all(|k| k == index || a[k] == 0.0);
            if others_zero && a[index].abs() == 1.0 {
                return Axis::Principal {
                    index,
                    sign: a[index],
                };
            }
        }
        Axis::General(a)
    }

    /// The unit vector in joint-frame coordinates.
    #[inline]
    pub fn vector(&self) -> Vector3<f64> {
        match *self {
            // Built whole (not by an indexed store into a zero vector, which defeats
            // store-to-load forwarding when the vector is read back as a pair of lanes).
            Axis::Principal { index: 0, sign } => Vector3::new(sign, 0.0, 0.0),
            Axis::Principal { index: 1, sign } => Vector3::new(0.0, sign, 0.0),
            Axis::Principal { sign, .. } => Vector3::new(0.0, 0.0, sign),
            Axis::General(v) => v,
        }
    }

    /// The unit axis in the scalar `S`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn vector_in<S: Real>(&self) -> Vector3<S> {
        let v = self.vector();
        Vector3::new(S::from_f64(v.x), S::from_f64(v.y), S::from_f64(v.z))
    }

    /// Rotation by `angle` (rad) about this axis.
    #[inline]
    pub fn rotation<S: Real>(&self, angle: S) -> Matrix3<S> {
        match *self {
            Axis::Principal { index, sign } => {
                let (s, c) = sin_cos(S::from_f64(sign) * angle);
                principal_rotation(index, s, c)
            }
            Axis::General(a) => rotation_about_axis(&cast_vector3(&a), angle),
        }
    }

    /// `a · x` for a vector `x` in joint-frame coordinates.
    #[inline]
    pub fn dot<S: Real>(&self, x: &Vector3<S>) -> S {
        match *self {
            Axis::Principal { index, sign } => S::from_f64(sign) * x[index],
            Axis::General(a) => cast_vector3::<S>(&a).dot(x),
        }
    }

    /// `R a`: the axis in the frame of which `r` holds the joint frame's axes (`ᴬR_J`); for a
    /// principal axis a signed column of `r`, read without a product.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn rotated<S: Real>(&self, r: &Matrix3<S>) -> Vector3<S> {
        match *self {
            Axis::Principal { index, sign } => principal_column(r, index) * S::from_f64(sign),
            Axis::General(a) => r * cast_vector3::<S>(&a),
        }
    }

    /// The inspection text `[x y z]`, with ` (general)` for an axis that is not a principal
    /// one; `num` formats the numbers.
    pub fn describe(&self, num: &dyn Fn(f64) -> String) -> String {
        let v = self.vector();
        let tag = if matches!(self, Axis::General(_)) {
            " (general)"
        } else {
            ""
        };
        format!("[{} {} {}]{tag}", num(v.x), num(v.y), num(v.z))
    }
}

/// Column `k` of `r`, read element by element for a constant `k` in each arm: an indexed
/// 16-byte load of a matrix just written to the stack misses store-to-load forwarding.
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn principal_column<S: Real>(r: &Matrix3<S>, k: usize) -> Vector3<S> {
    match k {
        0 => Vector3::new(r[(0, 0)], r[(1, 0)], r[(2, 0)]),
        1 => Vector3::new(r[(0, 1)], r[(1, 1)], r[(2, 1)]),
        _ => Vector3::new(r[(0, 2)], r[(1, 2)], r[(2, 2)]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn principal_axes_match_general_rotations() {
        for index in 0..3 {
            for sign in [1.0, -1.0] {
                let p = Axis::Principal { index, sign };
                let g = Axis::General(p.vector());
                assert!((p.rotation(0.83) - g.rotation(0.83)).norm() < 1e-15);
                let r = urdyn_spatial::rpy_to_matrix(0.3, -0.2, 1.1);
                assert!((p.rotated(&r) - g.rotated(&r)).norm() < 1e-15);
            }
        }
        assert!(matches!(
            Axis::from_unit(Vector3::new(0.0, -1.0, 0.0)),
            Axis::Principal { index: 1, .. }
        ));
        assert!(matches!(
            Axis::from_unit(Vector3::new(0.6, 0.8, 0.0)),
            Axis::General(_)
        ));
    }
}
