//! `urdyn eval`: the batch JSON contract.
//!
//! Input `{"joint_names"?, "gravity"?, "frames"?, "quantities"?, "states": [{"q", "qd"?, "qdd"?, "tau"?}]}`;
//! output `{"robot", "nq", "nv", "joint_names", "gravity", "states": [{"q", "qd", "qdd", "tau_in", "M", "C",
//! "g", "h", "tau", "qdd_fd", "kinetic_energy", "potential_energy", "fk", "J_world", "J_local",
//! "J_world_aligned", "dtau_dq", "dtau_dqd", "dqdd_dq", "dqdd_dqd", "Minv", "com", "J_com", "Ag",
//! "hg"}]}` (and, only when "quantities" lists them, "dg_dq", "v_*", "a_*", "a_classical_*",
//! "Jdot_*" of every frame asked for, `*` a convention, "Y", "d2tau_dq2", "d2tau_dqd2",
//! "d2tau_dqdqd", "dM_dq"), all in model order (matrices row-major; `dqdd_*` and `Minv` at the state's
//! `tau`; derivatives with respect to q in the tangent space). Gravity: `--gravity` beats the file's, which beats
//! the default.

use crate::error::CliError;
use crate::load::{ModelArgs, parse_gravity};
use clap::Args;
use serde::Deserialize;
use serde_json::{Value, json};

use crate::eval_lanes::LaneResults;
use urdyn::{Data, JacobianConvention, Model};

/// Evaluate many states from a JSON file.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  urdyn eval robots/planar_2r.urdf --input states.json --output out.json\n  echo '{\"states\":[{\"q\":[0.1,0.2]}]}' | urdyn eval robots/planar_2r.urdf --input -\n\nInput:  {\"joint_names\": [...]?, \"gravity\": [gx,gy,gz]?, \"frames\": [...]?, \"quantities\": [...]?,\n         \"states\": [{\"q\": [...], \"qd\": [...]?, \"qdd\": [...]?, \"tau\": [...]?}]}\nQuantities: M C g h tau qdd_fd kinetic_energy potential_energy fk J_world J_local J_world_aligned\n            dtau_dq dtau_dqd dqdd_dq dqdd_dqd Minv com J_com Ag hg (default: all)\n  dtau_*, dqdd_*: derivatives of tau = ID(q, qd, qdd) and qdd = FD(q, qd, tau), d/dq in the tangent\n  space (q (+) dq, floating-base dq in the base frame); Minv = inverse mass matrix; com, J_com: centre\n  of mass of the moving bodies and its Jacobian (world); Ag, hg: centroidal momentum matrix and\n  momentum [linear; angular about the COM], world axes. Undefined ones are null with <key>_error.\nOnly when listed: dg_dq; v_<conv> a_<conv> a_classical_<conv> Jdot_<conv> (conv world, local,\n  world_aligned); Y (torque regressor, nv x 10(nb-1): tau = Y pi, pi per moving body\n  [m, m c, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] about its frame origin); d2tau_dq2 d2tau_dqd2 d2tau_dqdqd\n  dM_dq (nv x nv x nv, [i][j][k] = d2tau_i/dq_j dq_k, .../dqd_j dqd_k, .../dq_j dqd_k, dM_ij/dq_k;\n  nv <= 128).\n\nConstraints: the input's \"contacts\": [{\"frame\", \"type\": \"3d\"|\"6d\", \"reference\"?: \"local\"|\"world\"|\"local_world_aligned\",\n  \"frame2\"?, \"placement\"?, \"placement2\"?, \"anchor\"?, \"kp\"?, \"kd\"?, \"name\"?}] or --constraints FILE\n  ({\"constraints\": [...], \"proximal\"?: {\"mu\", \"max_iter\" (1 to 10000), \"tolerance\"}}; docs/constraints.md). Then by default\n  qdd_c, lambda (constrained forward dynamics at tau; lambda stacked in the order of the constraints,\n  each in its reference); on request J_c gamma, qd_after impulse (at qd, input \"restitution\" in [0, 1]),\n  dqdd_c_dq dqdd_c_dqd dqdd_c_dtau dlambda_dq dlambda_dqd dlambda_dtau, contact_id_tau contact_id_lambda\n  (input \"compliant\": {\"dt\", \"friction\", \"compliance\", \"ncp\"?}). Every state is solved before anything is\n  written: a redundant set (without proximal mu > 0) or unconverged iterations exit 2. Limits: at most\n  1024 constraints and 1024 stacked rows (3 per 3d, 6 per 6d), a constraints file of at most 16 MiB."
)]
pub struct EvalArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// The states file (`-` = standard input, at most 1 GiB: it is spooled to an unnamed
    /// temporary file; a named file has no size limit).
    #[arg(long, short)]
    pub input: String,
    /// Where to write the result (`-` = standard output, the default).
    #[arg(long, short, default_value = "-")]
    pub output: String,
    /// Worker threads for the states [default: URDYN_THREADS, else all cores].
    #[arg(long)]
    pub threads: Option<usize>,
    /// Constraints file (contacts and loop closures, JSON; see below); an alternative to
    /// the input's "contacts".
    #[arg(long)]
    pub constraints: Option<std::path::PathBuf>,
}

/// Everything of the input but the states (read by a first streaming pass).
#[derive(Default)]
struct Header {
    joint_names: Option<Vec<String>>,
    contacts: Option<Vec<crate::constraints::ConstraintIn>>,
    proximal: Option<crate::constraints::ProximalIn>,
    restitution: Option<f64>,
    compliant: Option<CompliantIn>,
    gravity: Option<Vec<f64>>,
    frames: Option<Vec<String>>,
    quantities: Option<Vec<String>>,
    has_states: bool,
}

/// The compliant contact model of `contact_id_*`: time step, friction and compliance (one
/// number for every contact or one per contact), Coulomb (`ncp`, default) or convex.
#[derive(Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct CompliantIn {
    dt: f64,
    friction: OneOrMany,
    compliance: OneOrMany,
    #[serde(default)]
    ncp: Option<bool>,
}

#[derive(Deserialize, Clone, Debug)]
#[serde(untagged)]
enum OneOrMany {
    One(f64),
    Many(Vec<f64>),
}

