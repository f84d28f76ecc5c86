//! Preallocated results and workspaces of the algorithms, one `Data` per model.

use faer::dyn_stack::{MemBuffer, StackReq};
use nalgebra::{DMatrix, DVector, Matrix3xX, Matrix6, Matrix6xX, SMatrix, Vector3, Vector6};
use urdyn_model::joint::ArticulatedStep;
use urdyn_model::{InputError, Model};
use urdyn_spatial::{BodyCoriolis, Force, Motion, Real, SpatialInertia, Transform};

/// Everything the algorithms write, allocated once by [`Data::new`] for one [`Model`] (which
/// it remembers: every algorithm refuses a `Data` made for another model with
/// [`InputError::WrongModel`]).
///
/// Results are read through the accessors below (each names its frame and which algorithm
/// writes it) or, more usually, from the algorithm's return value; they stay valid until the
/// next call that writes them. Per-body arrays are indexed like [`Model::parents`]
/// (0 = world), per-frame arrays like [`Model::frames`]. Each algorithm's scratch lives in
/// its own workspace, so no field means different things after different calls.
pub struct Data<S: Real = f64> {
    pub(crate) model_id: u64,
    pub(crate) dense: bool,
    pub(crate) derivatives: bool,
    pub(crate) parent_x_body: Vec<Transform<S>>,
    pub(crate) world_x_body: Vec<Transform<S>>,
    pub(crate) world_x_frame: Vec<Transform<S>>,
    pub(crate) v: Vec<Motion<S>>,
    pub(crate) a: Vec<Motion<S>>,
    pub(crate) f: Vec<Force<S>>,
    pub(crate) tau: DVector<S>,
    pub(crate) qdd: DVector<S>,
    pub(crate) mass_matrix: DMatrix<S>,
    pub(crate) coriolis: DMatrix<S>,
    pub(crate) gravity: DVector<S>,
    pub(crate) nle: DVector<S>,
    pub(crate) jacobian: Matrix6xX<S>,
    pub(crate) planar_jacobian: Matrix3xX<S>,
    pub(crate) joint_axes_world: Matrix6xX<S>,
    pub(crate) joint_jacobians_ready: bool,
    pub(crate) kinetic_energy: S,
    pub(crate) potential_energy: S,
    pub(crate) body_scratch: Vec<usize>,
    /// Body velocities and gravity-free accelerations of `frame_motion` (support path only),
    /// kept apart from `v`/`a`, whose meaning (every body, `a` with the gravity offset) belongs
    /// to RNEA and its kin.
    pub(crate) frame_motion: FrameMotionWorkspace<S>,
    /// `Some(b)` when the last writer of `jacobian` was `frame_jacobian` for a frame on body
    /// `b`: then only the columns of `b`'s support path, listed in `jacobian_support` (from `b`
    /// up), can be non-zero. `None`: any column may be non-zero.
    pub(crate) jacobian_support: Vec<usize>,
    pub(crate) jacobian_support_body: Option<usize>,
    pub(crate) aba: AbaWorkspace<S>,
    pub(crate) crba: CrbaWorkspace<S>,
    pub(crate) coriolis_ws: CoriolisWorkspace<S>,
    pub(crate) dtau_dq: DMatrix<S>,
    pub(crate) dtau_dv: DMatrix<S>,
    pub(crate) dg_dq: DMatrix<S>,
    pub(crate) dqdd_dq: DMatrix<S>,
    pub(crate) dqdd_dv: DMatrix<S>,
    pub(crate) minv: DMatrix<S>,
    pub(crate) com: Vector3<S>,
    pub(crate) com_velocity: Vector3<S>,
    pub(crate) jacobian_com: Matrix3xX<S>,
    pub(crate) ag: Matrix6xX<S>,
    pub(crate) hg: Vector6<S>,
    pub(crate) jacobian_dot: Matrix6xX<S>,
    pub(crate) regressor: DMatrix<S>,
    pub(crate) regressor_ws: RegressorWorkspace<S>,
    pub(crate) kinetic_regressor: DVector<S>,
    pub(crate) potential_regressor: DVector<S>,
    pub(crate) deriv: DerivativesWorkspace<S>,
    /// `τ̄ᵀ ∂τ/∂q`, `τ̄ᵀ ∂τ/∂q̇`, `M τ̄` of the last `rnea_vjp` (nv each).
    pub(crate) vjp: [DVector<S>; 3],
    pub(crate) vjp_ws: VjpWorkspace<S>,
    pub(crate) minv_ws: MinvWorkspace<S>,
    pub(crate) com_ws: ComWorkspace<S>,
    pub(crate) tree: TreeInputs<S>,
    pub(crate) tree_out: TreeOutputs<S>,
    pub(crate) cholesky: CholeskyWorkspace<S>,
}

