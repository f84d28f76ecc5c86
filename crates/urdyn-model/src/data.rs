//! Preallocated scratch and results of the algorithms.

use crate::Model;
use faer::dyn_stack::{MemBuffer, StackReq};
use nalgebra::{DMatrix, DVector, Matrix3xX, Matrix6, Matrix6xX, Vector6};
use urdyn_spatial::{Force, Motion, SpatialInertia, Transform};

/// Everything the algorithms write, allocated once by [`Data::new`] for one [`Model`].
///
/// Per-body arrays are indexed like [`Model::parents`] (0 = world); per-frame arrays like
/// [`Model::frames`]. Unless stated otherwise a body quantity is expressed in the **body
/// frame**. Results stay valid until the next algorithm call that writes them; each
/// algorithm's documentation lists what it fills.
pub struct Data {
    /// `ᵖX_i`: body frame in its parent body frame.
    pub parent_x_body: Vec<Transform>,
    /// `⁰X_i`: body frame in the world frame (written by the kinematics, Jacobian, CRBA,
    /// Coriolis and potential-energy functions; the body-frame recursions RNEA, g, h and ABA
    /// only need `parent_x_body` and leave it as it was).
    pub world_x_body: Vec<Transform>,
    /// `⁰X_f`: every frame in the world frame.
    pub world_x_frame: Vec<Transform>,
    /// Spatial velocity of each body, body frame.
    pub v: Vec<Motion>,
    /// Spatial acceleration of each body, body frame (RNEA: includes the gravity offset
    /// `a₀ = −g`; ABA: the true acceleration plus the same offset).
    pub a: Vec<Motion>,
    /// Spatial force transmitted by each body's joint, body frame (RNEA).
    pub f: Vec<Force>,
    /// Composite inertia of each subtree (CRBA and Coriolis: world axes, origin at the
    /// floating base for a floating-base model, else the world origin).
    pub composite: Vec<SpatialInertia>,
    /// Joint torques/forces (RNEA), length nv.
    pub tau: DVector<f64>,
    /// Joint accelerations (ABA / forward dynamics), length nv.
    pub qdd: DVector<f64>,
    /// Joint-space mass matrix `M(q)`, nv × nv, full and symmetric (CRBA).
    pub mass_matrix: DMatrix<f64>,
    /// Christoffel-consistent Coriolis matrix `C(q, q̇)`, nv × nv.
    pub coriolis: DMatrix<f64>,
    /// Generalized gravity `g(q) = ∂V/∂q`, length nv.
    pub gravity: DVector<f64>,
    /// Nonlinear effects `h(q, q̇) = C(q, q̇) q̇ + g(q)`, length nv.
    pub nle: DVector<f64>,
    /// A frame Jacobian (6 × nv, rows `[v; ω]`), written by the Jacobian functions.
    pub jacobian: Matrix6xX<f64>,
    /// The planar task Jacobian `[ė₁·p, ė₂·p, φ̇]` (3 × nv) of the last `planar_jacobian` call,
    /// plane-frame rows.
    pub planar_jacobian: Matrix3xX<f64>,
    /// World-frame motion subspace of every tree joint, 6 × nv_tree (columns at
    /// `Joint::idx_tree_v`). After `compute_joint_jacobians` in the world frame proper; after
    /// CRBA and Coriolis with world axes but the origin at the floating base of a floating-base
    /// model (see `urdyn_algorithms::mass_matrix`).
    pub joint_axes_world: Matrix6xX<f64>,
    /// Their time derivatives `Ṡ = v_i ×ₘ S` (world frame), 6 × nv_tree (Coriolis).
    /// CRBA: `Iᶜᵢ Sᵢ`, the world-frame momentum of each joint's composite body moving along
    /// its joint axis, 6 × nv_tree (column `idx_tree_v + k` for axis `k` of joint `i`).
    pub composite_axis_forces: Matrix6xX<f64>,
    pub joint_axes_world_dot: Matrix6xX<f64>,
    /// Kinetic energy, J.
    pub kinetic_energy: f64,
    /// Potential energy `V = −Σ mᵢ gᵀ cᵢ`, J.
    pub potential_energy: f64,
    /// ABA: articulated-body inertia of each body (body frame); Coriolis: world inertia.
    pub articulated_inertia: Vec<Matrix6<f64>>,
    /// ABA: articulated bias force of each body; Coriolis: unused.
    pub bias_force: Vec<Force>,
    /// ABA: velocity-product acceleration `cᵢ = vᵢ ×ₘ S q̇ᵢ` of each body.
    pub bias_acceleration: Vec<Motion>,
    /// ABA: `U = Iᴬ S` (columns 0..nv of each joint); Coriolis: body Coriolis matrices.
    pub u_matrix: Vec<Matrix6<f64>>,
    /// ABA: `D⁻¹ = (Sᵀ Iᴬ S)⁻¹` (top-left nv × nv of each joint).
    pub d_inverse: Vec<Matrix6<f64>>,
    /// ABA: `u = τ − Sᵀ pᴬ` (first nv entries of each joint).
    pub u_vector: Vec<Vector6<f64>>,
    /// Scratch nv × nv matrix (Cholesky factor in forward dynamics with mimic joints).
    pub factor: faer::Mat<f64>,
    /// Scratch nv vector.
    pub scratch_v: faer::Mat<f64>,
    /// Workspace for dense factorizations.
    pub stack: MemBuffer,
    /// Scratch list of bodies (a support path), capacity nbodies.
    pub body_scratch: Vec<usize>,
}

