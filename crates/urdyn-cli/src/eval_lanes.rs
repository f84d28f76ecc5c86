//! The part of `urdyn eval` that runs on the lane engine: for each chunk of states, the
//! quantities a [`BatchAlgorithm`] computes (τ, M, g, h, q̈ of the forward dynamics, the RNEA
//! and ABA derivatives, M⁻¹) are evaluated for the whole chunk at once, W states per kernel
//! call, before the states are written one by one.
//!
//! The batch equals the scalar path to 1e-14 of the output's scale (`tests/batch.rs`), so a
//! state's numbers may differ from a one-state evaluation in the last digit or two. The frame
//! quantities (`fk`, `J_*`) stay on the scalar path: there one forward-kinematics pass serves
//! every frame, where the lane engine's frame entries redo the tree for each frame.

use urdyn::Model;
use urdyn::batch::{BatchAlgorithm, BatchEngine};

/// The quantities of `urdyn eval` that the lane engine computes, grouped by the algorithm
/// computing them (its outputs in order).
const GROUPS: [(BatchAlgorithm, &[&str]); 7] = [
    (BatchAlgorithm::Crba, &["M"]),
    (BatchAlgorithm::Gravity, &["g"]),
    (BatchAlgorithm::Nle, &["h"]),
    (BatchAlgorithm::Rnea, &["tau"]),
    (BatchAlgorithm::Aba, &["qdd_fd"]),
    (BatchAlgorithm::RneaDerivatives, &["dtau_dq", "dtau_dqd"]),
    (
        BatchAlgorithm::AbaDerivatives,
        &["dqdd_dq", "dqdd_dqd", "Minv"],
    ),
];

/// One chunk's lane-engine results: for each quantity computed, its values for every state of
/// the chunk, `width` numbers per state (matrices row-major).
pub struct LaneResults {
    entries: Vec<(&'static str, usize, Vec<f64>)>,
}

impl LaneResults {
    /// Evaluates, for `states` (each `[q, qd, qdd, tau]` in model order, already checked), the
    /// quantities `want` asks for that the lane engine computes. An algorithm that fails on a
    /// state of the chunk (a singular joint-space inertia for ABA, say) leaves its quantities
    /// out: the scalar path then evaluates them state by state, with the per-state error or
    /// `null` the JSON contract promises. On rayon's current pool.
    pub fn compute(
        engine: &BatchEngine,
        states: &[[Vec<f64>; 4]],
        want: &dyn Fn(&str) -> bool,
    ) -> LaneResults {
        let model: &Model = engine.model();
        let n = states.len();
        let mut entries = Vec::new();
        if n == 0 {
            return LaneResults { entries };
        }
        let mut packed: [Option<Vec<f64>>; 4] = Default::default();
        for (algorithm, keys) in GROUPS {
            if !keys.iter().any(|k| want(k)) {
                continue;
            }
            // M⁻¹ alone does not need the ABA derivatives.
            let (algorithm, keys): (BatchAlgorithm, &[&str]) = if algorithm
                == BatchAlgorithm::AbaDerivatives
                && !want(keys[0])
                && !want(keys[1])
            {
                (BatchAlgorithm::Minv, &["Minv"])
            } else {
                (algorithm, keys)
            };
            let names = algorithm.inputs();
            for name in names {
                let field = input_index(name);
                if packed[field].is_none() {
                    let mut all = Vec::with_capacity(n * states[0][field].len());
                    for s in states {
                        all.extend_from_slice(&s[field]);
                    }
                    packed[field] = Some(all);
                }
            }
            let inputs: Vec<&[f64]> = names
                .iter()
                .map(|name| packed[input_index(name)].as_deref().unwrap_or_default())
                .collect();
            let widths = algorithm.outputs(model);
            let mut outputs: Vec<Vec<f64>> =
                widths.iter().map(|&(_, w)| vec![0.0; n * w]).collect();
            let mut views: Vec<&mut [f64]> = outputs.iter_mut().map(Vec::as_mut_slice).collect();
            if engine.run(algorithm, n, &inputs, &mut views).is_err() {
                continue;
            }
            for ((key, (_, width)), values) in keys.iter().zip(widths).zip(outputs) {
                if want(key) {
                    entries.push((*key, width, values));
                }
            }
        }
        LaneResults { entries }
    }

    /// Whether `want` asks for a quantity the lane engine computes.
    pub fn wanted(want: &dyn Fn(&str) -> bool) -> bool {
        GROUPS
            .iter()
            .flat_map(|(_, keys)| keys.iter())
            .any(|k| want(k))
    }

    /// The quantities of `asked` the lane engine computes, comma-separated.
    pub fn ran(asked: &[String]) -> String {
        let on_lanes: Vec<&str> = GROUPS
            .iter()
            .flat_map(|(_, keys)| keys.iter().copied())
            .filter(|k| asked.iter().any(|a| a == k))
            .collect();
        on_lanes.join(", ")
    }

    /// No results: every quantity on the scalar path.
    pub fn none() -> LaneResults {
        LaneResults {
            entries: Vec::new(),
        }
    }

    /// Quantity `key` of the chunk's state `k`, when the lane engine computed it.
    pub fn get(&self, key: &str, k: usize) -> Option<&[f64]> {
        self.entries
            .iter()
            .find(|(name, _, _)| *name == key)
            .map(|(_, width, values)| &values[k * width..(k + 1) * width])
    }
}

/// Where an input array of [`BatchAlgorithm::inputs`] sits in a state's `[q, qd, qdd, tau]`.
fn input_index(name: &str) -> usize {
    match name {
        "q" => 0,
        "qd" => 1,
        "qdd" => 2,
        _ => 3,
    }
}