/// ABA's per-body quantities, with world axes at each body's own origin.
pub(crate) struct AbaWorkspace<S: Real> {
    /// `Iᴬᵢ`.
    pub(crate) articulated_inertia: Vec<Matrix6<S>>,
    /// `pᴬᵢ`.
    pub(crate) bias_force: Vec<Force<S>>,
    /// `cᵢ = vᵢ ×ₘ Sᵢq̇ᵢ + cⱼ`.
    pub(crate) bias_acceleration: Vec<Motion<S>>,
    /// `U`, `D⁻¹`, `u` of each joint.
    pub(crate) steps: Vec<ArticulatedStep<S>>,
    /// `vᵢ`.
    pub(crate) velocity: Vec<Motion<S>>,
    /// `aᵢ` (with the gravity offset, `a₀ = [−g; 0]`).
    pub(crate) acceleration: Vec<Motion<S>>,
    /// `Sᵢ` of a 1-DoF joint.
    pub(crate) axis: Vec<Motion<S>>,
    /// `dᵢ = pᵢ − p_λ`, from the joint's placement (see `place_body_with_offset`).
    pub(crate) offsets: Vec<Vector3<S>>,
}

/// CRBA's quantities, in the **centred frame**: world axes, origin at body 1's position.
pub(crate) struct CrbaWorkspace<S: Real> {
    /// Composite inertia `Iᶜᵢ` of each subtree, world axes, about body `i`'s origin.
    pub(crate) composite: Vec<SpatialInertia<S>>,
    /// Motion subspace of every tree joint (6 × nv_tree), world axes, about its child body's
    /// origin.
    pub(crate) axes: Matrix6xX<S>,
    /// `Iᶜᵢ Sᵢ` per tree column (6 × nv_tree), about the origin of the body being processed.
    pub(crate) axis_forces: Matrix6xX<S>,
    /// `dᵢ = pᵢ − p_λ(i)`, the offset of each body's origin from its parent's, world axes.
    pub(crate) offsets: Vec<Vector3<S>>,
    /// Each body's origin relative to body 1's (the centroidal momentum's lever arms).
    pub(crate) positions: Vec<Vector3<S>>,
}

/// The Coriolis algorithm's quantities (see [`CrbaWorkspace`]).
pub(crate) struct CoriolisWorkspace<S: Real> {
    /// Composite inertias (world axes, about each body's origin).
    pub(crate) composite: Vec<SpatialInertia<S>>,
    /// Composite body Coriolis matrices `Bᶜᵢ` (world axes, about each body's origin).
    pub(crate) body_matrices: Vec<BodyCoriolis<S>>,
    /// Spatial velocities `vᵢ` (world axes, about each body's origin).
    pub(crate) velocities: Vec<Motion<S>>,
    /// Per tree column `j`: `[Sⱼ; Ṡⱼ]` with `Ṡⱼ = vⱼ ×ₘ Sⱼ` (about its body's origin).
    pub(crate) columns: Vec<[S; 12]>,
    /// `dᵢ = pᵢ − p_λ(i)`, world axes.
    pub(crate) offsets: Vec<Vector3<S>>,
}

/// `frame_motion`'s body velocities and gravity-free accelerations, body frames, written on
/// the support path of the frame asked for.
pub(crate) struct FrameMotionWorkspace<S: Real> {
    pub(crate) v: Vec<Motion<S>>,
    pub(crate) a: Vec<Motion<S>>,
}

