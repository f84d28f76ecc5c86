//! Rigid constraints on frames: point contacts (3-D), frame contacts (6-D) and loop closures
//! between two frames of the tree, their Jacobian `J_c`, drift `γ = J̇_c q̇` and Baumgarte
//! correction.
//!
//! A constraint ties frame `c₁` (a frame of the model, optionally offset by a placement) to
//! frame `c₂`: another frame of the tree (a **loop closure**) or a placement fixed in the
//! world (a **contact**). It is written at the acceleration level,
//!
//! ```text
//! J_c q̈ + γ = a*,      a* = −K_p e_p − K_d e_v   (Baumgarte, zero when K_p = K_d = 0)
//! ```
//!
//! and its multiplier `λ` enters the equation of motion as `M q̈ + h = τ + J_cᵀ λ`: `λ` is
//! the force (3-D) or wrench (6-D) the constraint applies to the body of `c₁` (and `−λ` to
//! the body of `c₂`), expressed in the constraint's reference:
//!
//! | kind | [`JacobianConvention`] | rows of `J_c q̇` | `λ` |
//! |---|---|---|---|
//! | 3-D | `Local` | `ᶜ¹R₀ (ṗ₁ − ṗ₂)`, the origins' relative velocity in `c₁` axes | force at `c₁`, `c₁` axes |
//! | 3-D | `WorldAligned`, `World` | `ṗ₁ − ṗ₂` in world axes | force at `c₁`, world axes |
//! | 6-D | `Local` | `ν₁ − ᶜ¹X_c² ν₂`, the relative twist in `c₁` | wrench at `c₁`, `c₁` axes |
//! | 6-D | `WorldAligned` | the relative twist at `c₁`'s origin, world axes | wrench at `c₁`, world axes |
//! | 6-D | `World` | the relative twist at the world origin, world axes | wrench at the world origin |
//!
//! The drift `γ` is the time derivative of those rows at `q̈ = 0`, with the reference's
//! rotation (3-D) and point (6-D `WorldAligned`) frozen as Pinocchio does (the same
//! constraint; only the axes of `λ` differ). Errors: 3-D `e_p = p₁ − p₂`, `e_v = ṗ₁ − ṗ₂`
//! in the reference's axes; 6-D `e_p = log₆(ᶜ²X_c¹)` and `e_v = ν₁ − ᶜ¹X_c² ν₂` in `c₁`,
//! mapped to the reference like a motion. A contact declared without a world anchor has no
//! position error (`e_p = 0`): only `K_d` acts.
//!
//! Constraint sets are validated once ([`ConstraintSet::new`]) against a model; frames are
//! named, and every error names its constraint.

use crate::Data;
use crate::jacobian::JacobianConvention;
use crate::kinematics::place_body_in_world;
use nalgebra::{DMatrix, DVector, Vector3};
use urdyn_model::{InputError, JointModel, Model};
use urdyn_spatial::{Motion, Real, Transform};

/// Most stacked constraint rows of one set: the Delassus matrix and its factor are m × m (16 MB
/// at this limit).
pub const MAX_CONSTRAINT_ROWS: usize = 1024;

/// The dimension of a constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintKind {
    /// The origins of `c₁` and `c₂` coincide (3 rows: a point contact, a ball joint).
    Point,
    /// `c₁` and `c₂` coincide (6 rows: a flat foot, a weld, a fixed joint).
    Frame,
}

impl ConstraintKind {
    /// Rows of the constraint: 3 or 6.
    pub fn dim(self) -> usize {
        match self {
            ConstraintKind::Point => 3,
            ConstraintKind::Frame => 6,
        }
    }
}

/// A constraint as declared by a user, by frame names (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintSpec {
    /// Name used in errors and outputs [default: `frame1` or `frame1-frame2`].
    pub name: Option<String>,
    /// 3-D or 6-D.
    pub kind: ConstraintKind,
    /// The frame `c₁` is attached to (any frame of the model: link or joint).
    pub frame1: String,
    /// `c₁` in `frame1` (default: the identity).
    pub placement1: Transform,
    /// The frame `c₂` is attached to; `None`: `c₂` is fixed in the world (a contact).
    pub frame2: Option<String>,
    /// With `frame2`: `c₂` in `frame2` (default: the identity). Without: `c₂` in the world (the anchor of
    /// the Baumgarte position error); `None` means no position error.
    pub placement2: Option<Transform>,
    /// The frame the rows and `λ` are expressed in.
    pub reference: JacobianConvention,
    /// Baumgarte position gain `K_p ≥ 0`, 1/s².
    pub kp: f64,
    /// Baumgarte velocity gain `K_d ≥ 0`, 1/s.
    pub kd: f64,
}

