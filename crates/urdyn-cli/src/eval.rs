//! `urdyn eval`: the batch JSON contract.
//!
//! Input `{"joint_names"?, "gravity"?, "frames"?, "quantities"?, "states": [{"q", "qd"?, "qdd"?, "tau"?}]}`;
//! output `{"robot", "nq", "nv", "joint_names", "gravity", "states": [{"q", "qd", "qdd", "tau_in", "M", "C",
//! "g", "h", "tau", "qdd_fd", "kinetic_energy", "potential_energy", "fk", "J_world", "J_local",
//! "J_world_aligned"}]}`, all in model order. Gravity: `--gravity` beats the file's, which beats
//! the default.

use crate::error::CliError;
use crate::load::{ModelArgs, parse_gravity};
use clap::Args;
use serde::Deserialize;
use serde_json::{Map, Value, json};
use std::io::{Read, Write};
use urdyn::{Data, JacobianConvention, Model};

/// Evaluate many states from a JSON file.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  urdyn eval robots/planar_2r.urdf --input states.json --output out.json\n  echo '{\"states\":[{\"q\":[0.1,0.2]}]}' | urdyn eval robots/planar_2r.urdf --input -\n\nInput:  {\"joint_names\": [...]?, \"gravity\": [gx,gy,gz]?, \"frames\": [...]?, \"quantities\": [...]?,\n         \"states\": [{\"q\": [...], \"qd\": [...]?, \"qdd\": [...]?, \"tau\": [...]?}]}\nQuantities: M C g h tau qdd_fd kinetic_energy potential_energy fk J_world J_local J_world_aligned (default: all)"
)]
pub struct EvalArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// The states file (`-` = standard input).
    #[arg(long, short)]
    pub input: String,
    /// Where to write the result (`-` = standard output, the default).
    #[arg(long, short, default_value = "-")]
    pub output: String,
    /// Worker threads for the states [default: all cores].
    #[arg(long)]
    pub threads: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    joint_names: Option<Vec<String>>,
    gravity: Option<Vec<f64>>,
    frames: Option<Vec<String>>,
    quantities: Option<Vec<String>>,
    states: Vec<StateIn>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StateIn {
    q: Vec<f64>,
    qd: Option<Vec<f64>>,
    qdd: Option<Vec<f64>>,
    tau: Option<Vec<f64>>,
}

const QUANTITIES: [&str; 12] = [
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
            blocks.push((j.idx_q, j.kind.nq(), j.idx_v, j.kind.nv()));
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

fn rows(m: &nalgebra::DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|r| json!((0..m.ncols()).map(|c| m[(r, c)]).collect::<Vec<_>>()))
            .collect(),
    )
}

fn rows6(m: &nalgebra::Matrix6xX<f64>) -> Value {
    Value::Array(
        (0..6)
            .map(|r| json!((0..m.ncols()).map(|c| m[(r, c)]).collect::<Vec<_>>()))
            .collect(),
    )
}

fn read_input(path: &str) -> Result<String, CliError> {
    let mut s = String::new();
    if path == "-" {
        std::io::stdin()
            .read_to_string(&mut s)
            .map_err(|e| CliError::new(format!("cannot read standard input: {e}")))?;
    } else {
        s = std::fs::read_to_string(path)
            .map_err(|e| CliError::new(format!("cannot read {path}: {e}")))?;
    }
    Ok(s)
}

/// Evaluates one state into its JSON object.
fn eval_state(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    tau_in: &[f64],
    want: &dyn Fn(&str) -> bool,
    frames: &[usize],
    index: usize,
) -> Result<Value, CliError> {
    let ctx = |e: urdyn::InputError| CliError::new(format!("state {index}: {e}"));
    let mut o = Map::new();
    o.insert("q".into(), json!(q));
    o.insert("qd".into(), json!(qd));
    o.insert("qdd".into(), json!(qdd));
    o.insert("tau_in".into(), json!(tau_in));
    if want("M") {
        o.insert(
            "M".into(),
            rows(urdyn::mass_matrix(model, data, q).map_err(ctx)?),
        );
    }
    if want("C") {
        o.insert(
            "C".into(),
            rows(urdyn::coriolis_matrix(model, data, q, qd).map_err(ctx)?),
        );
    }
    if want("g") {
        o.insert(
            "g".into(),
            json!(
                urdyn::gravity_torques(model, data, q)
                    .map_err(ctx)?
                    .as_slice()
            ),
        );
    }
    if want("h") {
        o.insert(
            "h".into(),
            json!(
                urdyn::nonlinear_effects(model, data, q, qd)
                    .map_err(ctx)?
                    .as_slice()
            ),
        );
    }
    if want("tau") {
        o.insert(
            "tau".into(),
            json!(
                urdyn::rnea(model, data, q, qd, qdd)
                    .map_err(ctx)?
                    .as_slice()
            ),
        );
    }
    if want("qdd_fd") {
        match urdyn::forward_dynamics(model, data, q, qd, tau_in) {
            Ok(a) => {
                o.insert("qdd_fd".into(), json!(a.as_slice()));
            }
            Err(urdyn::DynamicsError::Input(e)) => return Err(ctx(e)),
            Err(e) => {
                o.insert("qdd_fd".into(), Value::Null);
                o.insert("qdd_fd_error".into(), json!(e.to_string()));
            }
        }
    }
    if want("kinetic_energy") {
        o.insert(
            "kinetic_energy".into(),
            json!(urdyn::kinetic_energy(model, data, q, qd).map_err(ctx)?),
        );
    }
    if want("potential_energy") {
        o.insert(
            "potential_energy".into(),
            json!(urdyn::potential_energy(model, data, q).map_err(ctx)?),
        );
    }
    let any_jac = want("J_world") || want("J_local") || want("J_world_aligned");
    if want("fk") || any_jac {
        urdyn::compute_joint_jacobians(model, data, q).map_err(ctx)?;
    }
    if want("fk") {
        let mut fk = Map::new();
        for &f in frames {
            let x = &data.world_x_frame[f];
            let r: Vec<Vec<f64>> = (0..3)
                .map(|i| (0..3).map(|j| x.rotation[(i, j)]).collect())
                .collect();
            fk.insert(
                model.frames[f].name.clone(),
                json!({"p": [x.translation.x, x.translation.y, x.translation.z], "R": r}),
            );
        }
        o.insert("fk".into(), Value::Object(fk));
    }
    for (key, conv) in [
        ("J_world", JacobianConvention::World),
        ("J_local", JacobianConvention::Local),
        ("J_world_aligned", JacobianConvention::WorldAligned),
    ] {
        if want(key) {
            let mut m = Map::new();
            for &f in frames {
                let j = urdyn::frame_jacobian_from_joint_jacobians(model, data, f, conv)
                    .map_err(ctx)?;
                m.insert(model.frames[f].name.clone(), rows6(j));
            }
            o.insert(key.into(), Value::Object(m));
        }
    }
    Ok(Value::Object(o))
}

