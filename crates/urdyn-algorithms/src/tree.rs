//! Where the mimic map is applied: the model's coordinates to the tree's on the way in
//! (`q_tree = G q + q₀`, `v_tree = G v`), the tree's results to the model's on the way out
//! (`τ = Gᵀ τ_tree`, `M = Gᵀ M_tree G`, `J = J_tree G`). Models without mimic joints
//! (`G = 1`) pass straight through, so the recursions never see a multiplier.

use crate::Data;
use urdyn_model::Model;
use urdyn_spatial::Real;

/// Runs `f(data, q_tree, v_tree, a_tree)` on the tree coordinates of `q` and the optional
/// velocity-space vectors `v`, `a` (empty slices where `None`). Allocates nothing: the tree
/// buffers of `data` are moved out for the call and back after it.
#[inline(always)]
pub(crate) fn on_tree<R, S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    v: Option<&[S]>,
    a: Option<&[S]>,
    f: impl FnOnce(&mut Data<S>, &[S], &[S], &[S]) -> R,
) -> R {
    let map = model.mimic();
    if map.is_identity() {
        return f(data, q, v.unwrap_or(&[]), a.unwrap_or(&[]));
    }
    let mut tree = std::mem::take(&mut data.tree);
    map.expand_configuration(q, &mut tree.q);
    if let Some(v) = v {
        map.expand_velocity(v, &mut tree.v);
    }
    if let Some(a) = a {
        map.expand_velocity(a, &mut tree.a);
    }
    let out = f(
        data,
        &tree.q,
        if v.is_some() { &tree.v } else { &[] },
        if a.is_some() { &tree.a } else { &[] },
    );
    data.tree = tree;
    out
}
