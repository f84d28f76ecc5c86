//! The tracing scalar: a [`Real`] whose arithmetic records an expression graph.
//!
//! A [`Traced`] value is the index of a node of the thread's recording ([`record`]). Every
//! operation looks its node up before adding it (hash-consing), so an expression computed twice
//! is one node (common subexpressions are shared as they are recorded), and simplifies on the
//! way in:
//!
//! * operations on constants are folded, computed in `f64` exactly as the generic path
//!   computes them (`sin`/`cos` by [`Real::sin_cos`] of `f64`);
//! * `x + 0`, `x − 0`, `x · 1`, `x / 1` are `x`; `x · 0` and `0 / x` are `0`; `0 − x`,
//!   `x · (−1)` and `x / (−1)` are `−x`; `x − x` is `0`; `−(−x)` is `x`;
//! * negations move outwards (`a + (−b) = a − b`, `a − (−b) = a + b`, `(−a) · b = −(a b)`,
//!   `(−a)/b = −(a/b)`), and the operands of `+` and `·` are ordered, so `a b` and `b a` are one
//!   node.
//!
//! Every rewrite is exact in IEEE arithmetic for finite numbers (commutativity, negation and the
//! identities are exact; reassociation, which is not, is never done) except for the sign of a
//! zero (`x · 0` for a negative `x` is `−0` in IEEE, `0` here).
//!
//! Each node also holds its value at the sample state the recording was started with: value
//! branches ([`Real::re`]: the pivot tests, a sign) are taken as at that state, and the pivot
//! tests ([`Real::exceeds`]) are recorded as guards, checked by the generated code. A recording
//! that takes a different path at another state is refused by the generator (it traces twice).

// `Some(x) if x == 0.0` (which holds for −0 too) reads as the rule it implements.
#![allow(clippy::redundant_guards)]

use std::cell::RefCell;
use std::collections::HashMap;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use urdyn_spatial::Real;

/// One node of the expression graph. Operands are indices of earlier nodes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Op {
    /// A constant (`f64` bits).
    Const(u64),
    /// Input number `k` (the inputs of a function one after the other).
    Input(u32),
    /// `a + b`.
    Add(u32, u32),
    /// `a − b`.
    Sub(u32, u32),
    /// `a · b`.
    Mul(u32, u32),
    /// `a / b`.
    Div(u32, u32),
    /// `−a`.
    Neg(u32),
    /// `√a`.
    Sqrt(u32),
    /// `sin a`.
    Sin(u32),
    /// `cos a`.
    Cos(u32),
    /// `|a|`.
    Abs(u32),
    /// `atan2(a, b)`.
    Atan2(u32, u32),
    /// The pivot test `a > f · b` (`f` as `f64` bits): the generated code returns
    /// "singular" where it fails.
    Guard(u32, u32, u64),
}

impl Op {
    /// The operands of the node.
    pub fn operands(&self) -> impl Iterator<Item = u32> {
        let (a, b) = match *self {
            Op::Const(_) | Op::Input(_) => (None, None),
            Op::Neg(a) | Op::Sqrt(a) | Op::Sin(a) | Op::Cos(a) | Op::Abs(a) => (Some(a), None),
            Op::Add(a, b)
            | Op::Sub(a, b)
            | Op::Mul(a, b)
            | Op::Div(a, b)
            | Op::Atan2(a, b)
            | Op::Guard(a, b, _) => (Some(a), Some(b)),
        };
        a.into_iter().chain(b)
    }

    /// The node with its operands renamed by `f`.
    pub fn map(self, f: impl Fn(u32) -> u32) -> Op {
        match self {
            Op::Const(_) | Op::Input(_) => self,
            Op::Add(a, b) => Op::Add(f(a), f(b)),
            Op::Sub(a, b) => Op::Sub(f(a), f(b)),
            Op::Mul(a, b) => Op::Mul(f(a), f(b)),
            Op::Div(a, b) => Op::Div(f(a), f(b)),
            Op::Atan2(a, b) => Op::Atan2(f(a), f(b)),
            Op::Guard(a, b, k) => Op::Guard(f(a), f(b), k),
            Op::Neg(a) => Op::Neg(f(a)),
            Op::Sqrt(a) => Op::Sqrt(f(a)),
            Op::Sin(a) => Op::Sin(f(a)),
            Op::Cos(a) => Op::Cos(f(a)),
            Op::Abs(a) => Op::Abs(f(a)),
        }
    }
}