impl OneOrMany {
    fn expand(&self, n: usize, what: &str) -> Result<Vec<f64>, CliError> {
        match self {
            OneOrMany::One(x) => Ok(vec![*x; n]),
            OneOrMany::Many(v) if v.len() == n => Ok(v.clone()),
            OneOrMany::Many(v) => Err(CliError::new(format!(
                "compliant.{what} has {} values for {n} contacts",
                v.len()
            ))),
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StateIn {
    q: Vec<f64>,
    qd: Option<Vec<f64>>,
    qdd: Option<Vec<f64>>,
    tau: Option<Vec<f64>>,
}

/// The quantities eval computes when "quantities" is not given.
const DEFAULT_QUANTITIES: [&str; 21] = [
    "M",
    "C",
    "g",
    "h",
    "tau",
    "qdd_fd",
    "kinetic_energy",
    "potential_energy",
    "fk",
    "J_world",
    "J_local",
    "J_world_aligned",
    "dtau_dq",
    "dtau_dqd",
    "dqdd_dq",
    "dqdd_dqd",
    "Minv",
    "com",
    "J_com",
    "Ag",
    "hg",
];
/// The quantities computed only when "quantities" lists them: the gravity derivative, the
/// torque regressor, the second-order derivatives and the motion of every frame asked for.
const OPT_IN: [&str; 32] = [
    "dg_dq",
    "Y",
    "d2tau_dq2",
    "d2tau_dqd2",
    "d2tau_dqdqd",
    "dM_dq",
    "v_world",
    "v_local",
    "v_world_aligned",
    "a_world",
    "a_local",
    "a_world_aligned",
    "a_classical_world",
    "a_classical_local",
    "a_classical_world_aligned",
    "Jdot_world",
    "Jdot_local",
    "Jdot_world_aligned",
    "qdd_c",
    "lambda",
    "J_c",
    "gamma",
    "qd_after",
    "impulse",
    "dqdd_c_dq",
    "dqdd_c_dqd",
    "dqdd_c_dtau",
    "dlambda_dq",
    "dlambda_dqd",
    "dlambda_dtau",
    "contact_id_tau",
    "contact_id_lambda",
];

/// Maps user order to model order: for each given joint, its (q range, v range) in the model.
struct Reorder {
    blocks: Vec<(usize, usize, usize, usize)>, // (idx_q, nq, idx_v, nv) in user order
}

impl Reorder {
    fn new(model: &Model, names: Option<&[String]>) -> Result<Self, CliError> {
        let all = model.coordinate_names();
        let names: Vec<&str> = match names {
            Some(n) => n.iter().map(String::as_str).collect(),
            None => all.clone(),
        };
        let mut seen = std::collections::HashSet::new();
        let mut blocks = Vec::new();
        for n in &names {
            let (_, j) = model.coordinate_joint(n).ok_or_else(|| {
                CliError::new(format!("joint_names: unknown joint '{n}'")).hint(format!(
                    "the joints with coordinates are: {}",
                    all.join(", ")
                ))
            })?;
            if !seen.insert(*n) {
                return Err(CliError::new(format!("joint_names: '{n}' appears twice")));
            }
            blocks.push((j.idx_q(), j.nq(), j.idx_v(), j.nv()));
        }
        if let Some(missing) = all.iter().find(|n| !seen.contains(*n)) {
            return Err(
                CliError::new(format!("joint_names: joint '{missing}' is missing"))
                    .hint("joint_names must list every joint with coordinates exactly once"),
            );
        }
        Ok(Self { blocks })
    }

    fn apply(
        &self,
        state: usize,
        field: &str,
        given: &[f64],
        configuration: bool,
        len: usize,
    ) -> Result<Vec<f64>, CliError> {
        if given.len() != len {
            return Err(CliError::new(format!(
                "state {state}: '{field}' has {} values, expected {len}",
                given.len()
            )));
        }
        if let Some((i, x)) = given.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(CliError::new(format!(
                "state {state}: '{field}'[{i}] is not finite ({x})"
            )));
        }
        let mut out = vec![0.0; len];
        let mut at = 0;
        for &(iq, nq, iv, nv) in &self.blocks {
            let (start, n) = if configuration { (iq, nq) } else { (iv, nv) };
            out[start..start + n].copy_from_slice(&given[at..at + n]);
            at += n;
        }
        Ok(out)
    }
}

/// A matrix written as its rows (`[[…], …]`) without building a JSON tree: entry `(r, c)`
/// from `.0`, `.1` rows, `.2` columns.
struct Rows<F>(F, usize, usize);

impl<F: Fn(usize, usize) -> f64> serde::Serialize for Rows<F> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        struct Row<'a, F>(&'a Rows<F>, usize);
        impl<F: Fn(usize, usize) -> f64> serde::Serialize for Row<'_, F> {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.collect_seq((0..self.0.2).map(|c| (self.0.0)(self.1, c)))
            }
        }
        s.collect_seq((0..self.1).map(|r| Row(self, r)))
    }
}

/// A JSON object written as text as its fields come, in order: a state's result takes the
/// memory of its text, not of a JSON tree (ten times more for a 2500-joint model's
/// Jacobians).
struct Obj(Vec<u8>);

impl Obj {
    fn new() -> Obj {
        Obj(vec![b'{'])
    }

    fn key(&mut self, key: &str) {
        if self.0.len() > 1 {
            self.0.push(b',');
        }
        // Writing to a Vec cannot fail; a string key always serialises.
        let _ = serde_json::to_writer(&mut self.0, key);
        self.0.push(b':');
    }

    fn insert(&mut self, key: &str, value: impl serde::Serialize) {
        self.key(key);
        let _ = serde_json::to_writer(&mut self.0, &value);
    }

    fn insert_obj(&mut self, key: &str, value: Obj) {
        self.key(key);
        self.0.extend_from_slice(&value.finish());
    }

    fn finish(mut self) -> Vec<u8> {
        self.0.push(b'}');
        self.0
    }
}

fn rows(m: &nalgebra::DMatrix<f64>) -> impl serde::Serialize + '_ {
    Rows(move |r, c| m[(r, c)], m.nrows(), m.ncols())
}

/// A row-major `(len / ncols) × ncols` matrix as its rows.
fn row_major(m: &[f64], ncols: usize) -> impl serde::Serialize + '_ {
    Rows(move |r, c| m[r * ncols + c], m.len() / ncols.max(1), ncols)
}

fn rows6(m: &nalgebra::Matrix6xX<f64>) -> impl serde::Serialize + '_ {
    Rows(move |r, c| m[(r, c)], 6, m.ncols())
}

fn rows3(m: &nalgebra::Matrix3xX<f64>) -> impl serde::Serialize + '_ {
    Rows(move |r, c| m[(r, c)], 3, m.ncols())
}

/// The JSON crate the output is written with (for the fuzz targets' checks).
pub use serde_json as json;

/// Most states evaluated together (in parallel) between writes: memory stays flat in the
/// number of states.
const CHUNK: usize = 4096;

/// Numbers a chunk of results holds at most (fewer states per chunk for large models), about
/// 100 MB of JSON text.
const CHUNK_NUMBERS: usize = 4 << 20;

/// How many numbers one state's result holds, from the quantities asked for.
fn numbers_per_state(model: &Model, want: &dyn Fn(&str) -> bool, frames: usize) -> usize {
    let (nq, nv) = (model.nq(), model.nv());
    let square = [
        "M", "C", "dtau_dq", "dtau_dqd", "dqdd_dq", "dqdd_dqd", "Minv", "dg_dq",
    ];
    let jacobians = [
        "J_world",
        "J_local",
        "J_world_aligned",
        "Jdot_world",
        "Jdot_local",
        "Jdot_world_aligned",
    ];
    // The inputs (q, and qd, qdd, tau_in of nv each), the vectors of nv (g, h, tau, qdd_fd),
    // J_com (3 nv), Ag (6 nv) and some slack (an over-estimate only shortens chunks), scalars.
    let mut n = nq + 3 * nv + 17 * nv + 16;
    n += square.iter().filter(|k| want(k)).count() * nv * nv;
    n += jacobians.iter().filter(|k| want(k)).count() * 6 * nv * frames;
    if want("Y") {
        n += nv * 10 * (model.nbodies() - 1);
    }
    n += SECOND_ORDER.iter().filter(|k| want(k)).count() * nv * nv * nv;
    if want("fk") {
        n += 12 * frames;
    }
    n += OPT_IN
        .iter()
        .filter(|k| k.starts_with("v_") || k.starts_with("a_"))
        .filter(|k| want(k))
        .count()
        * 6
        * frames;
    n
}