impl ConstraintSpec {
    /// A contact of `frame` with the world: `kind`, local reference, no Baumgarte terms.
    pub fn contact(frame: &str, kind: ConstraintKind) -> Self {
        Self {
            name: None,
            kind,
            frame1: frame.to_string(),
            placement1: Transform::identity(),
            frame2: None,
            placement2: None,
            reference: JacobianConvention::Local,
            kp: 0.0,
            kd: 0.0,
        }
    }

    /// A loop closure between `frame1` and `frame2`: `kind`, local reference.
    pub fn closure(frame1: &str, frame2: &str, kind: ConstraintKind) -> Self {
        Self {
            frame2: Some(frame2.to_string()),
            ..Self::contact(frame1, kind)
        }
    }
}

/// Why a constraint set or a constrained-dynamics call was refused.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum ConstraintError {
    /// Bad numeric input (lengths, finiteness, the `Data` of another model).
    #[error(transparent)]
    Input(#[from] InputError),
    /// The mass matrix is singular.
    #[error(transparent)]
    Dynamics(#[from] urdyn_model::DynamicsError),
    /// A frame the model does not have.
    #[error("constraint '{constraint}': unknown frame '{frame}'{}", suggest(.close))]
    UnknownFrame {
        /// The constraint.
        constraint: String,
        /// The name given.
        frame: String,
        /// The model's frame names closest to it.
        close: Vec<String>,
    },
    /// Both frames are on one body, or a contact's frame is fixed to the world: the
    /// constraint holds whatever the motion and has no Jacobian.
    #[error("constraint '{constraint}': {reason}")]
    Vacuous {
        /// The constraint.
        constraint: String,
        /// Which case.
        reason: String,
    },
    /// A gain, a placement or a setting that is not a finite number in range.
    #[error("constraint '{constraint}': {field} = {value} is not {expected}")]
    BadValue {
        /// The constraint (or `settings`).
        constraint: String,
        /// The field.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// More rows than [`MAX_CONSTRAINT_ROWS`].
    #[error("{rows} constraint rows, more than the limit of {limit}")]
    TooManyRows {
        /// Rows asked for.
        rows: usize,
        /// The limit.
        limit: usize,
    },
    /// Two constraints of one name.
    #[error("two constraints are named '{0}'")]
    DuplicateName(String),
    /// A constraint set of another model, or a workspace made for another set.
    #[error("{0}")]
    Mismatch(String),
    /// The Delassus matrix `J_c M⁻¹ J_cᵀ` is singular without damping: the constraint's rows
    /// repeat those before it (an over-constrained set) or it cannot move at this state.
    #[error(
        "constraint '{constraint}' (row {row}) is redundant with the constraints before it or cannot move at this configuration (Delassus pivot {pivot:e} relative to its diagonal); remove it or set a proximal damping mu > 0"
    )]
    Redundant {
        /// The constraint owning the row.
        constraint: String,
        /// The row of the stacked constraints.
        row: usize,
        /// Relative pivot.
        pivot: f64,
    },
    /// The proximal iterations did not reach the tolerance: the constraints are inconsistent
    /// (they ask for accelerations no motion satisfies) or more iterations are needed.
    #[error(
        "the constrained dynamics did not converge in {iterations} proximal iterations: constraint residual {residual:e} > tolerance {tolerance:e} (the constraints contradict each other, or raise max_iter / mu)"
    )]
    NotConverged {
        /// Iterations done.
        iterations: usize,
        /// `‖J_c q̈ + γ − a*‖∞` at the end.
        residual: f64,
        /// The tolerance asked.
        tolerance: f64,
    },
}

fn suggest(close: &[String]) -> String {
    if close.is_empty() {
        String::new()
    } else {
        format!(" (closest: {})", close.join(", "))
    }
}