/// The RNEA derivatives' quantities (centred frame; per body, then per tree column).
pub(crate) struct DerivativesWorkspace<S: Real> {
    pub(crate) ov: Vec<Motion<S>>,
    /// Accelerations with the gravity offset.
    pub(crate) oa: Vec<Motion<S>>,
    /// Inertias, composite after the backward pass.
    pub(crate) oy: Vec<SpatialInertia<S>>,
    /// `Ḃ = (v×*)I − I(v×) + (Iv)×̄*` = 2 B(I, v) in its compact form (`BodyCoriolis`: the
    /// 6 × 6 matrix has a zero block and two skew blocks), composite after the backward pass.
    pub(crate) doy: Vec<urdyn_spatial::BodyCoriolis<S>>,
    /// Forces `Ia + v ×* Iv`, composite after the backward pass.
    pub(crate) of: Vec<Force<S>>,
    pub(crate) j: Matrix6xX<S>,
    pub(crate) dvdq: Matrix6xX<S>,
    pub(crate) dadq: Matrix6xX<S>,
    pub(crate) dadv: Matrix6xX<S>,
    pub(crate) dfda: Matrix6xX<S>,
    pub(crate) dfdq: Matrix6xX<S>,
    pub(crate) dfdv: Matrix6xX<S>,
    pub(crate) dytj: Matrix6xX<S>,
    /// `dᵢ = pᵢ − p_λ(i)`, world axes (every quantity above is about its body's origin).
    pub(crate) offsets: Vec<Vector3<S>>,
}

/// `rnea_vjp`'s per-body sums (world axes, about each body's origin) and tree buffers.
pub(crate) struct VjpWorkspace<S: Real> {
    /// `Uᵢ = Σ τ̄_r S_r` over the joints from the root to body i.
    pub(crate) up: Vec<Motion<S>>,
    /// `Σ τ̄_r Iᶜ_r S_r` over the joints strictly below body i.
    pub(crate) below_a: Vec<Force<S>>,
    /// `Σ τ̄_r Ḃᶜ_rᵀ S_r` over the joints strictly below body i.
    pub(crate) below_b: Vec<Force<S>>,
    /// `τ̄_tree = G τ̄` (mimic models only).
    pub(crate) tau_bar: Vec<S>,
    /// The three products on tree coordinates (mimic models only).
    pub(crate) tree: [Vec<S>; 3],
}

/// The recursive M⁻¹'s quantities (centred frame).
pub(crate) struct MinvWorkspace<S: Real> {
    /// Whether this Data can compute M⁻¹ (dense, nv ≤ [`DERIVATIVES_NV_LIMIT`]).
    pub(crate) available: bool,
    pub(crate) j: Matrix6xX<S>,
    pub(crate) ia: Vec<Matrix6<S>>,
    /// `U D⁻¹` of each joint (columns `0..nv`).
    pub(crate) udinv: Vec<Matrix6<S>>,
    /// `dᵢ = pᵢ − p_λ(i)`, world axes (every quantity here is about its body's origin).
    pub(crate) offsets: Vec<Vector3<S>>,
    /// `F` of pass 2 (index 0) and of each body in pass 3 (6 × nv each).
    pub(crate) f: Vec<Matrix6xX<S>>,
}

/// Subtree masses and first moments of the COM Jacobian (centred frame).
pub(crate) struct ComWorkspace<S: Real> {
    pub(crate) mass: Vec<S>,
    /// Subtree first moments, world axes, about each body's origin.
    pub(crate) moment: Vec<Vector3<S>>,
    /// Each body's world axes at its own origin (zero translation).
    pub(crate) placement: Vec<Transform<S>>,
    /// `dᵢ = pᵢ − p_λ(i)`, world axes.
    pub(crate) offsets: Vec<Vector3<S>>,
}