/// Longest standard input `--input -` takes, bytes (it is kept in an unnamed temporary file
/// to be read twice: once to validate every state, once to evaluate them). A file given by
/// name has no limit (it is streamed twice).
pub const MAX_STDIN_BYTES: u64 = 1 << 30;

/// The input to read (twice): the named file, or standard input spooled to an unnamed
/// temporary file (no name another user could plant a link at; gone when the process ends,
/// however it ends).
enum InputFile {
    Path(std::path::PathBuf),
    Spool(std::fs::File),
}

impl InputFile {
    /// A reader from the start of the input.
    fn reader(&self, label: &str) -> Result<Box<dyn std::io::Read>, CliError> {
        use std::io::Seek;
        let err = |e: std::io::Error| CliError::new(format!("cannot read {label}: {e}"));
        match self {
            InputFile::Path(p) => std::fs::File::open(p)
                .map(|f| Box::new(f) as Box<dyn std::io::Read>)
                .map_err(err),
            InputFile::Spool(f) => {
                let mut f = f.try_clone().map_err(err)?;
                f.rewind().map_err(err)?;
                Ok(Box::new(f))
            }
        }
    }
}

fn input_file(path: &str) -> Result<InputFile, CliError> {
    if path == "-" {
        use std::io::Read;
        let mut f = tempfile::tempfile().map_err(|e| {
            CliError::new(format!(
                "cannot create a temporary file for standard input: {e}"
            ))
        })?;
        let copied = std::io::copy(
            &mut std::io::stdin().lock().take(MAX_STDIN_BYTES + 1),
            &mut f,
        )
        .map_err(|e| CliError::new(format!("cannot read standard input: {e}")))?;
        if copied > MAX_STDIN_BYTES {
            return Err(CliError::new(format!(
                "standard input is longer than the limit of {} MiB for --input -",
                MAX_STDIN_BYTES >> 20
            ))
            .hint("write the states to a file and pass --input FILE (no size limit)"));
        }
        return Ok(InputFile::Spool(f));
    }
    let meta =
        std::fs::metadata(path).map_err(|e| CliError::new(format!("cannot read {path}: {e}")))?;
    if !meta.is_file() {
        return Err(CliError::new(format!(
            "cannot read {path}: not a regular file (devices, fifos and directories are not read; use --input - for a pipe)"
        )));
    }
    Ok(InputFile::Path(path.into()))
}

/// One streaming pass over the input: the header fields into `header`, every state to
/// `on_state` (in order), without holding the states.
fn stream_pass(
    source: &dyn Fn() -> Result<Box<dyn std::io::Read>, CliError>,
    label: &str,
    header: &mut Header,
    on_state: &mut dyn FnMut(usize, StateIn) -> Result<(), CliError>,
) -> Result<(), CliError> {
    use serde::de::{DeserializeSeed, Error as _, MapAccess, SeqAccess, Visitor};
    use std::cell::RefCell;
    let failure: RefCell<Option<CliError>> = RefCell::new(None);
    struct Top<'a> {
        header: &'a mut Header,
        on_state: &'a mut dyn FnMut(usize, StateIn) -> Result<(), CliError>,
        failure: &'a RefCell<Option<CliError>>,
    }
    struct States<'a> {
        on_state: &'a mut dyn FnMut(usize, StateIn) -> Result<(), CliError>,
        failure: &'a RefCell<Option<CliError>>,
    }
    impl<'de> DeserializeSeed<'de> for States<'_> {
        type Value = ();
        fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
            d.deserialize_seq(self)
        }
    }
    impl<'de> Visitor<'de> for States<'_> {
        type Value = ();
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("an array of states")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
            let mut i = 0;
            while let Some(state) = seq
                .next_element::<StateIn>()
                .map_err(|e| A::Error::custom(format!("state {i}: {e}")))?
            {
                if let Err(e) = (self.on_state)(i, state) {
                    *self.failure.borrow_mut() = Some(e);
                    return Err(A::Error::custom("stopped"));
                }
                i += 1;
            }
            Ok(())
        }
    }
    impl<'de> DeserializeSeed<'de> for Top<'_> {
        type Value = ();
        fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
            d.deserialize_map(self)
        }
    }
    impl<'de> Visitor<'de> for Top<'_> {
        type Value = ();
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("an object with 'states'")
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
            let mut seen: Vec<String> = Vec::new();
            while let Some(key) = map.next_key::<String>()? {
                if seen.contains(&key) {
                    return Err(A::Error::custom(format!("duplicate field `{key}`")));
                }
                match key.as_str() {
                    "joint_names" => self.header.joint_names = map.next_value()?,
                    "contacts" => self.header.contacts = map.next_value()?,
                    "proximal" => self.header.proximal = map.next_value()?,
                    "restitution" => self.header.restitution = map.next_value()?,
                    "compliant" => self.header.compliant = map.next_value()?,
                    "gravity" => self.header.gravity = map.next_value()?,
                    "frames" => self.header.frames = map.next_value()?,
                    "quantities" => self.header.quantities = map.next_value()?,
                    "states" => {
                        self.header.has_states = true;
                        map.next_value_seed(States {
                            on_state: &mut *self.on_state,
                            failure: self.failure,
                        })?
                    }
                    other => {
                        return Err(A::Error::custom(format!(
                            "unknown field `{other}`, expected one of `joint_names`, `gravity`, `frames`, `quantities`, `contacts`, `proximal`, `restitution`, `compliant`, `states`"
                        )));
                    }
                }
                seen.push(key);
            }
            Ok(())
        }
    }
    let mut de = serde_json::Deserializer::from_reader(std::io::BufReader::with_capacity(
        1 << 16,
        source()?,
    ));
    let res = Top {
        header,
        on_state,
        failure: &failure,
    }
    .deserialize(&mut de)
    .and_then(|_| de.end());
    if let Some(e) = failure.into_inner() {
        return Err(e);
    }
    res.map_err(|e| {
        CliError::new(format!("{label}: invalid input JSON: {e}"))
            .hint("see `urdyn eval --help` for the input format")
    })?;
    if !header.has_states {
        return Err(CliError::new(format!(
            "{label}: invalid input JSON: missing field `states`"
        ))
        .hint("see `urdyn eval --help` for the input format"));
    }
    Ok(())
}

/// An input error of state `index`, as the error naming that state.
fn at_state(index: usize) -> impl Fn(urdyn::InputError) -> CliError + Copy {
    move |e| CliError::new(format!("state {index}: {e}"))
}

/// The first non-finite number of a result, as an error naming the state and quantity.
fn finite(index: usize, key: &str, values: &[f64]) -> Result<(), CliError> {
    crate::dynamics::ensure_finite(&format!("state {index}: '{key}'"), values)
}