/// Up to three frame names of `model` closest to `name` (normalised Levenshtein ≥ 0.5, or
/// containing it).
pub fn close_frame_names<S: Real>(model: &Model<S>, name: &str) -> Vec<String> {
    let mut scored: Vec<(f64, &str)> = model
        .frames()
        .iter()
        .map(|f| {
            let s = strsim::normalized_levenshtein(&f.name.to_lowercase(), &name.to_lowercase());
            let contains = !name.is_empty() && f.name.to_lowercase().contains(&name.to_lowercase());
            (if contains { s.max(0.6) } else { s }, f.name.as_str())
        })
        .filter(|(s, _)| *s >= 0.5)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(b.1)));
    let mut out: Vec<String> = Vec::new();
    for (_, n) in scored {
        if !out.iter().any(|o| o == n) {
            out.push(n.to_string());
        }
        if out.len() == 3 {
            break;
        }
    }
    out
}

/// One validated constraint: bodies and placements resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    name: String,
    kind: ConstraintKind,
    body1: usize,
    /// `ᵇ¹X_c¹`.
    body1_x_c1: Transform,
    body2: usize,
    /// `ᵇ²X_c²` (body 2 = 0: the world anchor).
    body2_x_c2: Transform,
    anchored: bool,
    reference: JacobianConvention,
    kp: f64,
    kd: f64,
    row: usize,
}

impl Constraint {
    /// Its name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// 3-D or 6-D.
    pub fn kind(&self) -> ConstraintKind {
        self.kind
    }
    /// Its reference frame.
    pub fn reference(&self) -> JacobianConvention {
        self.reference
    }
    /// First row in the stacked `J_c`, `γ`, `λ`.
    pub fn row(&self) -> usize {
        self.row
    }
    /// Rows: 3 or 6.
    pub fn dim(&self) -> usize {
        self.kind.dim()
    }
    /// The body of `c₁` and `ᵇ¹X_c¹`.
    pub fn frame1(&self) -> (usize, &Transform) {
        (self.body1, &self.body1_x_c1)
    }
    /// The body of `c₂` (0: the world) and `ᵇ²X_c²`.
    pub fn frame2(&self) -> (usize, &Transform) {
        (self.body2, &self.body2_x_c2)
    }
    /// Whether the constraint is a contact with the world (no second body).
    pub fn is_contact(&self) -> bool {
        self.body2 == 0
    }
    /// Baumgarte gains `(K_p, K_d)`.
    pub fn gains(&self) -> (f64, f64) {
        (self.kp, self.kd)
    }
}

/// A validated, ordered set of constraints of one model; rows are stacked in order.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintSet {
    constraints: Vec<Constraint>,
    rows: usize,
    model_id: u64,
    nv: usize,
}

fn check_transform(name: &str, field: &'static str, x: &Transform) -> Result<(), ConstraintError> {
    let bad = x
        .rotation
        .iter()
        .chain(x.translation.iter())
        .find(|v| !v.is_finite());
    if let Some(&v) = bad {
        return Err(ConstraintError::BadValue {
            constraint: name.to_string(),
            field,
            value: v,
            expected: "finite",
        });
    }
    let r = &x.rotation;
    let err = (r.transpose() * r - nalgebra::Matrix3::identity()).amax();
    if err > 1e-9 || r.determinant() < 0.0 {
        return Err(ConstraintError::BadValue {
            constraint: name.to_string(),
            field,
            value: err,
            expected: "a rotation (orthonormal to 1e-9, determinant +1)",
        });
    }
    Ok(())
}