/// A model's coordinates mapped to the tree's (`q_tree = G q + q₀`, `v_tree = G v`) for
/// models with mimic joints; empty otherwise.
/// The torque regressor's scratch: each body's 6 × 10 block (world axes about its origin), the
/// origin offsets, the world rotations and the world-axis `S` columns.
pub(crate) struct RegressorWorkspace<S: Real> {
    pub(crate) blocks: Vec<SMatrix<S, 6, 10>>,
    pub(crate) offsets: Vec<Vector3<S>>,
    pub(crate) rotations: Vec<nalgebra::Matrix3<S>>,
    pub(crate) axes: Matrix6xX<S>,
}

pub(crate) struct TreeInputs<S: Real> {
    pub(crate) q: Vec<S>,
    pub(crate) v: Vec<S>,
    pub(crate) a: Vec<S>,
}

/// Tree-coordinate results before the reduction `Gᵀ · G` (mimic models only; empty otherwise).
impl<S: Real> Default for TreeInputs<S> {
    fn default() -> Self {
        TreeInputs {
            q: Vec::new(),
            v: Vec::new(),
            a: Vec::new(),
        }
    }
}

pub(crate) struct TreeOutputs<S: Real> {
    pub(crate) tau: Vec<S>,
    pub(crate) mass_matrix: DMatrix<S>,
    pub(crate) coriolis: DMatrix<S>,
    pub(crate) jacobian: Matrix6xX<S>,
    pub(crate) dq: DMatrix<S>,
    pub(crate) dv: DMatrix<S>,
    pub(crate) ag: Matrix6xX<S>,
    pub(crate) jacobian_com: Matrix3xX<S>,
    pub(crate) regressor: DMatrix<S>,
}

/// Largest `nv` for which [`Data::new`] allocates the workspace of `M⁻¹` and the ABA
/// derivatives (`48·nv·nbodies` bytes: 50 MB at nv = 1024); above it those functions return
/// [`InputError::Data`].
pub const DERIVATIVES_NV_LIMIT: usize = 1024;

/// Forward dynamics of mimic models: the Cholesky factor of M and its workspace.
pub(crate) struct CholeskyWorkspace<S: Real> {
    pub(crate) factor: DMatrix<S>,
    pub(crate) rhs: DVector<S>,
    pub(crate) stack: MemBuffer,
}

impl<S: Real> Data<S> {
    /// Allocates all buffers for `model`, for every algorithm: the dense `nv × nv` matrices
    /// (`M`, `C`, the derivatives `∂τ/∂q`, `∂τ/∂q̇`, `∂g/∂q`, `∂q̈/∂q`, `∂q̈/∂q̇`, `M⁻¹`, and
    /// for mimic models the Cholesky factor and the tree matrices) and M⁻¹'s `6 × nv` blocks
    /// per body: about `64·nv² + 48·nv·nb` bytes (plus `32·nv²` with mimic joints), 0.7 GB at
    /// nv = 2500. [`Data::dynamics`] takes a quarter of that.
    pub fn new(model: &Model<S>) -> Data<S> {
        Self::allocate(model, true, true)
    }

    /// Buffers for everything but the derivatives and M⁻¹: kinematics, Jacobians, M, C, g, h,
    /// RNEA, ABA, energies, centre of mass, centroidal momentum; about `16·nv²` bytes of dense
    /// matrices (plus `32·nv²` with mimic joints). `rnea_derivatives`, `gravity_derivatives`,
    /// `aba_derivatives` and `mass_matrix_inverse` return an error with such a `Data`.
    pub fn dynamics(model: &Model<S>) -> Data<S> {
        Self::allocate(model, true, false)
    }

    /// Buffers for the algorithms linear in the model size only — kinematics, Jacobians, RNEA,
    /// g, h, ABA (without mimic joints), energies — without the dense `nv × nv` matrices.
    /// The mass matrix, the Coriolis matrix and forward dynamics of mimic models return an
    /// error with such a `Data`.
    pub fn kinematic(model: &Model<S>) -> Data<S> {
        Self::allocate(model, false, false)
    }

    /// Whether this `Data` holds the dense `nv × nv` matrices ([`Data::new`],
    /// [`Data::dynamics`]).
    pub fn has_dense(&self) -> bool {
        self.dense
    }

