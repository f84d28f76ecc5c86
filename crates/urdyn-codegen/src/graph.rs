//! The expression graph of one generated function: what a recording left, pruned to what the
//! outputs and the guards need, in recording order.

use crate::trace::{Op, Recording};

/// A straight-line program: `ops[k]` computes node `k` from earlier nodes; `outputs[j]` is the
/// node of output number `j`; guards are nodes of their own (in `ops`, kept by pruning).
#[derive(Debug, Clone, PartialEq)]
pub struct Graph {
    /// Nodes in evaluation order (operands before their uses).
    pub ops: Vec<Op>,
    /// The node of each output number.
    pub outputs: Vec<u32>,
    /// How many inputs the function reads (`Op::Input(k)`, `k < inputs`).
    pub inputs: usize,
}

/// Operation counts of a graph (what one call computes).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Divisions.
    pub div: usize,
    /// Negations (a sign flip: no arithmetic in IEEE, but an instruction).
    pub neg: usize,
    /// Square roots.
    pub sqrt: usize,
    /// Arguments whose `sin` and/or `cos` is taken (one `sincos` each).
    pub sin_cos: usize,
    /// Other functions (`abs`, `atan2`).
    pub other: usize,
    /// Pivot tests.
    pub guards: usize,
}

impl Counts {
    /// Floating-point operations: `+ − · ÷ √` (a `sin`/`cos` pair and the tests not counted).
    pub fn flops(&self) -> usize {
        self.add + self.mul + self.div + self.sqrt
    }
}

impl Graph {
    /// The nodes of `rec` that `outputs` and the guards depend on, renumbered densely in
    /// recording order.
    pub fn pruned(rec: &Recording, outputs: &[u32], inputs: usize) -> Graph {
        let n = rec.ops.len();
        let mut live = vec![false; n];
        for &o in outputs {
            live[o as usize] = true;
        }
        for (k, op) in rec.ops.iter().enumerate() {
            if matches!(op, Op::Guard(..)) {
                live[k] = true;
            }
        }
        for k in (0..n).rev() {
            if live[k] {
                for a in rec.ops[k].operands() {
                    live[a as usize] = true;
                }
            }
        }
        let mut rename = vec![u32::MAX; n];
        let mut ops = Vec::new();
        for k in 0..n {
            if live[k] {
                rename[k] = ops.len() as u32;
                ops.push(rec.ops[k].map(|a| rename[a as usize]));
            }
        }
        Graph {
            ops,
            outputs: outputs.iter().map(|&o| rename[o as usize]).collect(),
            inputs,
        }
    }

    /// What one call computes.
    pub fn counts(&self) -> Counts {
        let mut c = Counts::default();
        let mut trig = std::collections::HashSet::new();
        for op in &self.ops {
            match *op {
                Op::Const(_) | Op::Input(_) => {}
                Op::Add(..) | Op::Sub(..) => c.add += 1,
                Op::Mul(..) => c.mul += 1,
                Op::Div(..) => c.div += 1,
                Op::Neg(_) => c.neg += 1,
                Op::Sqrt(_) => c.sqrt += 1,
                Op::Sin(a) | Op::Cos(a) => {
                    trig.insert(a);
                }
                Op::Abs(_) | Op::Atan2(..) => c.other += 1,
                Op::Guard(..) => c.guards += 1,
            }
        }
        c.sin_cos = trig.len();
        c
    }

    /// Evaluates the graph at `inputs` (the interpreter: checks the recording and the pruning
    /// without a compiler). `Err(k)` when guard `k` (counted in node order) fails.
    pub fn evaluate(&self, inputs: &[f64], values: &mut Vec<f64>) -> Result<Vec<f64>, usize> {
        values.clear();
        let mut guard = 0;
        for op in &self.ops {
            let v = |a: u32| values[a as usize];
            let x = match *op {
                Op::Const(bits) => f64::from_bits(bits),
                Op::Input(k) => inputs[k as usize],
                Op::Add(a, b) => v(a) + v(b),
                Op::Sub(a, b) => v(a) - v(b),
                Op::Mul(a, b) => v(a) * v(b),
                Op::Div(a, b) => v(a) / v(b),
                Op::Neg(a) => -v(a),
                Op::Sqrt(a) => v(a).sqrt(),
                Op::Sin(a) => urdyn_spatial::Real::sin_cos(v(a)).0,
                Op::Cos(a) => urdyn_spatial::Real::sin_cos(v(a)).1,
                Op::Abs(a) => v(a).abs(),
                Op::Atan2(a, b) => v(a).atan2(v(b)),
                Op::Guard(a, b, f) => {
                    // Fails for NaN, as the generated code's test does.
                    #[allow(clippy::neg_cmp_op_on_partial_ord)]
                    if !(v(a) > f64::from_bits(f) * v(b)) {
                        return Err(guard);
                    }
                    guard += 1;
                    0.0
                }
            };
            values.push(x);
        }
        Ok(self.outputs.iter().map(|&o| values[o as usize]).collect())
    }
}
