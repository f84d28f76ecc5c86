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
///
/// `f` is called from one place (not one per branch), so the compiler inlines it here, and
/// the closures the algorithms pass are one call of an `#[inline(always)]` core each: inlined
/// into a batch kernel (`crate::batch`), the whole recursion is compiled with the kernel's
/// instruction set, and `data` keeps the no-alias guarantee of a function argument (the
/// body written inline in the caller loses it and costs the scalar path 5–8 % more
/// instructions).
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn on_tree<R, S: Real>(
    model: &Model<S>,
    data: &mut Data<S>,
    q: &[S],
    v: Option<&[S]>,
    a: Option<&[S]>,
    f: impl FnOnce(&mut Data<S>, &[S], &[S], &[S]) -> R,
) -> R {
    let map = model.mimic();
    let tree = (!map.is_identity()).then(|| {
        let mut tree = std::mem::take(&mut data.tree);
        map.expand_configuration(q, &mut tree.q);
        if let Some(v) = v {
            map.expand_velocity(v, &mut tree.v);
        }
        if let Some(a) = a {
            map.expand_velocity(a, &mut tree.a);
        }
        tree
    });
    let (q, v, a): (&[S], &[S], &[S]) = match &tree {
        None => (q, v.unwrap_or(&[]), a.unwrap_or(&[])),
        Some(t) => (
            &t.q,
            if v.is_some() { &t.v } else { &[] },
            if a.is_some() { &t.a } else { &[] },
        ),
    };
    let out = f(data, q, v, a);
    if let Some(tree) = tree {
        data.tree = tree;
    }
    out
}

/// [`on_tree`] with `body` written in place instead of a closure, for the code the batch
/// kernels inline (a closure whose body is a whole recursion stays a function of its own,
/// compiled without the kernel's instruction set). `body` is bound as the closure-like
/// header names it; `return` and `?` in it leave the calling function. The scalar entry
/// points keep [`on_tree`]: written in place, `data` loses the no-alias guarantee of a
/// function argument, which costs up to 8 % more instructions in short algorithms (FK, g).
macro_rules! on_tree_inlined {
    ($model:expr, $data:expr, $q:expr, $v:expr, $a:expr,
     |$d:ident, $qp:pat_param, $vp:pat_param, $ap:pat_param| $body:expr $(,)?) => {{
        let model_ = $model;
        let data_: &mut $crate::Data<_> = &mut *$data;
        let (q_, v_, a_) = ($q, $v, $a);
        let map = model_.mimic();
        let tree = (!map.is_identity()).then(|| {
            let mut tree = std::mem::take(&mut data_.tree);
            map.expand_configuration(q_, &mut tree.q);
            if let Some(v) = v_ {
                map.expand_velocity(v, &mut tree.v);
            }
            if let Some(a) = a_ {
                map.expand_velocity(a, &mut tree.a);
            }
            tree
        });
        let (qt, vt, at) = match &tree {
            None => (q_, v_.unwrap_or(&[]), a_.unwrap_or(&[])),
            Some(t) => (
                &t.q[..],
                if v_.is_some() { &t.v[..] } else { &[][..] },
                if a_.is_some() { &t.a[..] } else { &[][..] },
            ),
        };
        let out = {
            let $d = &mut *data_;
            let $qp = qt;
            let $vp = vt;
            let $ap = at;
            $body
        };
        if let Some(tree) = tree {
            data_.tree = tree;
        }
        out
    }};
}
pub(crate) use on_tree_inlined;