    /// Whether this `Data` holds the derivative matrices and M⁻¹ ([`Data::new`]).
    pub fn has_derivatives(&self) -> bool {
        self.dense && self.derivatives
    }

    /// Fails unless this `Data` was made for `model` (or a clone of it).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn check_model(&self, model: &Model<S>) -> Result<(), InputError> {
        if self.model_id == model.id() {
            Ok(())
        } else {
            Err(InputError::WrongModel {
                model: model.name().to_string(),
                model_id: model.id(),
                data_id: self.model_id,
            })
        }
    }

    fn allocate(model: &Model<S>, dense: bool, derivatives: bool) -> Data<S> {
        let nb = model.nbodies();
        let nf = model.frames().len();
        let (nv, nt) = (model.nv(), model.nv_tree());
        let mimic = !model.mimic().is_identity();
        let nd = if dense { nv } else { 0 };
        let nfac = if dense && mimic { nv } else { 0 };
        let ntd = if dense && mimic { nt } else { 0 };
        let req = faer::linalg::cholesky::llt::factor::cholesky_in_place_scratch::<f64>(
            nfac,
            faer::Par::Seq,
            Default::default(),
        )
        .or(
            faer::linalg::cholesky::llt::solve::solve_in_place_scratch::<f64>(
                nfac,
                nfac.max(1),
                faer::Par::Seq,
            ),
        );
        let tree_len = |n: usize| if mimic { n } else { 0 };
        let minv_available = dense && derivatives && nv <= DERIVATIVES_NV_LIMIT;
        let nder = if dense && derivatives { nv } else { 0 };
        let nparam = 10 * (nb - 1);
        let nparam_der = if nder > 0 { nparam } else { 0 };
        Data {
            model_id: model.id(),
            dense,
            derivatives,
            parent_x_body: vec![Transform::identity(); nb],
            world_x_body: vec![Transform::identity(); nb],
            world_x_frame: vec![Transform::identity(); nf],
            v: vec![Motion::zero(); nb],
            a: vec![Motion::zero(); nb],
            f: vec![Force::zero(); nb],
            tau: DVector::zeros(nv),
            qdd: DVector::zeros(nv),
            mass_matrix: DMatrix::zeros(nd, nd),
            coriolis: DMatrix::zeros(nd, nd),
            gravity: DVector::zeros(nv),
            nle: DVector::zeros(nv),
            jacobian: Matrix6xX::zeros(nv),
            planar_jacobian: Matrix3xX::zeros(nv),
            joint_axes_world: Matrix6xX::zeros(nt),
            joint_jacobians_ready: false,
            kinetic_energy: S::zero(),
            potential_energy: S::zero(),
            body_scratch: Vec::with_capacity(nb),
            frame_motion: FrameMotionWorkspace {
                v: vec![Motion::zero(); nb],
                a: vec![Motion::zero(); nb],
            },
            jacobian_support: Vec::with_capacity(nb),
            jacobian_support_body: None,
            aba: AbaWorkspace {
                articulated_inertia: vec![Matrix6::zeros(); nb],
                bias_force: vec![Force::zero(); nb],
                bias_acceleration: vec![Motion::zero(); nb],
                steps: vec![ArticulatedStep::zero(); nb],
                velocity: vec![Motion::zero(); nb],
                acceleration: vec![Motion::zero(); nb],
                axis: vec![Motion::zero(); nb],
                offsets: vec![Vector3::zeros(); nb],
            },
            crba: CrbaWorkspace {
                composite: vec![SpatialInertia::zero(); nb],
                axes: Matrix6xX::zeros(nt),
                axis_forces: Matrix6xX::zeros(nt),
                offsets: vec![Vector3::zeros(); nb],
                positions: vec![Vector3::zeros(); nb],
            },
            coriolis_ws: CoriolisWorkspace {
                composite: vec![SpatialInertia::zero(); nb],
                body_matrices: vec![BodyCoriolis::zero(); nb],
                velocities: vec![Motion::zero(); nb],
                columns: vec![[S::zero(); 12]; nt],
                offsets: vec![Vector3::zeros(); nb],
            },
            dtau_dq: DMatrix::zeros(nder, nder),
            dtau_dv: DMatrix::zeros(nder, nder),
            dg_dq: DMatrix::zeros(nder, nder),
            dqdd_dq: DMatrix::zeros(nder, nder),
            dqdd_dv: DMatrix::zeros(nder, nder),
            minv: DMatrix::zeros(nder, nder),
            com: Vector3::zeros(),
            com_velocity: Vector3::zeros(),
            jacobian_com: Matrix3xX::zeros(nv),
            ag: Matrix6xX::zeros(nv),
            hg: Vector6::zeros(),
            jacobian_dot: Matrix6xX::zeros(nv),
            regressor: DMatrix::zeros(nder, nparam_der),
            regressor_ws: RegressorWorkspace {
                blocks: vec![SMatrix::zeros(); if nder > 0 { nb } else { 0 }],
                offsets: vec![Vector3::zeros(); if nder > 0 { nb } else { 0 }],
                rotations: vec![nalgebra::Matrix3::identity(); if nder > 0 { nb } else { 0 }],
                axes: Matrix6xX::zeros(if nder > 0 { nt } else { 0 }),
            },
            kinetic_regressor: DVector::zeros(nparam),
            potential_regressor: DVector::zeros(nparam),
            deriv: DerivativesWorkspace {
                ov: vec![Motion::zero(); nb],
                oa: vec![Motion::zero(); nb],
                oy: vec![SpatialInertia::zero(); nb],
                doy: vec![urdyn_spatial::BodyCoriolis::zero(); nb],
                of: vec![Force::zero(); nb],
                j: Matrix6xX::zeros(nt),
                dvdq: Matrix6xX::zeros(nt),
                dadq: Matrix6xX::zeros(nt),
                dadv: Matrix6xX::zeros(nt),
                dfda: Matrix6xX::zeros(nt),
                dfdq: Matrix6xX::zeros(nt),
                dfdv: Matrix6xX::zeros(nt),
                dytj: Matrix6xX::zeros(nt),
                offsets: vec![Vector3::zeros(); nb],
            },
            vjp: std::array::from_fn(|_| DVector::zeros(nv)),
            vjp_ws: VjpWorkspace {
                up: vec![Motion::zero(); nb],
                below_a: vec![Force::zero(); nb],
                below_b: vec![Force::zero(); nb],
                tau_bar: vec![S::zero(); tree_len(nt)],
                tree: std::array::from_fn(|_| vec![S::zero(); tree_len(nt)]),
            },
            minv_ws: MinvWorkspace {
                available: minv_available,
                j: Matrix6xX::zeros(nt),
                ia: vec![Matrix6::zeros(); nb],
                udinv: vec![Matrix6::zeros(); nb],
                offsets: vec![Vector3::zeros(); nb],
                f: if minv_available && !mimic {
                    vec![Matrix6xX::zeros(nv); nb]
                } else {
                    Vec::new()
                },
            },
            com_ws: ComWorkspace {
                mass: vec![S::zero(); nb],
                moment: vec![Vector3::zeros(); nb],
                placement: vec![Transform::identity(); nb],
                offsets: vec![Vector3::zeros(); nb],
            },
            tree: TreeInputs {
                q: vec![S::zero(); tree_len(model.nq_tree())],
                v: vec![S::zero(); tree_len(nt)],
                a: vec![S::zero(); tree_len(nt)],
            },
            tree_out: TreeOutputs {
                tau: vec![S::zero(); tree_len(nt)],
                mass_matrix: DMatrix::zeros(ntd, ntd),
                coriolis: DMatrix::zeros(ntd, ntd),
                jacobian: Matrix6xX::zeros(tree_len(nt)),
                dq: DMatrix::zeros(ntd, ntd),
                dv: DMatrix::zeros(ntd, ntd),
                ag: Matrix6xX::zeros(tree_len(nt)),
                jacobian_com: Matrix3xX::zeros(tree_len(nt)),
                regressor: DMatrix::zeros(if nder > 0 { tree_len(nt) } else { 0 }, nparam_der),
            },
            cholesky: CholeskyWorkspace {
                factor: DMatrix::zeros(nfac, nfac),
                rhs: DVector::zeros(nfac),
                stack: MemBuffer::new(req.or(StackReq::EMPTY)),
            },
        }
    }

    /// `ᵖX_i`: each body frame in its parent body frame (written by every algorithm that
    /// walks the tree in body frames: RNEA, g, h, kinetic energy, Coriolis).
    pub fn parent_x_body(&self) -> &[Transform<S>] {
        &self.parent_x_body
    }
    /// `⁰X_i`: each body frame in the world frame (kinematics, Jacobians, CRBA, ABA, Coriolis,
    /// potential energy; `frame_jacobian`, `frame_velocity`, `frame_acceleration` and `J̇`
    /// place only the bodies supporting their frame).
    pub fn world_x_body(&self) -> &[Transform<S>] {
        &self.world_x_body
    }
    /// `⁰X_f`: every frame in the world frame (`forward_kinematics`,
    /// `compute_joint_jacobians`; `frame_jacobian` writes its own frame).
    pub fn world_x_frame(&self) -> &[Transform<S>] {
        &self.world_x_frame
    }
    /// Spatial velocity of each body, body frame (RNEA, h, kinetic energy, Coriolis; not ABA,
    /// which works with world axes at each body's origin, nor the frame-motion functions,
    /// which keep theirs apart).
    pub fn v(&self) -> &[Motion<S>] {
        &self.v
    }
    /// Spatial acceleration of each body **plus the gravity offset** `−g` (`a₀ = [−g; 0]`),
    /// body frame: RNEA (for its q̈), h (q̈ = 0), g (q̇ = q̈ = 0). Nothing else writes it (ABA
    /// keeps its world-axes accelerations apart, `frame_acceleration` its gravity-free ones).
    pub fn a(&self) -> &[Motion<S>] {
        &self.a
    }
    /// Spatial force transmitted by each body's joint (the subtree's), body frame (RNEA, g, h).
    pub fn f(&self) -> &[Force<S>] {
        &self.f
    }
    /// Joint torques/forces of the last `rnea` (length nv).
    pub fn tau(&self) -> &DVector<S> {
        &self.tau
    }
    /// Joint accelerations of the last forward dynamics (length nv).
    pub fn qdd(&self) -> &DVector<S> {
        &self.qdd
    }
    /// `M(q)` of the last `mass_matrix` (or forward dynamics of a mimic model), nv × nv.
    pub fn mass_matrix(&self) -> &DMatrix<S> {
        &self.mass_matrix
    }
    /// `C(q, q̇)` of the last `coriolis_matrix`, nv × nv.
    pub fn coriolis(&self) -> &DMatrix<S> {
        &self.coriolis
    }
    /// `g(q)` of the last `gravity_torques` (length nv).
    pub fn gravity(&self) -> &DVector<S> {
        &self.gravity
    }
    /// `h(q, q̇)` of the last `nonlinear_effects` (or forward dynamics of a mimic model).
    pub fn nle(&self) -> &DVector<S> {
        &self.nle
    }
    /// The frame Jacobian (6 × nv, rows `[v; ω]`) of the last Jacobian call.
    pub fn jacobian(&self) -> &Matrix6xX<S> {
        &self.jacobian
    }
    /// The planar task Jacobian (3 × nv) of the last `planar_jacobian` call.
    pub fn planar_jacobian(&self) -> &Matrix3xX<S> {
        &self.planar_jacobian
    }
    /// World-frame motion subspace of every tree joint (6 × nv_tree, columns at
    /// `Joint::idx_v_tree`), from the last `compute_joint_jacobians`; `None` before one.
    pub fn joint_axes_world(&self) -> Option<&Matrix6xX<S>> {
        self.joint_jacobians_ready.then_some(&self.joint_axes_world)
    }
    /// `∂τ/∂q` (nv × nv, tangent space) of the last `rnea_derivatives` / `aba_derivatives`.
    pub fn dtau_dq(&self) -> &DMatrix<S> {
        &self.dtau_dq
    }
    /// `∂τ/∂q̇` (nv × nv) of the last `rnea_derivatives` / `aba_derivatives`.
    pub fn dtau_dqd(&self) -> &DMatrix<S> {
        &self.dtau_dv
    }
    /// `τ̄ᵀ ∂τ/∂q` (nv, tangent space) of the last `rnea_vjp`.
    pub fn vjp_dq(&self) -> &DVector<S> {
        &self.vjp[0]
    }
    /// `τ̄ᵀ ∂τ/∂q̇` (nv) of the last `rnea_vjp`.
    pub fn vjp_dqd(&self) -> &DVector<S> {
        &self.vjp[1]
    }
    /// `τ̄ᵀ ∂τ/∂q̈ = M τ̄` (nv) of the last `rnea_vjp`.
    pub fn vjp_dqdd(&self) -> &DVector<S> {
        &self.vjp[2]
    }
    /// `∂g/∂q` (nv × nv) of the last `gravity_derivatives`.
    pub fn dg_dq(&self) -> &DMatrix<S> {
        &self.dg_dq
    }
    /// `∂q̈/∂q` (nv × nv) of the last `aba_derivatives`.
    pub fn dqdd_dq(&self) -> &DMatrix<S> {
        &self.dqdd_dq
    }
    /// `∂q̈/∂q̇` (nv × nv) of the last `aba_derivatives`.
    pub fn dqdd_dqd(&self) -> &DMatrix<S> {
        &self.dqdd_dv
    }
    /// `M⁻¹` (nv × nv, symmetric) of the last `mass_matrix_inverse` / `aba_derivatives`.
    pub fn minv(&self) -> &DMatrix<S> {
        &self.minv
    }
    /// Centre of mass (world frame, m) of the last COM, COM Jacobian or `ccrba` call.
    pub fn com(&self) -> &Vector3<S> {
        &self.com
    }
    /// Velocity of the centre of mass (world frame, m/s) of the last
    /// `center_of_mass_velocity`.
    pub fn com_velocity(&self) -> &Vector3<S> {
        &self.com_velocity
    }
    /// `J_c` (3 × nv, world frame) of the last `jacobian_center_of_mass`.
    pub fn jacobian_com(&self) -> &Matrix3xX<S> {
        &self.jacobian_com
    }
    /// `A_g` (6 × nv, `[linear; angular about the COM]`, world axes) of the last `ccrba`.
    pub fn centroidal_matrix(&self) -> &Matrix6xX<S> {
        &self.ag
    }
    /// `h_g = A_g q̇` of the last `ccrba`.
    pub fn centroidal_momentum(&self) -> &Vector6<S> {
        &self.hg
    }
    /// `J̇` (6 × nv) of the last `frame_jacobian_time_variation`.
    pub fn jacobian_dot(&self) -> &Matrix6xX<S> {
        &self.jacobian_dot
    }
    /// `Y` (nv × 10 (nb − 1)) of the last `joint_torque_regressor`: `τ = Y π` (see
    /// [`crate::regressor`]).
    pub fn torque_regressor(&self) -> &DMatrix<S> {
        &self.regressor
    }
    /// `Y_T` (length 10 (nb − 1)) of the last `kinetic_energy_regressor`.
    pub fn kinetic_energy_regressor(&self) -> &DVector<S> {
        &self.kinetic_regressor
    }
    /// `Y_V` (length 10 (nb − 1)) of the last `potential_energy_regressor`.
    pub fn potential_energy_regressor(&self) -> &DVector<S> {
        &self.potential_regressor
    }
    /// Kinetic energy of the last `kinetic_energy` call, J.
    pub fn kinetic_energy(&self) -> S {
        self.kinetic_energy
    }
    /// Potential energy of the last `potential_energy` call, J.
    pub fn potential_energy(&self) -> S {
        self.potential_energy
    }
}

impl<S: Real> std::fmt::Debug for Data<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Data")
            .field("model_id", &self.model_id)
            .field("nbodies", &self.v.len())
            .field("nv", &self.tau.len())
            .finish_non_exhaustive()
    }
}