impl ConstraintSet {
    /// Validates `specs` against `model`: frames exist (unknown names come with the closest
    /// ones), placements are rigid transforms, gains are finite and ≥ 0, names are unique,
    /// no constraint is vacuous (both frames on one body, or a contact of a frame fixed to
    /// the world), at most [`MAX_CONSTRAINT_ROWS`] rows. Mimic joints are allowed.
    pub fn new<S: Real>(
        model: &Model<S>,
        specs: &[ConstraintSpec],
    ) -> Result<Self, ConstraintError> {
        let rows: usize = specs.iter().map(|s| s.kind.dim()).sum();
        if rows > MAX_CONSTRAINT_ROWS {
            return Err(ConstraintError::TooManyRows {
                rows,
                limit: MAX_CONSTRAINT_ROWS,
            });
        }
        let mut constraints = Vec::with_capacity(specs.len());
        let mut row = 0;
        for spec in specs {
            let name = spec.name.clone().unwrap_or_else(|| match &spec.frame2 {
                Some(f2) => format!("{}-{}", spec.frame1, f2),
                None => spec.frame1.clone(),
            });
            if constraints.iter().any(|c: &Constraint| c.name == name) {
                return Err(ConstraintError::DuplicateName(name));
            }
            let frame = |f: &str| {
                model
                    .frame_id(f)
                    .map_err(|_| ConstraintError::UnknownFrame {
                        constraint: name.clone(),
                        frame: f.to_string(),
                        close: close_frame_names(model, f),
                    })
                    .map(|id| &model.frames()[id])
            };
            let f1 = frame(&spec.frame1)?;
            check_transform(&name, "placement1", &spec.placement1)?;
            for (field, g) in [("kp", spec.kp), ("kd", spec.kd)] {
                if !(g.is_finite() && g >= 0.0) {
                    return Err(ConstraintError::BadValue {
                        constraint: name,
                        field,
                        value: g,
                        expected: "finite and >= 0",
                    });
                }
            }
            let to_f64 = |x: &Transform<S>| {
                Transform::new(x.rotation.map(|v| v.re()), x.translation.map(|v| v.re()))
            };
            let body1_x_c1 = to_f64(&f1.placement) * spec.placement1;
            let (body2, body2_x_c2, anchored) = match &spec.frame2 {
                Some(f2name) => {
                    let f2 = frame(f2name)?;
                    let p2 = spec.placement2.unwrap_or_default();
                    check_transform(&name, "placement2", &p2)?;
                    if f2.body == f1.body {
                        return Err(ConstraintError::Vacuous {
                            constraint: name,
                            reason: format!(
                                "frames '{}' and '{}' are on one rigid body: nothing can move between them",
                                spec.frame1, f2name
                            ),
                        });
                    }
                    (f2.body, to_f64(&f2.placement) * p2, true)
                }
                None => {
                    if let Some(a) = &spec.placement2 {
                        check_transform(&name, "placement2", a)?;
                    }
                    if f1.body == 0 {
                        return Err(ConstraintError::Vacuous {
                            constraint: name,
                            reason: format!(
                                "frame '{}' is fixed to the world: a contact with the world holds by itself",
                                spec.frame1
                            ),
                        });
                    }
                    (
                        0,
                        spec.placement2.unwrap_or_default(),
                        spec.placement2.is_some(),
                    )
                }
            };
            if f1.body == 0 {
                // A loop closure whose first frame is on the world: swap so that c₁ moves.
                return Err(ConstraintError::Vacuous {
                    constraint: name,
                    reason: format!(
                        "frame1 '{}' is fixed to the world: give the moving frame first",
                        spec.frame1
                    ),
                });
            }
            constraints.push(Constraint {
                name,
                kind: spec.kind,
                body1: f1.body,
                body1_x_c1,
                body2,
                body2_x_c2,
                anchored,
                reference: spec.reference,
                kp: spec.kp,
                kd: spec.kd,
                row,
            });
            row += spec.kind.dim();
        }
        Ok(Self {
            constraints,
            rows: row,
            model_id: model.id(),
            nv: model.nv(),
        })
    }

    /// The constraints in order.
    pub fn constraints(&self) -> &[Constraint] {
        &self.constraints
    }
    /// Stacked rows `m` (3 per point, 6 per frame constraint).
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Whether there are no constraints.
    pub fn is_empty(&self) -> bool {
        self.constraints.is_empty()
    }
    /// The constraint owning stacked row `row`.
    pub fn constraint_of_row(&self, row: usize) -> &Constraint {
        let k = self.constraints.partition_point(|c| c.row + c.dim() <= row);
        &self.constraints[k.min(self.constraints.len() - 1)]
    }
    /// Fails unless this set was made for `model` (or a clone of it).
    pub fn check_model<S: Real>(&self, model: &Model<S>) -> Result<(), ConstraintError> {
        if self.model_id != model.id() || self.nv != model.nv() {
            return Err(ConstraintError::Mismatch(
                "this constraint set was made for another model".into(),
            ));
        }
        Ok(())
    }
}