/// What one recording holds when it ends.
#[derive(Debug, Clone)]
pub struct Recording {
    /// The nodes in the order they were recorded (node 0 is the constant 0, node 1 the
    /// constant 1).
    pub ops: Vec<Op>,
    /// Each node's value at the sample state.
    pub values: Vec<f64>,
    /// Whether the node limit was reached (the recording is then incomplete).
    pub overflow: bool,
    /// Whether a guard failed at the sample state (the state is singular).
    pub guard_failed: bool,
}

struct Tape {
    ops: Vec<Op>,
    values: Vec<f64>,
    index: HashMap<Op, u32>,
    limit: usize,
    overflow: bool,
    guard_failed: bool,
}

thread_local! {
    static TAPE: RefCell<Option<Tape>> = const { RefCell::new(None) };
}

/// Runs `f` with a fresh recording on this thread (at most `limit` nodes), and returns what
/// `f` returned and the recording. Inputs are made inside `f` with [`input`].
///
/// # Panics
/// If a recording is already running on this thread.
pub fn record<R>(limit: usize, f: impl FnOnce() -> R) -> (R, Recording) {
    TAPE.with(|t| {
        let mut t = t.borrow_mut();
        assert!(t.is_none(), "urdyn-codegen: recordings do not nest");
        let mut tape = Tape {
            ops: Vec::new(),
            values: Vec::new(),
            index: HashMap::new(),
            limit: limit.max(2),
            overflow: false,
            guard_failed: false,
        };
        tape.push(Op::Const(0f64.to_bits()), 0.0);
        tape.push(Op::Const(1f64.to_bits()), 1.0);
        *t = Some(tape);
    });
    // Ends the recording even when `f` panics.
    struct End;
    impl Drop for End {
        fn drop(&mut self) {
            TAPE.with(|t| t.borrow_mut().take());
        }
    }
    let end = End;
    let result = f();
    let tape = TAPE
        .with(|t| t.borrow_mut().take())
        .expect("the recording is running");
    std::mem::forget(end);
    (
        result,
        Recording {
            ops: tape.ops,
            values: tape.values,
            overflow: tape.overflow,
            guard_failed: tape.guard_failed,
        },
    )
}

/// Input number `k` with its value at the sample state.
pub fn input(k: u32, value: f64) -> Traced {
    with_tape(|t| Traced(t.push(Op::Input(k), value)))
}

fn with_tape<R>(f: impl FnOnce(&mut Tape) -> R) -> R {
    TAPE.with(|t| {
        let mut t = t.borrow_mut();
        f(t.as_mut()
            .expect("a Traced number is used outside a recording"))
    })
}

impl Tape {
    fn push(&mut self, op: Op, value: f64) -> u32 {
        if let Some(&id) = self.index.get(&op) {
            return id;
        }
        if self.ops.len() >= self.limit {
            self.overflow = true;
            return 0;
        }
        let id = self.ops.len() as u32;
        self.ops.push(op);
        self.values.push(value);
        self.index.insert(op, id);
        id
    }

    fn value(&self, a: u32) -> f64 {
        self.values[a as usize]
    }

    fn constant(&self, a: u32) -> Option<f64> {
        match self.ops[a as usize] {
            Op::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    fn negated(&self, a: u32) -> Option<u32> {
        match self.ops[a as usize] {
            Op::Neg(x) => Some(x),
            _ => None,
        }
    }

    fn konst(&mut self, x: f64) -> u32 {
        self.push(Op::Const(x.to_bits()), x)
    }

    fn neg(&mut self, a: u32) -> u32 {
        if let Some(x) = self.constant(a) {
            return self.konst(-x);
        }
        if let Some(x) = self.negated(a) {
            return x;
        }
        let v = -self.value(a);
        self.push(Op::Neg(a), v)
    }

    fn add(&mut self, a: u32, b: u32) -> u32 {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) => return self.konst(x + y),
            (Some(x), None) if x == 0.0 => return b,
            (None, Some(y)) if y == 0.0 => return a,
            _ => {}
        }
        if let Some(y) = self.negated(b) {
            return self.sub(a, y);
        }
        if let Some(x) = self.negated(a) {
            return self.sub(b, x);
        }
        let (a, b) = (a.min(b), a.max(b));
        let v = self.value(a) + self.value(b);
        self.push(Op::Add(a, b), v)
    }