/// Evaluates one state into its JSON object.
fn eval_state(
    model: &Model,
    work: &mut Work,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    tau_in: &[f64],
    want: &dyn Fn(&str) -> bool,
    frames: &[usize],
    constraints: Option<&Constraints>,
    (lanes, k): (&LaneResults, usize),
    index: usize,
) -> Result<Vec<u8>, CliError> {
    let ctx = at_state(index);
    let data = &mut work.data;
    let nv = model.nv();
    let mut o = Obj::new();
    o.insert("q", json!(q));
    o.insert("qd", json!(qd));
    o.insert("qdd", json!(qdd));
    o.insert("tau_in", json!(tau_in));
    if let Some(m) = lanes.get("M", k) {
        finite(index, "M", m)?;
        o.insert("M", row_major(m, nv));
    } else if want("M") {
        let m = urdyn::mass_matrix(model, data, q).map_err(ctx)?;
        finite(index, "M", m.as_slice())?;
        o.insert("M", rows(m));
    }
    if want("C") {
        let c = urdyn::coriolis_matrix(model, data, q, qd).map_err(ctx)?;
        finite(index, "C", c.as_slice())?;
        o.insert("C", rows(c));
    }
    if let Some(g) = lanes.get("g", k) {
        finite(index, "g", g)?;
        o.insert("g", json!(g));
    } else if want("g") {
        let g = urdyn::gravity_torques(model, data, q).map_err(ctx)?;
        finite(index, "g", g.as_slice())?;
        o.insert("g", json!(g.as_slice()));
    }
    if let Some(h) = lanes.get("h", k) {
        finite(index, "h", h)?;
        o.insert("h", json!(h));
    } else if want("h") {
        let h = urdyn::nonlinear_effects(model, data, q, qd).map_err(ctx)?;
        finite(index, "h", h.as_slice())?;
        o.insert("h", json!(h.as_slice()));
    }
    if let Some(t) = lanes.get("tau", k) {
        finite(index, "tau", t)?;
        o.insert("tau", json!(t));
    } else if want("tau") {
        let t = urdyn::rnea(model, data, q, qd, qdd).map_err(ctx)?;
        finite(index, "tau", t.as_slice())?;
        o.insert("tau", json!(t.as_slice()));
    }
    if let Some(a) = lanes.get("qdd_fd", k) {
        finite(index, "qdd_fd", a)?;
        o.insert("qdd_fd", json!(a));
    } else if want("qdd_fd") {
        match urdyn::forward_dynamics(model, data, q, qd, tau_in) {
            Ok(a) => {
                finite(index, "qdd_fd", a.as_slice())?;
                o.insert("qdd_fd", json!(a.as_slice()));
            }
            Err(urdyn::DynamicsError::Input(e)) => return Err(ctx(e)),
            Err(e) => {
                o.insert("qdd_fd", Value::Null);
                o.insert("qdd_fd_error", json!(e.to_string()));
            }
        }
    }
    if want("kinetic_energy") {
        let t = urdyn::kinetic_energy(model, data, q, qd).map_err(ctx)?;
        finite(index, "kinetic_energy", &[t])?;
        o.insert("kinetic_energy", json!(t));
    }
    if want("potential_energy") {
        let v = urdyn::potential_energy(model, data, q).map_err(ctx)?;
        finite(index, "potential_energy", &[v])?;
        o.insert("potential_energy", json!(v));
    }
    let any_jac = want("J_world") || want("J_local") || want("J_world_aligned");
    if want("fk") || any_jac {
        urdyn::compute_joint_jacobians(model, data, q).map_err(ctx)?;
    }
    if want("fk") {
        let mut fk = Obj::new();
        for &f in frames {
            let x = &data.world_x_frame()[f];
            finite(index, "fk", x.translation.as_slice())?;
            finite(index, "fk", x.rotation.as_slice())?;
            let r: Vec<Vec<f64>> = (0..3)
                .map(|i| (0..3).map(|j| x.rotation[(i, j)]).collect())
                .collect();
            fk.insert(
                &model.frames()[f].name,
                json!({"p": [x.translation.x, x.translation.y, x.translation.z], "R": r}),
            );
        }
        o.insert_obj("fk", fk);
    }
    for (key, conv) in [
        ("J_world", JacobianConvention::World),
        ("J_local", JacobianConvention::Local),
        ("J_world_aligned", JacobianConvention::WorldAligned),
    ] {
        if want(key) {
            let mut m = Obj::new();
            for &f in frames {
                let j = urdyn::frame_jacobian_from_joint_jacobians(model, data, f, conv)
                    .map_err(ctx)?;
                finite(index, key, j.as_slice())?;
                m.insert(&model.frames()[f].name, rows6(j));
            }
            o.insert_obj(key, m);
        }
    }
    derivative_quantities(
        model,
        data,
        (q, qd, qdd, tau_in),
        want,
        (lanes, k),
        index,
        &mut o,
    )?;
    frame_motion_quantities(model, data, (q, qd, qdd), frames, want, index, &mut o)?;
    parameter_and_second_order_quantities(model, work, q, qd, qdd, want, index, &mut o)?;
    if let Some(c) = constraints {
        constraint_quantities(model, work, c, q, qd, qdd, tau_in, want, index, &mut o)?;
    }
    Ok(o.finish())
}

/// The opt-in frame-motion quantities of one state, per frame asked for: spatial velocity and
/// acceleration (gravity-free, at the state's qdd) in the three conventions, the classical
/// acceleration of the frame origin (local, world-aligned) and J̇; and ∂g/∂q.
fn frame_motion_quantities(
    model: &Model,
    data: &mut Data,
    (q, qd, qdd): (&[f64], &[f64], &[f64]),
    frames: &[usize],
    want: &dyn Fn(&str) -> bool,
    index: usize,
    o: &mut Obj,
) -> Result<(), CliError> {
    let ctx = at_state(index);
    if want("dg_dq") {
        let dg = urdyn::gravity_derivatives(model, data, q).map_err(ctx)?;
        finite(index, "dg_dq", dg.as_slice())?;
        o.insert("dg_dq", rows(dg));
    }
    let conventions = [
        ("world", JacobianConvention::World),
        ("local", JacobianConvention::Local),
        ("world_aligned", JacobianConvention::WorldAligned),
    ];
    for (name, conv) in conventions {
        for kind in ["v", "a", "a_classical", "Jdot"] {
            let key = format!("{kind}_{name}");
            if !want(&key) {
                continue;
            }
            let mut m = Obj::new();
            for &f in frames {
                let link = &model.frames()[f].name;
                if kind == "Jdot" {
                    let j = urdyn::frame_jacobian_time_variation(model, data, q, qd, f, conv)
                        .map_err(ctx)?;
                    finite(index, &key, j.as_slice())?;
                    m.insert(link, rows6(j));
                    continue;
                }
                let motion = match kind {
                    "v" => urdyn::frame_velocity(model, data, q, qd, f, conv),
                    "a" => urdyn::frame_acceleration(model, data, q, qd, qdd, f, conv),
                    _ => urdyn::frame_classical_acceleration(model, data, q, qd, qdd, f, conv),
                }
                .map_err(ctx)?
                .to_vector();
                finite(index, &key, motion.as_slice())?;
                m.insert(link, motion.as_slice());
            }
            o.insert_obj(&key, m);
        }
    }
    Ok(())
}

