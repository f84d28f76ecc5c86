//! Errors raised while building a model and while checking algorithm inputs.

use thiserror::Error;

/// A kinematic tree that cannot be built. Every variant names the offending link or joint.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// The model has no link at all.
    #[error("the robot has no links")]
    Empty,
    /// Two links share a name.
    #[error("duplicate link name '{0}'")]
    DuplicateLink(String),
    /// Two joints share a name.
    #[error("duplicate joint name '{0}'")]
    DuplicateJoint(String),
    /// A joint names a parent or child link that does not exist.
    #[error("joint '{joint}' names {role} link '{link}', which does not exist")]
    MissingLink {
        /// The joint.
        joint: String,
        /// `parent` or `child`.
        role: &'static str,
        /// The missing link name.
        link: String,
    },
    /// A link is the child of more than one joint.
    #[error("link '{link}' has two parent joints: '{first}' and '{second}'")]
    TwoParents {
        /// The link.
        link: String,
        /// First parent joint.
        first: String,
        /// Second parent joint.
        second: String,
    },
    /// More than one link has no parent.
    #[error("the robot has several root links ({}); a URDF must form a single tree", .0.join(", "))]
    MultipleRoots(Vec<String>),
    /// The joints form a cycle (every link has a parent, or some links are unreachable).
    #[error("the joints form a cycle through link '{0}'; a URDF must form a tree")]
    Cycle(String),
    /// A joint axis is zero or not finite.
    #[error("joint '{0}' has a zero or non-finite axis")]
    BadAxis(String),
    /// A number (origin, inertia, mass, limit, mimic coefficient) is NaN or infinite.
    #[error("{what} of {owner} is not finite")]
    NonFinite {
        /// The link, joint or option it belongs to.
        owner: Owner,
        /// Which quantity.
        what: &'static str,
    },
    /// A parameter vector of the wrong length.
    #[error("expected {expected} dynamic parameters (10 per moving body), got {got}")]
    ParameterCount {
        /// 10 (nb − 1).
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A mass or inertia entry that is subnormal: non-zero but below f64's normal range, so
    /// its reciprocal overflows (the pivots built from it are not finite).
    #[error(
        "link '{link}' has a subnormal {what} entry {value:e} (non-zero but below 2.2e-308, f64's normal range: its reciprocal overflows); use 0 or a value of normal size"
    )]
    Subnormal {
        /// The link.
        link: String,
        /// `mass`, `first moment` or `rotational inertia`.
        what: &'static str,
        /// The entry.
        value: f64,
    },
    /// A negative mass.
    #[error("link '{link}' has negative mass {mass} kg")]
    NegativeMass {
        /// The link.
        link: String,
        /// The mass, kg.
        mass: f64,
    },
    /// A mimic joint names a joint that does not exist.
    #[error("mimic joint '{joint}' follows '{master}', which does not exist")]
    MimicMissingMaster {
        /// The mimic joint.
        joint: String,
        /// The missing master.
        master: String,
    },
    /// A mimic joint or its master is not a 1-DoF moving joint.
    #[error("mimic joint '{joint}': {reason}")]
    MimicInvalid {
        /// The mimic joint.
        joint: String,
        /// Why.
        reason: String,
    },
    /// Mimic joints follow each other in a cycle.
    #[error("mimic joints form a cycle through '{0}'")]
    MimicCycle(String),
    /// A placement given to a setter is not a proper rotation.
    #[error("the placement of {owner} is not a rotation (|RᵀR − 1| = {defect:e}, or det R < 0)")]
    NotARotation {
        /// The joint.
        owner: Owner,
        /// Largest entry of `RᵀR − 1`.
        defect: f64,
    },
    /// A body index out of range given to a setter.
    #[error("body index {body} is out of range {first}..{count}")]
    BodyIndex {
        /// The index.
        body: usize,
        /// Smallest valid index.
        first: usize,
        /// Number of bodies.
        count: usize,
    },
    /// A joint type or option urdyn does not support.
    #[error("joint '{joint}': {reason}")]
    Unsupported {
        /// The joint.
        joint: String,
        /// What is unsupported.
        reason: String,
    },
}

/// What a [`ModelError`] is about: a link, a joint, or the build options.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Owner {
    /// A link (by name).
    Link(String),
    /// A joint (by name).
    Joint(String),
    /// The build options (gravity).
    Options,
}

impl std::fmt::Display for Owner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Owner::Link(n) => write!(f, "link '{n}'"),
            Owner::Joint(n) => write!(f, "joint '{n}'"),
            Owner::Options => write!(f, "the build options"),
        }
    }
}

/// An invalid argument to an algorithm: wrong length, non-finite value or unknown name.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InputError {
    /// A vector has the wrong length.
    #[error("{name} has length {got}, expected {expected}")]
    Length {
        /// Which argument (`q`, `qd`, `qdd`, `tau`).
        name: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// A vector holds NaN or ±∞.
    #[error("{name}[{index}] is not finite ({value})")]
    NonFinite {
        /// Which argument.
        name: &'static str,
        /// Position of the first bad entry.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A frame name that the model does not have.
    #[error("unknown frame '{0}'")]
    UnknownFrame(String),
    /// A frame index out of range.
    #[error("frame index {0} is out of range")]
    FrameIndex(usize),
    /// The model is not planar, or a motion plane of another model was given.
    #[error("the model is not planar: {0}")]
    NotPlanar(String),
    /// The `Data` lacks buffers the algorithm needs (e.g. one made by `Data::kinematic`).
    #[error("{0}")]
    Data(String),
    /// The moving bodies have no mass: the centre of mass (and centroidal quantities) are
    /// undefined.
    #[error("the moving bodies have zero total mass: the centre of mass is undefined")]
    Massless,
    /// A `Data` used with another model than the one it was made for.
    #[error(
        "this Data was made for another model (model '{model}' has id {model_id}, the Data was made for id {data_id}); make one with Data::new(&model)"
    )]
    WrongModel {
        /// Name of the model passed.
        model: String,
        /// Its id.
        model_id: u64,
        /// The id the Data was made for.
        data_id: u64,
    },
    /// A floating-base quaternion far from unit norm (or zero).
    #[error(
        "the quaternion of joint '{joint}' has norm {norm:e}; expected 1 (q = [x, y, z, qx, qy, qz, qw])"
    )]
    Quaternion {
        /// The floating joint.
        joint: String,
        /// Its norm.
        norm: f64,
    },
}

/// Forward dynamics failed because the mass matrix is singular at this configuration.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DynamicsError {
    /// Bad input.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The articulated inertia seen by a joint (or the mass matrix) is singular.
    #[error(
        "the mass matrix is singular at this configuration (joint '{joint}' sees no inertia: pivot {pivot:e}); forward dynamics is undefined"
    )]
    Singular {
        /// The joint whose pivot vanished.
        joint: String,
        /// The pivot value.
        pivot: f64,
    },
}