    fn sub(&mut self, a: u32, b: u32) -> u32 {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) => return self.konst(x - y),
            (None, Some(y)) if y == 0.0 => return a,
            (Some(x), None) if x == 0.0 => return self.neg(b),
            _ => {}
        }
        if a == b {
            return 0;
        }
        if let Some(y) = self.negated(b) {
            return self.add(a, y);
        }
        if let Some(x) = self.negated(a) {
            // −x − b = −(x + b)
            let s = self.add(x, b);
            return self.neg(s);
        }
        let v = self.value(a) - self.value(b);
        self.push(Op::Sub(a, b), v)
    }

    fn mul(&mut self, a: u32, b: u32) -> u32 {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) => return self.konst(x * y),
            (Some(c), None) | (None, Some(c)) => {
                let other = if self.constant(a).is_some() { b } else { a };
                if c == 0.0 {
                    return 0;
                }
                if c == 1.0 {
                    return other;
                }
                if c == -1.0 {
                    return self.neg(other);
                }
                if c < 0.0 {
                    // (−c) x, then negated: the constant positive, the sign outside.
                    let p = self.konst(-c);
                    let m = self.mul(p, other);
                    return self.neg(m);
                }
            }
            _ => {}
        }
        match (self.negated(a), self.negated(b)) {
            (Some(x), Some(y)) => return self.mul(x, y),
            (Some(x), None) => {
                let m = self.mul(x, b);
                return self.neg(m);
            }
            (None, Some(y)) => {
                let m = self.mul(a, y);
                return self.neg(m);
            }
            _ => {}
        }
        let (a, b) = (a.min(b), a.max(b));
        let v = self.value(a) * self.value(b);
        self.push(Op::Mul(a, b), v)
    }

    fn div(&mut self, a: u32, b: u32) -> u32 {
        match (self.constant(a), self.constant(b)) {
            (Some(x), Some(y)) => return self.konst(x / y),
            (Some(x), None) if x == 0.0 => return 0,
            (None, Some(y)) if y == 1.0 => return a,
            (None, Some(y)) if y == -1.0 => return self.neg(a),
            _ => {}
        }
        if let Some(x) = self.negated(a) {
            let d = self.div(x, b);
            return self.neg(d);
        }
        if let Some(y) = self.negated(b) {
            let d = self.div(a, y);
            return self.neg(d);
        }
        let v = self.value(a) / self.value(b);
        self.push(Op::Div(a, b), v)
    }

    fn unary(&mut self, op: fn(u32) -> Op, a: u32, f: fn(f64) -> f64) -> u32 {
        if let Some(x) = self.constant(a) {
            return self.konst(f(x));
        }
        let v = f(self.value(a));
        self.push(op(a), v)
    }
}

/// A number of the recording running on this thread: the index of its node.
///
/// Equality (which nalgebra asks for, and the exact-zero skips of the algorithms use) is
/// equality of nodes: constants by value, other nodes by identity, so a computed quantity
/// is never taken for an exact zero.
#[derive(Clone, Copy, Debug)]
pub struct Traced(pub u32);

impl PartialEq for Traced {
    fn eq(&self, other: &Self) -> bool {
        if self.0 == other.0 {
            return true;
        }
        with_tape(|t| match (t.constant(self.0), t.constant(other.0)) {
            (Some(x), Some(y)) => x == y,
            _ => false,
        })
    }
}

macro_rules! binary {
    ($tr:ident, $method:ident, $tra:ident, $assign:ident) => {
        impl $tr for Traced {
            type Output = Traced;
            #[inline]
            fn $method(self, rhs: Traced) -> Traced {
                Traced(with_tape(|t| t.$method(self.0, rhs.0)))
            }
        }
        impl $tra for Traced {
            #[inline]
            fn $assign(&mut self, rhs: Traced) {
                *self = $tr::$method(*self, rhs);
            }
        }
    };
}
binary!(Add, add, AddAssign, add_assign);
binary!(Sub, sub, SubAssign, sub_assign);
binary!(Mul, mul, MulAssign, mul_assign);
binary!(Div, div, DivAssign, div_assign);