/// The derivative, inverse-inertia and centroidal quantities of one state. Quantities that
/// are undefined at a state (a singular M for `dqdd_*` and `Minv`, massless moving bodies for
/// `com`, `J_com`, `Ag`, `hg`) are `null` with a `<key>_error` message, as `qdd_fd`.
#[allow(clippy::too_many_arguments)]
/// The second-order quantities (nv × nv × nv each, from one `RneaSecondOrder`).
const SECOND_ORDER: [&str; 4] = ["d2tau_dq2", "d2tau_dqd2", "d2tau_dqdqd", "dM_dq"];

/// What each worker thread evaluates with: a `Data`, and the second-order workspace when one
/// of those quantities is asked for.
struct Work {
    data: Data,
    second: Option<urdyn::RneaSecondOrder>,
    constrained: Option<urdyn::ConstrainedDynamics>,
    constrained_derivatives: Option<urdyn::ConstrainedDynamicsDerivatives>,
    contact_id: Option<urdyn::ContactInverseDynamics>,
}

impl Work {
    /// `data` and `second` as given; the constrained workspaces for what `want` asks of
    /// `constraints` (the contact inverse dynamics only with a compliant model, checked when
    /// `constraints` was made).
    fn new(
        model: &Model,
        data: Data,
        second: Option<urdyn::RneaSecondOrder>,
        constraints: Option<&Constraints>,
        want: &dyn Fn(&str) -> bool,
    ) -> Work {
        Work {
            data,
            second,
            constrained: constraints.map(|c| urdyn::ConstrainedDynamics::new(model, &c.set)),
            constrained_derivatives: constraints
                .filter(|_| CONSTRAINED_DERIVATIVES.iter().any(|k| want(k)))
                .map(|c| urdyn::ConstrainedDynamicsDerivatives::new(model, &c.set)),
            contact_id: constraints
                .filter(|c| c.compliant.is_some())
                .and_then(|c| urdyn::ContactInverseDynamics::new(model, &c.set).ok()),
        }
    }
}

/// The constraints of a run: the set, the proximal settings, the restitution of `impulse`.
struct Constraints {
    set: urdyn::ConstraintSet,
    settings: urdyn::ProximalSettings,
    restitution: f64,
    /// The compliant contacts, time step and model of `contact_id_*`.
    compliant: Option<(Vec<urdyn::CompliantContact>, f64, bool)>,
}

/// The constrained quantities: derivatives of constrained forward dynamics.
const CONSTRAINED_DERIVATIVES: [&str; 6] = [
    "dqdd_c_dq",
    "dqdd_c_dqd",
    "dqdd_c_dtau",
    "dlambda_dq",
    "dlambda_dqd",
    "dlambda_dtau",
];
/// Every quantity that needs constraints.
const CONSTRAINED: [&str; 14] = [
    "contact_id_tau",
    "contact_id_lambda",
    "qdd_c",
    "lambda",
    "J_c",
    "gamma",
    "qd_after",
    "impulse",
    "dqdd_c_dq",
    "dqdd_c_dqd",
    "dqdd_c_dtau",
    "dlambda_dq",
    "dlambda_dqd",
    "dlambda_dtau",
];

/// The constrained quantities of one state: `qdd_c`, `lambda` (at the state's tau), `J_c`,
/// `gamma`, the impulse response `qd_after`, `impulse` (at the state's qd), the derivatives.
#[allow(clippy::too_many_arguments)]
fn constraint_quantities(
    model: &Model,
    work: &mut Work,
    c: &Constraints,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    tau_in: &[f64],
    want: &dyn Fn(&str) -> bool,
    index: usize,
    o: &mut Obj,
) -> Result<(), CliError> {
    let err = |e: urdyn::ConstraintError| CliError::new(format!("state {index}: {e}"));
    if (want("contact_id_tau") || want("contact_id_lambda"))
        && let (Some(cid), Some((contacts, dt, ncp))) = (work.contact_id.as_mut(), &c.compliant)
    {
        cid.compute(
            model,
            &mut work.data,
            &c.set,
            contacts,
            q,
            qd,
            qdd,
            *dt,
            None,
            &c.settings,
            *ncp,
        )
        .map_err(err)?;
        for (key, v) in [
            ("contact_id_tau", cid.tau()),
            ("contact_id_lambda", cid.lambda()),
        ] {
            if want(key) {
                finite(index, key, v.as_slice())?;
                o.insert(key, json!(v.as_slice()));
            }
        }
    }
    let Some(cd) = work.constrained.as_mut() else {
        return Ok(());
    };
    let data = &mut work.data;
    if want("qd_after") || want("impulse") {
        let v = cd
            .impulse(model, data, &c.set, q, qd, c.restitution, &c.settings)
            .map_err(err)?;
        if want("qd_after") {
            finite(index, "qd_after", v.as_slice())?;
            o.insert("qd_after", json!(v.as_slice()));
        }
        if want("impulse") {
            finite(index, "impulse", cd.lambda().as_slice())?;
            o.insert("impulse", json!(cd.lambda().as_slice()));
        }
    }
    let derivatives = CONSTRAINED_DERIVATIVES.iter().any(|k| want(k));
    if want("qdd_c") || want("lambda") || want("J_c") || want("gamma") || derivatives {
        cd.forward(model, data, &c.set, q, qd, tau_in, &c.settings)
            .map_err(err)?;
        for (key, v) in [("qdd_c", cd.qdd()), ("lambda", cd.lambda())] {
            if want(key) {
                finite(index, key, v.as_slice())?;
                o.insert(key, json!(v.as_slice()));
            }
        }
        if want("J_c") {
            let j = cd.kinematics().jacobian();
            finite(index, "J_c", j.as_slice())?;
            o.insert("J_c", rows(j));
        }
        if want("gamma") {
            let g = cd.kinematics().drift();
            finite(index, "gamma", g.as_slice())?;
            o.insert("gamma", json!(g.as_slice()));
        }
    }
    if derivatives && let Some(d) = work.constrained_derivatives.as_mut() {
        d.compute(model, cd, &c.set, q, qd).map_err(err)?;
        for (key, m) in [
            ("dqdd_c_dq", d.dqdd_dq()),
            ("dqdd_c_dqd", d.dqdd_dqd()),
            ("dqdd_c_dtau", d.dqdd_dtau()),
            ("dlambda_dq", d.dlambda_dq()),
            ("dlambda_dqd", d.dlambda_dqd()),
            ("dlambda_dtau", d.dlambda_dtau()),
        ] {
            if want(key) {
                finite(index, key, m.as_slice())?;
                o.insert(key, rows(m));
            }
        }
    }
    Ok(())
}