/// The kinematic quantities of a constraint set at one state, for any scalar: `J_c`
/// (m × nv), the drift `γ` and the Baumgarte target `a*` (m), in the rows' references; the
/// world placements, spatial velocities and bias accelerations (`q̈ = 0`, no gravity) of
/// every body at the world origin.
#[derive(Clone, Debug)]
pub struct ConstraintKinematics<S: Real = f64> {
    pub(crate) jacobian: DMatrix<S>,
    /// On tree coordinates (m × nv_tree) for models with mimic joints: `J_c = J_tree G`.
    jacobian_tree: DMatrix<S>,
    pub(crate) drift: DVector<S>,
    pub(crate) target: DVector<S>,
    /// Velocity error `e_v` stacked (the rows of `J_c q̇`).
    pub(crate) velocity: DVector<S>,
    /// Position error `e_p` stacked (zero rows for contacts without an anchor).
    pub(crate) position_error: DVector<S>,
    pub(crate) ov: Vec<Motion<S>>,
    pub(crate) oa: Vec<Motion<S>>,
}

impl<S: Real> ConstraintKinematics<S> {
    /// Buffers for `set` on `model`.
    pub fn new(model: &Model<S>, set: &ConstraintSet) -> Self {
        let (m, nv, nb) = (set.rows(), model.nv(), model.nbodies());
        Self {
            jacobian: DMatrix::zeros(m, nv),
            jacobian_tree: if model.mimic().is_identity() {
                DMatrix::zeros(0, 0)
            } else {
                DMatrix::zeros(m, model.nv_tree())
            },
            drift: DVector::zeros(m),
            target: DVector::zeros(m),
            velocity: DVector::zeros(m),
            position_error: DVector::zeros(m),
            ov: vec![Motion::zero(); nb],
            oa: vec![Motion::zero(); nb],
        }
    }

    /// `J_c` (m × nv).
    pub fn jacobian(&self) -> &DMatrix<S> {
        &self.jacobian
    }
    /// `γ = J̇_c q̇` (m).
    pub fn drift(&self) -> &DVector<S> {
        &self.drift
    }
    /// The Baumgarte target `a* = −K_p e_p − K_d e_v` (m).
    pub fn target(&self) -> &DVector<S> {
        &self.target
    }
    /// `J_c q̇`, the constraint velocity (m).
    pub fn velocity(&self) -> &DVector<S> {
        &self.velocity
    }
    /// The position error `e_p` in the rows' references (m; zero for a contact without an
    /// anchor).
    pub fn position_error(&self) -> &DVector<S> {
        &self.position_error
    }

    /// Computes `J_c`, and with `qd` the drift, constraint velocity and Baumgarte target, at
    /// `(q, q̇)`. Uses `data`'s joint Jacobians (`compute_joint_jacobians`).
    pub fn compute(
        &mut self,
        model: &Model<S>,
        data: &mut Data<S>,
        set: &ConstraintSet,
        q: &[S],
        qd: Option<&[S]>,
    ) -> Result<(), ConstraintError> {
        data.check_model(model)?;
        set.check_model(model)?;
        model.check_configuration(q)?;
        if let Some(qd) = qd {
            model.check_velocity("qd", qd)?;
        }
        if self.jacobian.nrows() != set.rows()
            || self.jacobian.ncols() != model.nv()
            || self.ov.len() != model.nbodies()
        {
            return Err(ConstraintError::Mismatch(
                "these constraint buffers were made for another constraint set or model".into(),
            ));
        }
        // On tree coordinates (q_tree = G q + q₀, q̇_tree = G q̇), then J_c = J_tree G.
        let identity = model.mimic().is_identity();
        let mut jac = std::mem::take(if identity {
            &mut self.jacobian
        } else {
            &mut self.jacobian_tree
        });
        crate::tree::on_tree(model, data, q, qd, None, |data, q, qd, _| {
            self.tree_pass(
                model,
                data,
                set,
                q,
                (!qd.is_empty() || model.nv() == 0).then_some(qd),
                &mut jac,
            )
        });
        if identity {
            self.jacobian = jac;
        } else {
            model
                .mimic()
                .reduce_columns(set.rows(), jac.as_slice(), self.jacobian.as_mut_slice());
            self.jacobian_tree = jac;
        }
        Ok(())
    }

