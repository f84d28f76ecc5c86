//! Configuration-space operations of a whole model, joint by joint through
//! [`JointModel`](crate::joint::JointModel): neutral configuration, integration and difference
//! on the joint manifolds, random configurations.

use crate::joint::JointModel;
use crate::model::check_vector;
use crate::{InputError, Model};
use urdyn_spatial::Real;

impl<S: Real> Model<S> {
    /// The neutral configuration: all joint values 0, identity quaternions `[0, 0, 0, 1]`.
    pub fn neutral_configuration(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.nq];
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            j.kind().neutral(&mut q[j.idx_q()..j.idx_q() + j.nq()]);
        }
        q
    }

    /// `q ⊕ v·dt`: moves configuration `q` along velocity `v` (length nv) for `dt` seconds,
    /// exactly on each joint's manifold (`X_J(q ⊕ v dt) = X_J(q) exp(v dt)`; revolute and
    /// prismatic: `q + v dt`; planar and floating joints: the SE(2)/SE(3) exponential of the
    /// child-frame twist, quaternion kept unit). Writes into `out` (length nq).
    pub fn integrate(&self, q: &[S], v: &[S], dt: f64, out: &mut [S]) -> Result<(), InputError> {
        self.check_configuration(q)?;
        check_vector("v", v, self.nv)?;
        check_out(out, self.nq)?;
        let mut step = [S::zero(); 6];
        let dt = S::from_f64(dt);
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            let (iq, iv, nq, nv) = (j.idx_q(), j.idx_v(), j.nq(), j.nv());
            for k in 0..nv {
                step[k] = v[iv + k] * dt;
            }
            j.kind()
                .integrate(&q[iq..iq + nq], &step[..nv], &mut out[iq..iq + nq]);
        }
        Ok(())
    }

    /// `q₁ ⊖ q₀`: the velocity-space vector `v` (length nv) with `q₀ ⊕ v = q₁`, joint by joint
    /// (angles of revolute joints are not wrapped; planar and floating joints take the
    /// shortest rotation). Writes into `out`.
    pub fn difference(&self, q0: &[S], q1: &[S], out: &mut [S]) -> Result<(), InputError> {
        self.check_configuration(q0)?;
        self.check_configuration(q1)?;
        check_out(out, self.nv)?;
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            let (iq, iv, nq, nv) = (j.idx_q(), j.idx_v(), j.nq(), j.nv());
            j.kind()
                .difference(&q0[iq..iq + nq], &q1[iq..iq + nq], &mut out[iv..iv + nv]);
        }
        Ok(())
    }

    /// `∂(q′ ⊖ q)/∂q′` at `q′ = q`: how the velocity-space displacement of
    /// [`difference`](Model::difference) moves with each configuration coordinate, an
    /// `nv × nq` matrix written row-major into `out` (length `nv·nq`). A derivative `∂f/∂δ`
    /// along `q ⊕ δ` (every derivative urdyn returns) times this matrix is `∂f/∂q` in the
    /// coordinates of `q`: the chain rule a coordinate-based autodiff needs. The identity for
    /// revolute, prismatic and helical joints; for a floating joint `[Rᵀ, 0; 0, 2E(q)ᵀ/|q|²]`
    /// (body-frame displacement; quaternion derivatives orthogonal to `q`, since the rotation
    /// of a quaternion does not depend on its norm), and likewise for spherical and planar
    /// joints. Derived exactly with dual numbers through each joint's `difference`.
    pub fn chart_jacobian(&self, q: &[S], out: &mut [S]) -> Result<(), InputError> {
        use urdyn_spatial::Dual;
        self.check_configuration(q)?;
        check_out(out, self.nv * self.nq)?;
        out.fill(S::zero());
        let mut q0 = [Dual::<S, 1>::constant(S::zero()); 7];
        let mut q1 = q0;
        let mut d = [Dual::<S, 1>::constant(S::zero()); 6];
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            let (iq, iv, nq, nv) = (j.idx_q(), j.idx_v(), j.nq(), j.nv());
            for k in 0..nq {
                q0[k] = Dual::constant(q[iq + k]);
            }
            for c in 0..nq {
                q1[..nq].copy_from_slice(&q0[..nq]);
                q1[c] = Dual::variable(q[iq + c], 0);
                j.kind().difference(&q0[..nq], &q1[..nq], &mut d[..nv]);
                for r in 0..nv {
                    out[(iv + r) * self.nq + iq + c] = d[r].eps[0];
                }
            }
        }
        Ok(())
    }

    /// Lower and upper position limits per configuration coordinate: a one-coordinate joint's
    /// URDF limits when `upper > lower`, else (a continuous joint, limits absent or empty)
    /// ±∞; every coordinate of a multi-coordinate joint ±∞ except quaternion components, ±1.
    /// The limits `random_configuration` samples within (it draws unlimited values from a
    /// bounded window).
    pub fn position_limits(&self) -> (Vec<f64>, Vec<f64>) {
        let mut lo = vec![f64::NEG_INFINITY; self.nq()];
        let mut hi = vec![f64::INFINITY; self.nq()];
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            let (l, u) = (j.limits().lower, j.limits().upper);
            if j.nq() == 1 && u > l {
                lo[j.idx_q()] = l;
                hi[j.idx_q()] = u;
            }
            if let Some(o) = j.kind().unit_quaternion() {
                for k in j.idx_q() + o..j.idx_q() + o + 4 {
                    lo[k] = -1.0;
                    hi[k] = 1.0;
                }
            }
        }
        (lo, hi)
    }

    /// A configuration drawn from `sample() ∈ [0, 1)`: each limited joint uniformly within its
    /// limits, unlimited angles in [−π, π), unlimited translations in [−1, 1) m, quaternions
    /// uniform on the unit sphere. Deterministic for a deterministic `sample`.
    pub fn random_configuration(&self, mut sample: impl FnMut() -> f64) -> Vec<f64> {
        let mut q = self.neutral_configuration();
        for &b in &self.coordinate_bodies {
            let j = &self.joints[b];
            j.kind().random(
                j.limits(),
                &mut sample,
                &mut q[j.idx_q()..j.idx_q() + j.nq()],
            );
        }
        q
    }
}

fn check_out<S>(out: &[S], expected: usize) -> Result<(), InputError> {
    if out.len() != expected {
        return Err(InputError::Length {
            name: "out",
            expected,
            got: out.len(),
        });
    }
    Ok(())
}

/// A small seeded generator (SplitMix64) for reproducible random states: the same seed
/// gives the same sequence on every machine. Public on purpose: `urdyn bench --seed`, the
/// Python `random_configuration(seed)` and the benchmarks draw their states from it; Python's
/// `m.random_configuration(seed)` is `model.random_configuration(|| rng.next_f64())` with
/// `rng = SplitMix64(seed)`.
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