impl Data {
    /// Allocates all buffers for `model`, including the dense `nv × nv` matrices (`M`, `C`,
    /// and for mimic models the Cholesky factor): `16·nv²` bytes (`24·nv²` with mimic joints),
    /// 400 MB at nv = 5000.
    pub fn new(model: &Model) -> Data {
        Self::allocate(model, true)
    }

    /// Buffers for the algorithms linear in the model size only — kinematics, Jacobians, RNEA,
    /// g, h, ABA (without mimic joints), energies — without the dense `nv × nv` matrices.
    /// The mass matrix, the Coriolis matrix and
    /// forward dynamics of mimic models return an error with such a `Data`.
    pub fn kinematic(model: &Model) -> Data {
        Self::allocate(model, false)
    }

    /// Whether this `Data` holds the dense `nv × nv` matrices ([`Data::new`]) for `model`.
    pub fn has_dense(&self, model: &Model) -> bool {
        self.mass_matrix.nrows() == model.nv && self.coriolis.nrows() == model.nv
    }

    fn allocate(model: &Model, dense: bool) -> Data {
        let nb = model.nbodies();
        let nf = model.frames.len();
        let nv = model.nv;
        let nd = if dense { nv } else { 0 };
        let nfac = if dense && model.has_mimic() { nv } else { 0 };
        let req = faer::linalg::cholesky::llt::factor::cholesky_in_place_scratch::<f64>(
            nfac,
            faer::Par::Seq,
            Default::default(),
        )
        .or(
            faer::linalg::cholesky::llt::solve::solve_in_place_scratch::<f64>(
                nfac,
                1,
                faer::Par::Seq,
            ),
        )
        .or(StackReq::new::<f64>(nv));
        Data {
            parent_x_body: vec![Transform::identity(); nb],
            world_x_body: vec![Transform::identity(); nb],
            world_x_frame: vec![Transform::identity(); nf],
            v: vec![Motion::zero(); nb],
            a: vec![Motion::zero(); nb],
            f: vec![Force::zero(); nb],
            composite: vec![SpatialInertia::zero(); nb],
            tau: DVector::zeros(nv),
            qdd: DVector::zeros(nv),
            mass_matrix: DMatrix::zeros(nd, nd),
            coriolis: DMatrix::zeros(nd, nd),
            gravity: DVector::zeros(nv),
            nle: DVector::zeros(nv),
            jacobian: Matrix6xX::zeros(nv),
            planar_jacobian: Matrix3xX::zeros(nv),
            joint_axes_world: Matrix6xX::zeros(model.nv_tree),
            joint_axes_world_dot: Matrix6xX::zeros(model.nv_tree),
            composite_axis_forces: Matrix6xX::zeros(model.nv_tree),
            kinetic_energy: 0.0,
            potential_energy: 0.0,
            articulated_inertia: vec![Matrix6::zeros(); nb],
            bias_force: vec![Force::zero(); nb],
            bias_acceleration: vec![Motion::zero(); nb],
            u_matrix: vec![Matrix6::zeros(); nb],
            d_inverse: vec![Matrix6::zeros(); nb],
            u_vector: vec![Vector6::zeros(); nb],
            factor: faer::Mat::zeros(nfac, nfac),
            scratch_v: faer::Mat::zeros(nv, 1),
            stack: MemBuffer::new(req),
            body_scratch: Vec::with_capacity(nb),
        }
    }
}

impl std::fmt::Debug for Data {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Data")
            .field("nbodies", &self.v.len())
            .field("nv", &self.tau.len())
            .finish_non_exhaustive()
    }
}