/// A tensor `t[(i nv + j) nv + k]` as nested rows `[[[…]]]` (index i outermost).
fn tensor(t: &[f64], nv: usize) -> impl serde::Serialize + '_ {
    struct Plane<'a>(&'a [f64], usize);
    impl serde::Serialize for Plane<'_> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let n = self.1;
            s.collect_seq((0..n).map(|j| &self.0[j * n..(j + 1) * n]))
        }
    }
    struct Cube<'a>(&'a [f64], usize);
    impl serde::Serialize for Cube<'_> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let n = self.1;
            s.collect_seq((0..n).map(|i| Plane(&self.0[i * n * n..(i + 1) * n * n], n)))
        }
    }
    Cube(t, nv)
}

/// The regressor and the second-order derivatives of one state.
#[allow(clippy::too_many_arguments)]
fn parameter_and_second_order_quantities(
    model: &Model,
    work: &mut Work,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    want: &dyn Fn(&str) -> bool,
    index: usize,
    o: &mut Obj,
) -> Result<(), CliError> {
    let ctx = at_state(index);
    if want("Y") {
        let y = urdyn::joint_torque_regressor(model, &mut work.data, q, qd, qdd).map_err(ctx)?;
        finite(index, "Y", y.as_slice())?;
        o.insert("Y", rows(y));
    }
    if let Some(second) = work.second.as_mut() {
        second
            .compute(model, q, qd, qdd)
            .map_err(|e| CliError::new(format!("state {index}: {e}")))?;
        let nv = model.nv();
        for (key, t) in [
            ("d2tau_dq2", second.d2tau_dq2()),
            ("d2tau_dqd2", second.d2tau_dqd2()),
            ("d2tau_dqdqd", second.d2tau_dqdqd()),
            ("dM_dq", second.dm_dq()),
        ] {
            if want(key) {
                finite(index, key, t)?;
                o.insert(key, tensor(t, nv));
            }
        }
    }
    Ok(())
}

fn derivative_quantities(
    model: &Model,
    data: &mut Data,
    (q, qd, qdd, tau_in): (&[f64], &[f64], &[f64], &[f64]),
    want: &dyn Fn(&str) -> bool,
    (lanes, k): (&LaneResults, usize),
    index: usize,
    o: &mut Obj,
) -> Result<(), CliError> {
    let ctx = at_state(index);
    let nv = model.nv();
    // What the lane engine computed for the chunk, in the scalar path's key order.
    let from_lanes = |o: &mut Obj, keys: &[&str]| -> Result<bool, CliError> {
        let values: Vec<Option<&[f64]>> = keys.iter().map(|key| lanes.get(key, k)).collect();
        let asked = keys.iter().filter(|key| want(key)).count();
        if asked == 0 || values.iter().flatten().count() != asked {
            return Ok(false);
        }
        for (key, m) in keys.iter().zip(values) {
            if let Some(m) = m {
                finite(index, key, m)?;
                o.insert(key, row_major(m, nv));
            }
        }
        Ok(true)
    };
    let undefined = |o: &mut Obj, keys: &[&str], e: &dyn std::fmt::Display| {
        for k in keys {
            if want(k) {
                o.insert(k, Value::Null);
                o.insert(&format!("{k}_error"), e.to_string());
            }
        }
    };
    if !from_lanes(o, &["dtau_dq", "dtau_dqd"])? && (want("dtau_dq") || want("dtau_dqd")) {
        let (dq, dv) = urdyn::rnea_derivatives(model, data, q, qd, qdd).map_err(ctx)?;
        for (key, m) in [("dtau_dq", dq), ("dtau_dqd", dv)] {
            if want(key) {
                finite(index, key, m.as_slice())?;
                o.insert(key, rows(m));
            }
        }
    }
    if !from_lanes(o, &["dqdd_dq", "dqdd_dqd", "Minv"])?
        && (want("dqdd_dq") || want("dqdd_dqd") || want("Minv"))
    {
        match urdyn::aba_derivatives(model, data, q, qd, tau_in) {
            Ok((dq, dv, minv)) => {
                for (key, m) in [("dqdd_dq", dq), ("dqdd_dqd", dv), ("Minv", minv)] {
                    if want(key) {
                        finite(index, key, m.as_slice())?;
                        o.insert(key, rows(m));
                    }
                }
            }
            Err(urdyn::DynamicsError::Input(urdyn::InputError::Data(e))) => {
                undefined(o, &["dqdd_dq", "dqdd_dqd", "Minv"], &e)
            }
            Err(urdyn::DynamicsError::Input(e)) => return Err(ctx(e)),
            Err(e) => undefined(o, &["dqdd_dq", "dqdd_dqd", "Minv"], &e),
        }
    }
    if want("com") || want("J_com") {
        match urdyn::jacobian_center_of_mass(model, data, q) {
            Ok(j) => {
                if want("J_com") {
                    finite(index, "J_com", j.as_slice())?;
                    o.insert("J_com", rows3(j));
                }
                if want("com") {
                    let c = data.com();
                    finite(index, "com", c.as_slice())?;
                    o.insert("com", json!([c.x, c.y, c.z]));
                }
            }
            Err(urdyn::InputError::Massless) => {
                undefined(o, &["com", "J_com"], &urdyn::InputError::Massless)
            }
            Err(e) => return Err(ctx(e)),
        }
    }
    if want("Ag") || want("hg") {
        match urdyn::ccrba(model, data, q, qd) {
            Ok((ag, hg)) => {
                if want("Ag") {
                    finite(index, "Ag", ag.as_slice())?;
                    o.insert("Ag", rows6(ag));
                }
                if want("hg") {
                    finite(index, "hg", hg.as_slice())?;
                    o.insert("hg", json!(hg.as_slice()));
                }
            }
            Err(urdyn::InputError::Massless) => {
                undefined(o, &["Ag", "hg"], &urdyn::InputError::Massless)
            }
            Err(e) => return Err(ctx(e)),
        }
    }
    Ok(())
}

pub fn run(args: &EvalArgs) -> Result<(), CliError> {
    if let Some(n) = args.threads
        && !(1..=MAX_THREADS).contains(&n)
    {
        return Err(CliError::new(format!(
            "--threads {n}: must be between 1 and {MAX_THREADS}"
        )));
    }
    let input = input_file(&args.input)?;
    let label = if args.input == "-" {
        "standard input".to_string()
    } else {
        args.input.clone()
    };
    // The output is checked (not an input, its directory exists) before any work.
    let urdf = args.model.urdf.clone();
    let mut inputs: Vec<(&str, &std::path::Path)> = vec![("the URDF", urdf.as_path())];
    if args.input != "-" {
        inputs.push(("--input", std::path::Path::new(&args.input)));
    }
    crate::output::check_not_input("--output", &args.output, &inputs)?;
    let label2 = label.clone();
    let source = move || input.reader(&label2);
    let gravity = args
        .model
        .gravity
        .as_deref()
        .map(parse_gravity)
        .transpose()?;
    let pool = match crate::batch::threads(args.threads)? {
        Some(n) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| CliError::new(format!("--threads: {e}")))?,
        ),
        None => None,
    };
    // The output is opened at the first write, after every state was validated.
    let mut out: Option<crate::output::Output> = None;
    let started = std::time::Instant::now();
    let done = evaluate(
        &|| Ok(args.model.load_dynamics()?.model),
        gravity,
        args.constraints.as_deref(),
        &source,
        &label,
        pool.as_ref(),
        &mut |bytes| {
            if out.is_none() {
                out = Some(crate::output::Output::open(
                    "--output",
                    &args.output,
                    &inputs,
                )?);
            }
            out.as_mut().map_or(Ok(()), |o| o.put(bytes))
        },
    )?;
    if let Some(o) = out {
        o.commit()?;
    }
    let secs = started.elapsed().as_secs_f64();
    if args.output != "-" {
        let count = done.states;
        let lanes = match done.lanes {
            Some(level) => format!(
                "; {} in {} lanes of {}",
                LaneResults::ran(&done.want),
                level.name(),
                level.lanes()
            ),
            None => String::new(),
        };
        errln!(
            "evaluated {count} state{} in {secs:.3} s ({:.0} states/s{lanes}); wrote {}",
            if count == 1 { "" } else { "s" },
            count as f64 / secs.max(1e-9),
            args.output
        );
    }
    Ok(())
}