pub fn run(args: &EvalArgs) -> Result<(), CliError> {
    let text = read_input(&args.input)?;
    let input: Input = serde_json::from_str(&text).map_err(|e| {
        CliError::new(format!("{}: invalid input JSON: {e}", args.input))
            .hint("see `urdyn eval --help` for the input format")
    })?;
    let mut model = args.model.load()?.model;
    if let Some(g) = &input.gravity {
        if g.len() != 3 || g.iter().any(|x| !x.is_finite()) {
            return Err(CliError::new("input 'gravity' must be 3 finite numbers"));
        }
        model.gravity = nalgebra::Vector3::new(g[0], g[1], g[2]);
    }
    if let Some(g) = &args.model.gravity {
        model.gravity = parse_gravity(g)?.into();
    }
    if let Some(qs) = &input.quantities {
        if let Some(bad) = qs.iter().find(|q| !QUANTITIES.contains(&q.as_str())) {
            return Err(
                CliError::new(format!("quantities: unknown quantity '{bad}'"))
                    .hint(format!("known: {}", QUANTITIES.join(", "))),
            );
        }
    }
    let want = |k: &str| {
        input
            .quantities
            .as_ref()
            .is_none_or(|qs| qs.iter().any(|q| q == k))
    };
    let frames: Vec<usize> = match &input.frames {
        Some(names) => names
            .iter()
            .map(|n| {
                model.link_frame_id(n).map_err(|_| {
                    CliError::new(format!("frames: unknown link '{n}'"))
                        .hint("`urdyn inspect` lists the links")
                })
            })
            .collect::<Result<_, _>>()?,
        None => model.link_frames().map(|(i, _)| i).collect(),
    };
    let reorder = Reorder::new(&model, input.joint_names.as_deref())?;
    // Validate and reorder every state first, so bad input fails before any work.
    let mut prepared = Vec::with_capacity(input.states.len());
    for (i, s) in input.states.iter().enumerate() {
        let q = reorder.apply(i, "q", &s.q, true, model.nq)?;
        let v = |name: &str, x: &Option<Vec<f64>>| -> Result<Vec<f64>, CliError> {
            match x {
                Some(x) => reorder.apply(i, name, x, false, model.nv),
                None => Ok(vec![0.0; model.nv]),
            }
        };
        prepared.push((q, v("qd", &s.qd)?, v("qdd", &s.qdd)?, v("tau", &s.tau)?));
    }
    let run = || {
        urdyn::batch::map_states(&model, prepared.len(), |data, i| {
            let (q, qd, qdd, tau) = &prepared[i];
            eval_state(&model, data, q, qd, qdd, tau, &want, &frames, i)
        })
    };
    let results = match args.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
            .map_err(|e| CliError::new(format!("--threads: {e}")))?
            .install(run),
        None => run(),
    };
    let states: Vec<Value> = results.into_iter().collect::<Result<_, _>>()?;
    let out = json!({
        "robot": model.name,
        "nq": model.nq,
        "nv": model.nv,
        "joint_names": model.coordinate_names(),
        "gravity": [model.gravity.x, model.gravity.y, model.gravity.z],
        "states": states,
    });
    let text = serde_json::to_string(&out)
        .map_err(|e| CliError::new(format!("cannot serialise the result: {e}")))?;
    if args.output == "-" {
        let mut so = std::io::stdout().lock();
        so.write_all(text.as_bytes())
            .and_then(|_| so.write_all(b"\n"))
            .map_err(|e| CliError::new(format!("cannot write standard output: {e}")))?;
    } else {
        // Write next to the target and rename, so a failure never leaves half a file.
        let tmp = format!("{}.tmp-{}", args.output, std::process::id());
        std::fs::write(&tmp, text + "\n")
            .map_err(|e| CliError::new(format!("cannot write {tmp}: {e}")))?;
        std::fs::rename(&tmp, &args.output)
            .map_err(|e| CliError::new(format!("cannot write {}: {e}", args.output)))?;
    }
    Ok(())
}