    fn tree_pass(
        &mut self,
        model: &Model<S>,
        data: &mut Data<S>,
        set: &ConstraintSet,
        q: &[S],
        qd: Option<&[S]>,
        jac: &mut DMatrix<S>,
    ) {
        // Placements and world joint axes, on tree coordinates.
        data.world_x_body[0] = Transform::identity();
        self.ov[0] = Motion::zero();
        self.oa[0] = Motion::zero();
        for i in 1..model.nbodies() {
            let oxi = place_body_in_world(model, data, i, q);
            let joint = &model.joints()[i];
            let c0 = joint.idx_v_tree();
            joint.kind().columns_in(
                &oxi,
                &mut data.joint_axes_world.as_mut_slice()[6 * c0..6 * (c0 + joint.nv())],
            );
            if let Some(qd) = qd {
                let p = model.parents()[i];
                let mut ov = self.ov[p];
                for k in 0..joint.nv() {
                    let s = Motion::from_vector(&data.joint_axes_world.column(c0 + k).into_owned());
                    ov += s * qd[joint.idx_v_tree() + k];
                }
                let mut oa = self.oa[p] + self.ov[p].cross(&ov);
                if joint.kind().has_bias() {
                    oa += oxi.act_motion(&joint.kind().bias(joint.q_of(q), joint.v_of(qd)));
                }
                self.ov[i] = ov;
                self.oa[i] = oa;
            }
        }
        data.joint_jacobians_ready = false;
        jac.fill(S::zero());
        for c in set.constraints() {
            self.constraint_rows(model, data, c, qd.is_some(), jac);
        }
    }

