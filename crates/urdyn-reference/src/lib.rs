//! Closed-form models of every planar URDF (chains, trees, planar roots), the paper's 2R and 3R
//! arms among them.
//!
//! * [`expr`](mod@expr): a small symbolic layer (sums of products of parameters, joint-velocity
//!   monomials and sin/cos of integer sums of joint angles) that evaluates, differentiates and
//!   simplifies angle sums by construction;
//! * [`render`](mod@render): the paper's notation (c₁, s₁₂, L₁, m₂, q̇₂) as text and LaTeX;
//! * [`planar`](mod@planar): a [`PlanarSystem`] read from any planar [`urdyn_model::Model`], numeric or in symbols;
//! * [`derive`](mod@derive): M, Christoffel C, g, h, FK and the task Jacobian from the Lagrangian;
//! * [`paper`](mod@paper): the paper's arms (parameters that also write the shipped URDFs) and its own,
//!   non-Christoffel, Coriolis factorisation;
//! * [`emit`](mod@emit): the closed form as Python, Rust, C, sympy or JSON;
//! * [`compare`](mod@compare): closed form against the recursive algorithms at seeded random states.

pub mod compare;
pub mod derive;
pub mod emit;
pub mod expr;
pub mod paper;
pub mod planar;
pub mod render;

pub use compare::{Comparison, QuantityError, compare, velocity_map};
pub use derive::{ClosedForm, FramePose, RenderOptions, derive};
pub use emit::{EmitError, EmitOptions, Emitted, Language, emit};
pub use expr::Expr;
pub use planar::{NotPlanar, PlanarSystem};
pub use render::{Style, Symbols, render};
