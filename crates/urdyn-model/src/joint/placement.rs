//! A joint's constant placement `ᵖX_J` in its parent body, with the structure of its rotation
//! cached for the fast paths of the joint kinds.

use nalgebra::Matrix3;
use urdyn_spatial::{Real, Transform};

/// The structure of a joint placement's rotation `ᵖR_J`, decided from its exact entries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlacementRotation {
    /// Exactly the identity (most joints of real robots).
    Identity,
    /// A rotation about principal axis `k` (0 = x, 1 = y, 2 = z): row and column `k` are
    /// exactly `e_k`, as for an URDF `rpy` with a single non-zero angle.
    AboutAxis(usize),
    /// Anything else.
    General,
}

impl PlacementRotation {
    /// Classifies a rotation matrix by its exact entries.
    pub fn classify<S: Real>(r: &Matrix3<S>) -> PlacementRotation {
        let unit = |m: usize, k: usize| if m == k { S::one() } else { S::zero() };
        if *r == Matrix3::identity() {
            return PlacementRotation::Identity;
        }
        for k in 0..3 {
            if (0..3).all(|m| r[(k, m)] == unit(m, k) && r[(m, k)] == unit(m, k)) {
                return PlacementRotation::AboutAxis(k);
            }
        }
        PlacementRotation::General
    }
}

/// `ᵖX_J` (joint frame in the parent body frame) and the class of its rotation. The two
/// cannot go out of step: the only way to make or change one is [`Placement::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement<S: Real = f64> {
    transform: Transform<S>,
    rotation: PlacementRotation,
}

impl Placement<f64> {
    /// This placement in the scalar `T` (the rotation class kept: casting keeps exact 0 and 1).
    pub fn cast<T: Real>(&self) -> Placement<T> {
        Placement {
            transform: self.transform.cast(),
            rotation: self.rotation,
        }
    }
}

impl<S: Real> Placement<S> {
    /// Wraps a placement and classifies its rotation.
    pub fn new(transform: Transform<S>) -> Placement<S> {
        Placement {
            transform,
            rotation: PlacementRotation::classify(&transform.rotation),
        }
    }

    /// `ᵖX_J`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn transform(&self) -> &Transform<S> {
        &self.transform
    }

    /// The structure of `ᵖR_J`.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn rotation_class(&self) -> PlacementRotation {
        self.rotation
    }
}