    fn constraint_rows(
        &mut self,
        model: &Model<S>,
        data: &Data<S>,
        c: &Constraint,
        with_velocity: bool,
        jacobian: &mut DMatrix<S>,
    ) {
        let r0 = c.row;
        let o_x_c1 = data.world_x_body[c.body1] * c.body1_x_c1.cast::<S>();
        let o_x_c2 = data.world_x_body[c.body2] * c.body2_x_c2.cast::<S>();
        let (p1, p2) = (o_x_c1.translation, o_x_c2.translation);
        let r1t = o_x_c1.rotation.transpose();
        let axes = data.joint_axes_world.as_slice();
        let column = |k: usize| {
            Motion::new(
                Vector3::new(axes[6 * k], axes[6 * k + 1], axes[6 * k + 2]),
                Vector3::new(axes[6 * k + 3], axes[6 * k + 4], axes[6 * k + 5]),
            )
        };
        // Columns of body 1's support with sign +1, body 2's with −1 (a common ancestor's
        // columns appear in both and cancel: they are visited twice).
        let visit = |body: usize, sign: S, point: &Vector3<S>, jac: &mut DMatrix<S>| {
            let mut b = body;
            while b != 0 {
                let joint = &model.joints()[b];
                for k in 0..joint.nv() {
                    let col = joint.idx_v_tree() + k;
                    let s = column(joint.idx_v_tree() + k);
                    let row: [S; 6] = match (c.kind, c.reference) {
                        (ConstraintKind::Point, JacobianConvention::Local) => {
                            let v = r1t * (s.linear + s.angular.cross(point));
                            [v.x, v.y, v.z, S::zero(), S::zero(), S::zero()]
                        }
                        (ConstraintKind::Point, _) => {
                            let v = s.linear + s.angular.cross(point);
                            [v.x, v.y, v.z, S::zero(), S::zero(), S::zero()]
                        }
                        (ConstraintKind::Frame, JacobianConvention::Local) => {
                            arr(&o_x_c1.inv_act_motion(&s))
                        }
                        (ConstraintKind::Frame, JacobianConvention::WorldAligned) => {
                            arr(&Motion::new(s.linear + s.angular.cross(&p1), s.angular))
                        }
                        (ConstraintKind::Frame, JacobianConvention::World) => arr(&s),
                    };
                    for (d, v) in row.iter().enumerate().take(c.kind.dim()) {
                        jac[(r0 + d, col)] += sign * *v;
                    }
                }
                b = model.parents()[b];
            }
        };
        // A point constraint moves each body's point (its own origin), a frame constraint
        // measures both twists at c₁ (`point` is read by the point rows only).
        visit(c.body1, S::one(), &p1, jacobian);
        if c.body2 != 0 {
            visit(c.body2, -S::one(), &p2, jacobian);
        }
        if !with_velocity {
            return;
        }
        let (ov1, oa1, ov2, oa2) = (
            self.ov[c.body1],
            self.oa[c.body1],
            self.ov[c.body2],
            self.oa[c.body2],
        );
        let (kp, kd) = (S::from_f64(c.kp), S::from_f64(c.kd));
        // (drift, J q̇, e_p, e_v) in the reference.
        let (drift, vel, err_p, ev): ([S; 6], [S; 6], [S; 6], [S; 6]) = match c.kind {
            ConstraintKind::Point => {
                let pd1 = ov1.linear + ov1.angular.cross(&p1);
                let pd2 = ov2.linear + ov2.angular.cross(&p2);
                let acc1 = oa1.linear + oa1.angular.cross(&p1) + ov1.angular.cross(&pd1);
                let acc2 = oa2.linear + oa2.angular.cross(&p2) + ov2.angular.cross(&pd2);
                let (mut g, mut v, mut e) = (acc1 - acc2, pd1 - pd2, p1 - p2);
                if !c.anchored {
                    e = Vector3::zeros();
                }
                if c.reference == JacobianConvention::Local {
                    g = r1t * g;
                    v = r1t * v;
                    e = r1t * e;
                }
                let z = S::zero();
                let vel = [v.x, v.y, v.z, z, z, z];
                ([g.x, g.y, g.z, z, z, z], vel, [e.x, e.y, e.z, z, z, z], vel)
            }
            ConstraintKind::Frame => {
                let rel_v = ov1 - ov2;
                let rel_a = oa1 - oa2;
                // e_v in c₁ and e_p = log₆(ᶜ²X_c¹) in c₁.
                let ev_local = o_x_c1.inv_act_motion(&rel_v);
                let ep_local = if c.anchored {
                    o_x_c2.inverse_times(&o_x_c1).log6()
                } else {
                    Motion::zero()
                };
                let express = |m: &Motion<S>| match c.reference {
                    JacobianConvention::Local => *m,
                    JacobianConvention::WorldAligned => {
                        Motion::new(o_x_c1.rotation * m.linear, o_x_c1.rotation * m.angular)
                    }
                    JacobianConvention::World => o_x_c1.act_motion(m),
                };
                let (g, v) = match c.reference {
                    JacobianConvention::Local => {
                        // d/dt(ᶜ¹X₀ ν) = ᶜ¹X₀ ν̇ − ν_c1 × (ᶜ¹X₀ ν), ν_c1 = ᶜ¹X₀ ν₁.
                        let v1 = o_x_c1.inv_act_motion(&ov1);
                        (
                            o_x_c1.inv_act_motion(&rel_a) - v1.cross(&ev_local),
                            ev_local,
                        )
                    }
                    JacobianConvention::WorldAligned => {
                        let shift =
                            |m: &Motion<S>| Motion::new(m.linear + m.angular.cross(&p1), m.angular);
                        (shift(&rel_a), shift(&rel_v))
                    }
                    JacobianConvention::World => (rel_a, rel_v),
                };
                // e_v is the relative twist in c₁ mapped like e_p.
                (
                    arr(&g),
                    arr(&v),
                    arr(&express(&ep_local)),
                    arr(&express(&ev_local)),
                )
            }
        };
        for d in 0..c.kind.dim() {
            self.drift[r0 + d] = drift[d];
            self.velocity[r0 + d] = vel[d];
            self.target[r0 + d] = -(kp * err_p[d]) - kd * ev[d];
            self.position_error[r0 + d] = err_p[d];
        }
    }
}

#[cfg_attr(not(debug_assertions), inline(always))]
fn arr<S: Real>(m: &Motion<S>) -> [S; 6] {
    [
        m.linear.x,
        m.linear.y,
        m.linear.z,
        m.angular.x,
        m.angular.y,
        m.angular.z,
    ]
}
