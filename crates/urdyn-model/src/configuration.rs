//! Configuration-space operations: neutral configuration, integration on the joint manifolds,
//! random configurations.

use crate::joint::JointKind;
use crate::{InputError, Model, check_vector};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use urdyn_spatial::skew;

impl Model {
    /// The neutral configuration: all joint values 0, identity quaternions `[0, 0, 0, 1]`.
    pub fn neutral_configuration(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.nq];
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            if j.kind == JointKind::Floating {
                q[j.idx_q + 6] = 1.0;
            }
        }
        q
    }

    /// `q ⊕ v·dt`: moves configuration `q` along velocity `v` (length nv) for `dt` seconds,
    /// exactly on each joint's manifold. Revolute/prismatic: `q + v dt`; planar and floating
    /// joints: the SE(2)/SE(3) exponential of the child-frame twist `v dt` (quaternion kept
    /// unit). Writes into `out` (length nq).
    pub fn integrate(
        &self,
        q: &[f64],
        v: &[f64],
        dt: f64,
        out: &mut [f64],
    ) -> Result<(), InputError> {
        self.check_configuration(q)?;
        check_vector("v", v, self.nv)?;
        if out.len() != self.nq {
            return Err(InputError::Length {
                name: "out",
                expected: self.nq,
                got: out.len(),
            });
        }
        out.copy_from_slice(q);
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            let (iq, iv) = (j.idx_q, j.idx_v);
            match j.kind {
                JointKind::Revolute(_) | JointKind::Prismatic(_) => out[iq] = q[iq] + v[iv] * dt,
                JointKind::Planar => {
                    let (th, w) = (q[iq + 2], v[iv + 2] * dt);
                    let (vx, vy) = (v[iv] * dt, v[iv + 1] * dt);
                    // SE(2) exponential: translation V(w) [vx, vy] in the child frame.
                    let (a, bb) = if w.abs() < 1e-8 {
                        (1.0 - w * w / 6.0, w / 2.0)
                    } else {
                        (w.sin() / w, (1.0 - w.cos()) / w)
                    };
                    let (lx, ly) = (a * vx - bb * vy, bb * vx + a * vy);
                    let (s, c) = th.sin_cos();
                    out[iq] = q[iq] + c * lx - s * ly;
                    out[iq + 1] = q[iq + 1] + s * lx + c * ly;
                    out[iq + 2] = th + w;
                }
                JointKind::Floating => {
                    let rot = UnitQuaternion::from_quaternion(Quaternion::new(
                        q[iq + 6],
                        q[iq + 3],
                        q[iq + 4],
                        q[iq + 5],
                    ));
                    let lin = Vector3::new(v[iv], v[iv + 1], v[iv + 2]) * dt;
                    let phi = Vector3::new(v[iv + 3], v[iv + 4], v[iv + 5]) * dt;
                    let th = phi.norm();
                    let k = skew(&phi);
                    let (c1, c2) = if th < 1e-6 {
                        (0.5 - th * th / 24.0, 1.0 / 6.0 - th * th / 120.0)
                    } else {
                        (
                            (1.0 - th.cos()) / (th * th),
                            (th - th.sin()) / (th * th * th),
                        )
                    };
                    let vmat = nalgebra::Matrix3::identity() + k * c1 + k * k * c2;
                    let dp = rot * (vmat * lin);
                    let new_rot = rot * UnitQuaternion::from_scaled_axis(phi);
                    for k in 0..3 {
                        out[iq + k] = q[iq + k] + dp[k];
                    }
                    let c = new_rot.coords; // [i, j, k, w]
                    out[iq + 3] = c[0];
                    out[iq + 4] = c[1];
                    out[iq + 5] = c[2];
                    out[iq + 6] = c[3];
                }
            }
        }
        Ok(())
    }

    /// A configuration drawn from `sample() ∈ [0, 1)`: each limited joint uniformly within its
    /// limits, unlimited angles in [−π, π), unlimited translations in [−1, 1) m, quaternions
    /// uniform on the unit sphere. Deterministic for a deterministic `sample`.
    pub fn random_configuration(&self, mut sample: impl FnMut() -> f64) -> Vec<f64> {
        let mut q = self.neutral_configuration();
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            let iq = j.idx_q;
            match j.kind {
                JointKind::Revolute(_) | JointKind::Prismatic(_) => {
                    let (lo, hi) = (j.limits.lower, j.limits.upper);
                    q[iq] = if lo.is_finite() && hi.is_finite() && hi > lo {
                        lo + (hi - lo) * sample()
                    } else if matches!(j.kind, JointKind::Revolute(_)) {
                        std::f64::consts::PI * (2.0 * sample() - 1.0)
                    } else {
                        2.0 * sample() - 1.0
                    };
                }
                JointKind::Planar => {
                    q[iq] = 2.0 * sample() - 1.0;
                    q[iq + 1] = 2.0 * sample() - 1.0;
                    q[iq + 2] = std::f64::consts::PI * (2.0 * sample() - 1.0);
                }
                JointKind::Floating => {
                    for k in 0..3 {
                        q[iq + k] = 2.0 * sample() - 1.0;
                    }
                    // Shoemake's uniform random quaternion.
                    let (u1, u2, u3) = (sample(), sample(), sample());
                    let tau = 2.0 * std::f64::consts::PI;
                    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
                    q[iq + 3] = a * (tau * u2).sin();
                    q[iq + 4] = a * (tau * u2).cos();
                    q[iq + 5] = b * (tau * u3).sin();
                    q[iq + 6] = b * (tau * u3).cos();
                }
            }
        }
        q
    }
}

/// A small seeded generator (SplitMix64) for reproducible random states: the same seed
/// gives the same sequence on every machine.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next value, uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}