/// The eval pipeline on any source: a header pass, then (with the model from `load`, its
/// gravity from the input unless `gravity` is given) a validation pass over every state, then
/// the evaluation in chunks of [`CHUNK`] states written through `put` as they finish. Returns
/// the number of states and the lane engine's instruction set, when it ran. `put` is first
/// called only after every state was validated.
pub fn evaluate(
    load: &dyn Fn() -> Result<Model, CliError>,
    gravity: Option<[f64; 3]>,
    constraints_file: Option<&std::path::Path>,
    source: &dyn Fn() -> Result<Box<dyn std::io::Read>, CliError>,
    label: &str,
    pool: Option<&rayon::ThreadPool>,
    put: &mut dyn FnMut(&[u8]) -> Result<(), CliError>,
) -> Result<Evaluated, CliError> {
    // Pass 1: the header fields (wherever they are in the object).
    let mut header = Header::default();
    stream_pass(source, label, &mut header, &mut |_, _| Ok(()))?;
    let mut model = load()?;
    if let Some(g) = &header.gravity {
        if g.len() != 3 || g.iter().any(|x| !x.is_finite()) {
            return Err(CliError::new("input 'gravity' must be 3 finite numbers"));
        }
        model
            .set_gravity(nalgebra::Vector3::new(g[0], g[1], g[2]))
            .map_err(|e| CliError::new(format!("input 'gravity': {e}")))?;
    }
    if let Some(g) = gravity {
        model
            .set_gravity(g.into())
            .map_err(|e| CliError::new(format!("--gravity: {e}")))?;
    }
    if let Some(qs) = &header.quantities {
        let known = |q: &str| DEFAULT_QUANTITIES.contains(&q) || OPT_IN.contains(&q);
        if let Some(bad) = qs.iter().find(|q| !known(q)) {
            let all: Vec<&str> = DEFAULT_QUANTITIES.iter().chain(&OPT_IN).copied().collect();
            return Err(
                CliError::new(format!("quantities: unknown quantity '{bad}'"))
                    .hint(format!("known: {}", all.join(", "))),
            );
        }
        if let Some(dup) = qs.iter().enumerate().find(|(i, q)| qs[..*i].contains(q)) {
            return Err(CliError::new(format!(
                "quantities: '{}' is listed twice",
                dup.1
            )));
        }
    }
    // The constraints: the input's "contacts" or a --constraints file (one of them).
    let constraints = match (&header.contacts, constraints_file) {
        (Some(_), Some(f)) => {
            return Err(CliError::new(format!(
                "both the input's 'contacts' and --constraints {} are given",
                f.display()
            ))
            .hint("declare the constraints in one of them"));
        }
        (Some(entries), None) => {
            let specs = crate::constraints::specs("contacts", entries)?;
            Some((
                crate::constraints::set("contacts", &model, &specs)?,
                header
                    .proximal
                    .clone()
                    .unwrap_or_default()
                    .settings("proximal")?,
            ))
        }
        (None, Some(f)) => {
            let (specs, mut settings) = crate::constraints::read_file(f)?;
            if let Some(p) = &header.proximal {
                settings = p.settings("proximal")?;
            }
            Some((
                crate::constraints::set(&f.display().to_string(), &model, &specs)?,
                settings,
            ))
        }
        (None, None) => {
            if header.proximal.is_some() {
                return Err(CliError::new("'proximal' is given without constraints")
                    .hint("add \"contacts\" to the input or pass --constraints FILE"));
            }
            None
        }
    };
    let restitution = header.restitution.unwrap_or(0.0);
    if !(restitution.is_finite() && (0.0..=1.0).contains(&restitution)) {
        return Err(CliError::new(format!(
            "restitution {restitution} is not in [0, 1]"
        )));
    }
    let wants_cid = header
        .quantities
        .iter()
        .flatten()
        .any(|k| k == "contact_id_tau" || k == "contact_id_lambda");
    let constraints = match constraints {
        None => None,
        Some((set, settings)) => {
            let compliant = match &header.compliant {
                None if wants_cid => {
                    return Err(CliError::new(
                        "quantities: contact_id_tau/contact_id_lambda need the input's \"compliant\": {\"dt\", \"friction\", \"compliance\"}",
                    ));
                }
                None => None,
                Some(ci) => {
                    let n = set.constraints().len();
                    let f = ci.friction.expand(n, "friction")?;
                    let r = ci.compliance.expand(n, "compliance")?;
                    let contacts: Vec<urdyn::CompliantContact> = f
                        .iter()
                        .zip(&r)
                        .map(|(&friction, &compliance)| urdyn::CompliantContact {
                            friction,
                            compliance,
                        })
                        .collect();
                    // Checked once here (types of constraints, numbers) rather than per state.
                    urdyn::ContactInverseDynamics::new(&model, &set)
                        .map_err(|e| CliError::new(format!("compliant: {e}")))?;
                    if !(ci.dt.is_finite() && ci.dt > 0.0) {
                        return Err(CliError::new(format!(
                            "compliant.dt = {} must be > 0",
                            ci.dt
                        )));
                    }
                    for (k, c) in contacts.iter().enumerate() {
                        if !(c.friction.is_finite()
                            && c.friction >= 0.0
                            && c.compliance.is_finite()
                            && c.compliance > 0.0)
                        {
                            return Err(CliError::new(format!(
                                "compliant: contact {k}: friction must be finite and >= 0, compliance finite and > 0"
                            )));
                        }
                    }
                    Some((contacts, ci.dt, ci.ncp.unwrap_or(true)))
                }
            };
            Some(Constraints {
                set,
                settings,
                restitution,
                compliant,
            })
        }
    };
    let has_constraints = constraints.is_some();
    if !has_constraints
        && let Some(k) = header
            .quantities
            .iter()
            .flatten()
            .find(|k| CONSTRAINED.contains(&k.as_str()))
    {
        return Err(
            CliError::new(format!("quantities: '{k}' needs constraints"))
                .hint("add \"contacts\" to the input or pass --constraints FILE"),
        );
    }
    let quantities = header.quantities.clone();
    let want = move |k: &str| match quantities.as_ref() {
        None => !OPT_IN.contains(&k) || (has_constraints && (k == "qdd_c" || k == "lambda")),
        Some(qs) => qs.iter().any(|q| q == k),
    };
    let frames: Vec<usize> = match &header.frames {
        Some(names) => {
            if let Some(dup) = names
                .iter()
                .enumerate()
                .find(|(i, n)| names[..*i].contains(n))
            {
                return Err(CliError::new(format!(
                    "frames: '{}' is listed twice",
                    dup.1
                )));
            }
            names
                .iter()
                .map(|n| {
                    model.link_frame_id(n).map_err(|_| {
                        CliError::new(format!("frames: unknown link '{n}'"))
                            .hint("`urdyn inspect` lists the links")
                    })
                })
                .collect::<Result<_, _>>()?
        }
        None => model.link_frames().map(|(i, _)| i).collect(),
    };
    if model.nv() > crate::load::MAX_DENSE_NV {
        crate::load::dense_data(&model)?;
    }
    let reorder = Reorder::new(&model, header.joint_names.as_deref())?;
    let prepare = |i: usize, s: StateIn| -> Result<[Vec<f64>; 4], CliError> {
        let q = reorder.apply(i, "q", &s.q, true, model.nq())?;
        let v = |name: &str, x: &Option<Vec<f64>>| -> Result<Vec<f64>, CliError> {
            match x {
                Some(x) => reorder.apply(i, name, x, false, model.nv()),
                None => Ok(vec![0.0; model.nv()]),
            }
        };
        model
            .check_configuration(&q)
            .map_err(|e| CliError::new(format!("state {i}: {e}")))?;
        Ok([q, v("qd", &s.qd)?, v("qdd", &s.qdd)?, v("tau", &s.tau)?])
    };
    // Pass 2: validate every state, so bad input fails before anything is written; with
    // constraints, their solve too (a redundant set or unconverged iterations depend on the
    // state).
    let mut count = 0usize;
    let mut check_work = constraints
        .as_ref()
        .map(|c| Work::new(&model, Data::dynamics(&model), None, Some(c), &want));
    stream_pass(source, label, &mut Header::default(), &mut |i, s| {
        let [q, qd, qdd, tau] = prepare(i, s)?;
        if let (Some(work), Some(c)) = (check_work.as_mut(), constraints.as_ref()) {
            constraint_quantities(
                &model,
                work,
                c,
                &q,
                &qd,
                &qdd,
                &tau,
                &want,
                i,
                &mut Obj::new(),
            )?;
        }
        count = i + 1;
        Ok(())
    })?;
    drop(check_work);
    // Pass 3: evaluate in chunks, writing each as it is done.
    // The same object (and key order) as a whole-document writer: the states go last.
    let head = json!({
        "robot": model.name(),
        "nq": model.nq(),
        "nv": model.nv(),
        "joint_names": model.coordinate_names(),
        "gravity": [model.gravity().x, model.gravity().y, model.gravity().z],
    });
    let head = serde_json::to_string(&head)
        .map_err(|e| CliError::new(format!("cannot serialise the result: {e}")))?;
    put(head[..head.len() - 1].as_bytes())?;
    put(b",\"states\":[")?;
    // States per chunk: as many as keep a chunk's results near CHUNK_NUMBERS numbers, so
    // memory stays flat in the number of states and bounded in nv and the frames asked for.
    let per_state = numbers_per_state(&model, &want, frames.len());
    let chunk_len = (CHUNK_NUMBERS / per_state.max(1)).clamp(1, CHUNK);
    // Only the derivatives and M⁻¹ need the derivative matrices (three quarters of Data::new).
    let derivatives = [
        "dtau_dq", "dtau_dqd", "dqdd_dq", "dqdd_dqd", "Minv", "dg_dq", "Y",
    ]
    .iter()
    .any(|k| want(k));
    let second_order = SECOND_ORDER.iter().any(|k| want(k));
    if second_order && model.nv() > urdyn::SECOND_ORDER_NV_LIMIT {
        return Err(CliError::new(format!(
            "quantities: {} need nv ≤ {} (nv³ numbers per tensor and state); this model has nv = {}",
            SECOND_ORDER.join(", "),
            urdyn::SECOND_ORDER_NV_LIMIT,
            model.nv()
        )));
    }
    // The lane engine, when a quantity it computes is asked for.
    let engine = LaneResults::wanted(&want).then(|| urdyn::batch::BatchEngine::new(&model));
    let mut chunk: Vec<[Vec<f64>; 4]> = Vec::with_capacity(chunk_len);
    let mut first = 0usize;
    let flush = |chunk: &mut Vec<[Vec<f64>; 4]>,
                 first: &mut usize,
                 put: &mut dyn FnMut(&[u8]) -> Result<(), CliError>|
     -> Result<(), CliError> {
        let make = || {
            Work::new(
                &model,
                if derivatives {
                    Data::new(&model)
                } else {
                    Data::dynamics(&model)
                },
                second_order
                    .then(|| urdyn::RneaSecondOrder::new(&model).expect("nv checked above")),
                constraints.as_ref(),
                &want,
            )
        };
        // The lane engine's quantities for the whole chunk first; then each state is
        // serialised where it is computed: a chunk holds text, not JSON trees.
        let run = || {
            let lanes = match &engine {
                Some(e) => LaneResults::compute(e, chunk, &want),
                None => LaneResults::none(),
            };
            urdyn::batch::map_states_init(chunk.len(), make, |work, k| {
                let [q, qd, qdd, tau] = &chunk[k];
                eval_state(
                    &model,
                    work,
                    q,
                    qd,
                    qdd,
                    tau,
                    &want,
                    &frames,
                    constraints.as_ref(),
                    (&lanes, k),
                    *first + k,
                )
            })
        };
        let results = match pool {
            Some(p) => p.install(run),
            None => run(),
        };
        let mut buf = Vec::new();
        for (k, r) in results.into_iter().enumerate() {
            if *first + k > 0 {
                buf.push(b',');
            }
            buf.extend_from_slice(&r?);
        }
        put(&buf)?;
        *first += chunk.len();
        chunk.clear();
        Ok(())
    };
    stream_pass(source, label, &mut Header::default(), &mut |i, s| {
        chunk.push(prepare(i, s)?);
        if chunk.len() == chunk_len {
            flush(&mut chunk, &mut first, &mut *put)?;
        }
        Ok(())
    })?;
    flush(&mut chunk, &mut first, &mut *put)?;
    put(b"]}\n")?;
    Ok(Evaluated {
        states: count,
        lanes: engine.as_ref().map(|e| e.level()),
        want: header
            .quantities
            .unwrap_or_else(|| DEFAULT_QUANTITIES.iter().map(|k| k.to_string()).collect()),
    })
}

/// What [`evaluate`] did.
pub struct Evaluated {
    /// States evaluated.
    pub states: usize,
    /// The lane engine's instruction set, when quantities it computes were asked for.
    pub lanes: Option<urdyn::batch::SimdLevel>,
    /// The quantities asked for (the default set when the input names none).
    pub want: Vec<String>,
}

/// Most worker threads `--threads` accepts.
pub const MAX_THREADS: usize = 1024;