impl Neg for Traced {
    type Output = Traced;
    fn neg(self) -> Traced {
        Traced(with_tape(|t| t.neg(self.0)))
    }
}

impl num_traits::Zero for Traced {
    fn zero() -> Self {
        Traced(0)
    }
    fn is_zero(&self) -> bool {
        with_tape(|t| t.constant(self.0) == Some(0.0))
    }
}

impl num_traits::One for Traced {
    fn one() -> Self {
        Traced(1)
    }
}

impl Sum for Traced {
    fn sum<I: Iterator<Item = Traced>>(iter: I) -> Traced {
        iter.fold(Traced(0), |a, b| a + b)
    }
}

impl Real for Traced {
    fn from_f64(x: f64) -> Self {
        Traced(with_tape(|t| t.konst(x)))
    }
    fn re(self) -> f64 {
        with_tape(|t| t.value(self.0))
    }
    fn sin_cos(self) -> (Self, Self) {
        with_tape(|t| {
            let s = t.unary(Op::Sin, self.0, |x| Real::sin_cos(x).0);
            let c = t.unary(Op::Cos, self.0, |x| Real::sin_cos(x).1);
            (Traced(s), Traced(c))
        })
    }
    fn sqrt(self) -> Self {
        Traced(with_tape(|t| t.unary(Op::Sqrt, self.0, f64::sqrt)))
    }
    fn atan2(self, x: Self) -> Self {
        Traced(with_tape(|t| match (t.constant(self.0), t.constant(x.0)) {
            (Some(a), Some(b)) => t.konst(a.atan2(b)),
            _ => {
                let v = t.value(self.0).atan2(t.value(x.0));
                t.push(Op::Atan2(self.0, x.0), v)
            }
        }))
    }
    fn abs(self) -> Self {
        Traced(with_tape(|t| t.unary(Op::Abs, self.0, f64::abs)))
    }
    /// Inputs are checked by the generated code itself (finite numbers, unit quaternions), so
    /// a recording takes every input as finite.
    fn is_finite(self) -> bool {
        true
    }
    fn exceeds(self, bound: Self, factor: f64) -> bool {
        with_tape(|t| {
            if let (Some(a), Some(b)) = (t.constant(self.0), t.constant(bound.0)) {
                return a > factor * b;
            }
            let holds = t.value(self.0) > factor * t.value(bound.0);
            t.guard_failed |= !holds;
            t.push(Op::Guard(self.0, bound.0, factor.to_bits()), 0.0);
            holds
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_folded_and_simplified_on_the_way_in() {
        let ((), rec) = record(1000, || {
            let x = input(0, 0.3);
            let y = input(1, -2.0);
            let one = Traced::from_f64(1.0);
            let zero = Traced::from_f64(0.0);
            assert_eq!((x * y).0, (y * x).0, "operands of · are ordered");
            assert_eq!((x * one).0, x.0);
            assert_eq!((x * zero).0, 0);
            assert_eq!((x + zero).0, x.0);
            assert_eq!((x - x).0, 0);
            assert_eq!((-(-x)).0, x.0);
            assert_eq!((x + (-y)).0, (x - y).0);
            assert_eq!(((-x) * y).0, (-(x * y)).0);
            let c = Traced::from_f64(2.0) * Traced::from_f64(3.5);
            assert!(matches!(with_tape(|t| t.constant(c.0)), Some(v) if v == 7.0));
            // Values follow the sample.
            assert_eq!((x * y - x).re(), 0.3 * -2.0 - 0.3);
        });
        assert!(!rec.overflow);
    }

    #[test]
    fn the_node_limit_is_kept() {
        let ((), rec) = record(10, || {
            let mut x = input(0, 0.5);
            for _ in 0..100 {
                x = x * x + Traced::from_f64(0.25);
            }
        });
        assert!(rec.overflow);
        assert!(rec.ops.len() <= 10);
    }
}
