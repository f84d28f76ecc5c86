"""urdyn's dynamics as JAX functions (optional: needs ``jax``), differentiable in forward and
reverse mode, usable under ``jit`` and ``vmap``.

::

    import jax, jax.numpy as jnp, urdyn, urdyn.jax as uj
    jax.config.update("jax_enable_x64", True)          # float64, as urdyn computes
    m = urdyn.Model.from_urdf("panda.urdf")
    f = jax.jit(lambda q, qd, qdd: uj.rnea(m, q, qd, qdd).sum())
    g = jax.grad(f)(jnp.asarray(m.neutral()), jnp.zeros(m.nv), jnp.zeros(m.nv))

Each function runs urdyn on the host through ``jax.pure_callback``; under ``vmap`` the
callback receives the whole batch (``vmap_method="broadcast_all"``) and calls urdyn's batch
path once. Derivatives come from urdyn's analytical derivatives through ``custom_jvp`` rules
(∂τ/∂q, ∂τ/∂q̇, M for ``rnea``; ∂q̈/∂q, ∂q̈/∂q̇, M⁻¹ for ``aba``; ∂M/∂q for ``mass_matrix``;
the frame Jacobian for ``frame_position`` and ``frame_rotation``; the kinematic Hessian for
``jacobian``; ``Model.torque_regressor_derivatives`` for ``torque_regressor``): the tangent is
a product of those matrices with the input tangents, so JAX transposes it for reverse mode
(``grad``, ``vjp``). Derivatives with respect to q are in q's coordinates
(``Model.chart_jacobian``).

Second derivatives (``jax.hessian``, ``grad`` of ``grad``, ``jvp`` of ``grad``) are supported
for ``rnea`` on models whose coordinates are their tangent space (revolute, prismatic and
helical joints, mimic or not), from ``Model.rnea_second_derivatives``; on a floating base or
spherical joints they raise ``NotImplementedError``. Differentiating the derivative of the
other functions raises an error from JAX (no rule for the callback inside the tangent).

Values are computed in float64; with ``jax_enable_x64`` off, float32 inputs give float32
results. Arguments: arrays whose last dimension is nq (q) or nv (the others), any leading
dimensions the same on all; ``ValueError`` naming the argument otherwise.
"""

from __future__ import annotations

from functools import partial

import jax
import jax.numpy as jnp
import numpy as np

from . import Model
from ._tangent import chart, in_coordinates, per_state

__all__ = ["rnea", "aba", "mass_matrix", "gravity_torque", "nle", "frame_position", "frame_rotation", "jacobian",
           "torque_regressor"]


def _check(model, named):
    """Checks the model and each (name, kind, array): last dimension nq or nv, equal leading
    dimensions, a real floating dtype. Returns the arrays, the leading shape and the dtype."""
    if not isinstance(model, Model):
        raise TypeError(f"model: expected urdyn.Model, got {type(model).__name__}")
    out = []
    for name, kind, x in named:
        x = jnp.asarray(x)
        if not jnp.issubdtype(x.dtype, jnp.floating):
            raise TypeError(f"{name} has dtype {x.dtype}: urdyn.jax takes float64 (or float32) arrays")
        width = model.nq if kind == "q" else model.nv
        if x.ndim == 0 or x.shape[-1] != width:
            raise ValueError(f"{name} has shape {tuple(x.shape)}: its last dimension must be {width} "
                             f"({'nq' if kind == 'q' else 'nv'} of model '{model.name}')")
        out.append(x)
    lead = out[0].shape[:-1]
    for (name, _, _), x in zip(named[1:], out[1:]):
        if x.shape[:-1] != lead:
            raise ValueError(f"{name} has batch shape {tuple(x.shape[:-1])}, {named[0][0]} has {tuple(lead)}: they must be equal")
    dtype = jnp.result_type(*out)
    return out, lead, dtype


def _host(fn, shapes, dtype, *args):
    """`fn(*rows)` on the host for the arrays `args` (leading dimensions flattened to rows);
    `shapes`: each result's trailing shape. Under vmap the batch dimension arrives as one more
    leading dimension (broadcast_all) and goes into the same call."""

    def call(*xs):
        lead = xs[0].shape[:-1]
        outs = fn(*[np.ascontiguousarray(np.asarray(x, dtype=np.float64).reshape(-1, x.shape[-1])) for x in xs])
        outs = outs if isinstance(outs, tuple) else (outs,)
        return tuple(np.asarray(o).reshape(*lead, *s).astype(dtype) for o, s in zip(outs, shapes))

    lead = args[0].shape[:-1]
    spec = tuple(jax.ShapeDtypeStruct(lead + s, dtype) for s in shapes)
    return jax.pure_callback(call, spec, *args, vmap_method="broadcast_all")


@partial(jax.custom_jvp, nondiff_argnums=(0,))
def _rnea(model, q, qd, qdd):
    (q, qd, qdd), _, dtype = _check(model, [("q", "q", q), ("qd", "v", qd), ("qdd", "v", qdd)])
    return _host(model.rnea_batch, [(model.nv,)], dtype, q, qd, qdd)[0]


@_rnea.defjvp
def _rnea_jvp(model, primals, tangents):
    tau, jq, jv, m = _rnea_first_order(model, *primals)
    tq, tqd, tqdd = tangents
    return tau, _mv(jq, tq) + _mv(jv, tqd) + _mv(m, tqdd)


@partial(jax.custom_jvp, nondiff_argnums=(0,))
def _rnea_first_order(model, q, qd, qdd):
    """(τ, ∂τ/∂q in q's coordinates, ∂τ/∂q̇, M): what RNEA's tangent is made of, itself
    differentiable (second order) through its own rule."""
    (q, qd, qdd), _, dtype = _check(model, [("q", "q", q), ("qd", "v", qd), ("qdd", "v", qdd)])
    nv = model.nv

    def values(Q, QD, QDD):
        dq, dv = model.rnea_derivatives_batch(Q, QD, QDD)
        return model.rnea_batch(Q, QD, QDD), in_coordinates(model, Q, dq), dv, model.mass_matrix_batch(Q)

    return _host(values, [(nv,), (nv, model.nq), (nv, nv), (nv, nv)], dtype, q, qd, qdd)


@_rnea_first_order.defjvp
def _rnea_first_order_jvp(model, primals, tangents):
    if chart(model, np.zeros((0, model.nq))) is not None:
        raise NotImplementedError(
            "urdyn.jax: second derivatives of rnea are supported on models whose coordinates are their tangent "
            f"space; model '{model.name}' has a floating base or spherical joints")
    (q, qd, qdd), _, dtype = _check(model, [("q", "q", primals[0]), ("qd", "v", primals[1]), ("qdd", "v", primals[2])])
    nv = model.nv

    def values(Q, QD, QDD):
        dq, dv = model.rnea_derivatives_batch(Q, QD, QDD)
        cubes = per_state(model.rnea_second_derivatives, [(nv, nv, nv)] * 4, Q, QD, QDD)
        return (model.rnea_batch(Q, QD, QDD), dq, dv, model.mass_matrix_batch(Q), *cubes)

    shapes = [(nv,), (nv, nv), (nv, nv), (nv, nv)] + [(nv, nv, nv)] * 4
    tau, jq, jv, m, d2q, d2v, dqdv, dm = _host(values, shapes, dtype, q, qd, qdd)
    tq, tqd, tqdd = tangents
    # [i, j, k]: ∂²τᵢ/∂qⱼ∂qₖ, ∂²τᵢ/∂q̇ⱼ∂q̇ₖ, ∂²τᵢ/∂qⱼ∂q̇ₖ, ∂Mᵢⱼ/∂qₖ; ∂(∂τᵢ/∂qⱼ)/∂q̈ₖ = ∂Mᵢₖ/∂qⱼ.
    e = jnp.einsum
    d_tau = _mv(jq, tq) + _mv(jv, tqd) + _mv(m, tqdd)
    d_jq = e("...ijk,...k->...ij", d2q, tq) + e("...ijk,...k->...ij", dqdv, tqd) + e("...ikj,...k->...ij", dm, tqdd)
    d_jv = e("...ikj,...k->...ij", dqdv, tq) + e("...ijk,...k->...ij", d2v, tqd)
    d_m = e("...ijk,...k->...ij", dm, tq)
    return (tau, jq, jv, m), (d_tau, d_jq, d_jv, d_m)


def _mv(a, x):
    return jnp.einsum("...ij,...j->...i", a, x)


def rnea(model, q, qd, qdd):
    """τ = M(q) q̈ + C(q, q̇) q̇ + g(q) (RNEA), shape (..., nv); twice differentiable on
    models without a floating base or spherical joints (see the module notes)."""
    return _rnea(model, q, qd, qdd)


@partial(jax.custom_jvp, nondiff_argnums=(0,))
def _aba(model, q, qd, tau):
    (q, qd, tau), _, dtype = _check(model, [("q", "q", q), ("qd", "v", qd), ("tau", "v", tau)])
    return _host(model.aba_batch, [(model.nv,)], dtype, q, qd, tau)[0]


@_aba.defjvp
def _aba_jvp(model, primals, tangents):
    (q, qd, tau), _, dtype = _check(model, [("q", "q", primals[0]), ("qd", "v", primals[1]), ("tau", "v", primals[2])])
    nv = model.nv

    def values(Q, QD, T):
        dq, dv, minv = model.aba_derivatives_batch(Q, QD, T)
        return model.aba_batch(Q, QD, T), in_coordinates(model, Q, dq), dv, minv

    qdd, jq, jv, minv = _host(values, [(nv,), (nv, model.nq), (nv, nv), (nv, nv)], dtype, q, qd, tau)
    tq, tqd, ttau = tangents
    return qdd, _mv(jq, tq) + _mv(jv, tqd) + _mv(minv, ttau)


def aba(model, q, qd, tau):
    """q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)), shape (..., nv); raises urdyn.SingularError (from
    the callback) where M is singular."""
    return _aba(model, q, qd, tau)


@partial(jax.custom_jvp, nondiff_argnums=(0,))
def _mass_matrix(model, q):
    (q,), _, dtype = _check(model, [("q", "q", q)])
    return _host(model.mass_matrix_batch, [(model.nv, model.nv)], dtype, q)[0]


@_mass_matrix.defjvp
def _mass_matrix_jvp(model, primals, tangents):
    (q,), _, dtype = _check(model, [("q", "q", primals[0])])
    nv, zero = model.nv, np.zeros(model.nv)

    def values(Q):
        dm = per_state(lambda x: model.rnea_second_derivatives(x, zero, zero)[3], (nv, nv, nv), Q)
        return model.mass_matrix_batch(Q), in_coordinates(model, Q, dm)

    m, dm = _host(values, [(nv, nv), (nv, nv, model.nq)], dtype, q)
    return m, jnp.einsum("...ijk,...k->...ij", dm, tangents[0])


def mass_matrix(model, q):
    """M(q), shape (..., nv, nv) (CRBA); its derivative from ∂M/∂q (nv ≤ 128)."""
    return _mass_matrix(model, q)


@partial(jax.custom_jvp, nondiff_argnums=(0,))
def _nle(model, q, qd):
    (q, qd), _, dtype = _check(model, [("q", "q", q), ("qd", "v", qd)])
    return _host(model.nonlinear_effects_batch, [(model.nv,)], dtype, q, qd)[0]


@_nle.defjvp
def _nle_jvp(model, primals, tangents):
    (q, qd), _, dtype = _check(model, [("q", "q", primals[0]), ("qd", "v", primals[1])])
    nv = model.nv

    def values(Q, QD):
        dq, dv = model.rnea_derivatives_batch(Q, QD, np.zeros_like(QD))
        return model.nonlinear_effects_batch(Q, QD), in_coordinates(model, Q, dq), dv

    h, jq, jv = _host(values, [(nv,), (nv, model.nq), (nv, nv)], dtype, q, qd)
    return h, _mv(jq, tangents[0]) + _mv(jv, tangents[1])


def nle(model, q, qd):
    """h(q, q̇) = C(q, q̇) q̇ + g(q), shape (..., nv)."""
    return _nle(model, q, qd)


@partial(jax.custom_jvp, nondiff_argnums=(0,))
def _gravity(model, q):
    (q,), _, dtype = _check(model, [("q", "q", q)])
    return _host(model.gravity_torques_batch, [(model.nv,)], dtype, q)[0]


@_gravity.defjvp
def _gravity_jvp(model, primals, tangents):
    (q,), _, dtype = _check(model, [("q", "q", primals[0])])
    nv = model.nv

    def values(Q):
        z = np.zeros((len(Q), nv))
        return model.gravity_torques_batch(Q), in_coordinates(model, Q, model.rnea_derivatives_batch(Q, z, z)[0])

    g, jq = _host(values, [(nv,), (nv, model.nq)], dtype, q)
    return g, _mv(jq, tangents[0])


def gravity_torque(model, q):
    """g(q), the generalized gravity, shape (..., nv)."""
    return _gravity(model, q)


@partial(jax.custom_jvp, nondiff_argnums=(0, 2))
def _frame_position(model, q, frame):
    (q,), _, dtype = _check(model, [("q", "q", q)])
    model.fk(model.neutral(), frame)  # an unknown frame raises here, not in the callback
    return _host(lambda Q: model.fk_batch(Q, frame)[:, :3, 3], [(3,)], dtype, q)[0]


@_frame_position.defjvp
def _frame_position_jvp(model, frame, primals, tangents):
    (q,), _, dtype = _check(model, [("q", "q", primals[0])])

    def values(Q):
        j = model.jacobian_batch(Q, frame, "world_aligned")[:, :3, :]
        return model.fk_batch(Q, frame)[:, :3, 3], in_coordinates(model, Q, j)

    p, jq = _host(values, [(3,), (3, model.nq)], dtype, q)
    return p, _mv(jq, tangents[0])


def frame_position(model, q, frame):
    """The world position of frame ``frame`` (a link or joint frame), shape (..., 3)."""
    if not isinstance(frame, str):
        raise TypeError(f"frame: expected a frame name (str), got {type(frame).__name__}")
    return _frame_position(model, q, frame)


@partial(jax.custom_jvp, nondiff_argnums=(0, 2))
def _frame_rotation(model, q, frame):
    (q,), _, dtype = _check(model, [("q", "q", q)])
    model.fk(model.neutral(), frame)  # an unknown frame raises here, not in the callback
    return _host(lambda Q: model.fk_batch(Q, frame)[:, :3, :3], [(3, 3)], dtype, q)[0]


# ε, the Levi-Civita symbol: (ω × R)ᵢⱼ = εᵢₐ_b ωₐ R_bj.
_EPS = np.zeros((3, 3, 3))
for _i, _a, _b in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _EPS[_i, _a, _b], _EPS[_i, _b, _a] = 1.0, -1.0


@_frame_rotation.defjvp
def _frame_rotation_jvp(model, frame, primals, tangents):
    (q,), _, dtype = _check(model, [("q", "q", primals[0])])

    def values(Q):
        # World-aligned angular rows ω_k: ∂R/∂δ_k = [ω_k]× R.
        j = model.jacobian_batch(Q, frame, "world_aligned")[:, 3:, :]
        return model.fk_batch(Q, frame)[:, :3, :3], in_coordinates(model, Q, j)

    r, jw = _host(values, [(3, 3), (3, model.nq)], dtype, q)
    omega = _mv(jw, tangents[0])
    return r, jnp.einsum("iab,...a,...bj->...ij", jnp.asarray(_EPS, dtype), omega, r)


def frame_rotation(model, q, frame):
    """The world rotation matrix of frame ``frame``, shape (..., 3, 3)."""
    if not isinstance(frame, str):
        raise TypeError(f"frame: expected a frame name (str), got {type(frame).__name__}")
    return _frame_rotation(model, q, frame)


@partial(jax.custom_jvp, nondiff_argnums=(0, 2, 3))
def _jacobian(model, q, frame, convention):
    (q,), _, dtype = _check(model, [("q", "q", q)])
    model.fk(model.neutral(), frame)  # an unknown frame raises here, not in the callback
    return _host(lambda Q: model.jacobian_batch(Q, frame, convention), [(6, model.nv)], dtype, q)[0]


@_jacobian.defjvp
def _jacobian_jvp(model, frame, convention, primals, tangents):
    (q,), _, dtype = _check(model, [("q", "q", primals[0])])
    nv = model.nv

    def values(Q):
        h = per_state(lambda x: model.kinematic_hessian(x, frame, convention), (6, nv, nv), Q)
        return model.jacobian_batch(Q, frame, convention), in_coordinates(model, Q, h)

    j, dj = _host(values, [(6, nv), (6, nv, model.nq)], dtype, q)
    return j, jnp.einsum("...rjk,...k->...rj", dj, tangents[0])


def jacobian(model, q, frame, convention="world_aligned"):
    """The geometric Jacobian of frame ``frame``, shape (..., 6, nv), rows [v; ω], in
    ``convention`` ("world", "local", "world_aligned"); its derivative from the kinematic
    Hessian."""
    if not isinstance(frame, str):
        raise TypeError(f"frame: expected a frame name (str), got {type(frame).__name__}")
    if convention not in ("world", "local", "world_aligned"):
        raise ValueError(f"convention: expected 'world', 'local' or 'world_aligned', got {convention!r}")
    return _jacobian(model, q, frame, convention)


@partial(jax.custom_jvp, nondiff_argnums=(0,))
def _torque_regressor(model, q, qd, qdd):
    (q, qd, qdd), _, dtype = _check(model, [("q", "q", q), ("qd", "v", qd), ("qdd", "v", qdd)])
    n = len(model.dynamic_parameters())

    def values(Q, QD, QDD):
        return per_state(model.torque_regressor, (model.nv, n), Q, QD, QDD)

    return _host(values, [(model.nv, n)], dtype, q, qd, qdd)[0]


@_torque_regressor.defjvp
def _torque_regressor_jvp(model, primals, tangents):
    (q, qd, qdd), _, dtype = _check(model, [("q", "q", primals[0]), ("qd", "v", primals[1]), ("qdd", "v", primals[2])])
    nv, n = model.nv, len(model.dynamic_parameters())

    def values(Q, QD, QDD):
        y = per_state(model.torque_regressor, (nv, n), Q, QD, QDD)
        dq, dv, da = per_state(model.torque_regressor_derivatives, [(nv, n, nv)] * 3, Q, QD, QDD)
        return y, in_coordinates(model, Q, dq), dv, da

    y, dq, dv, da = _host(values, [(nv, n), (nv, n, model.nq), (nv, n, nv), (nv, n, nv)], dtype, q, qd, qdd)
    e = jnp.einsum
    tq, tqd, tqdd = tangents
    return y, e("...ick,...k->...ic", dq, tq) + e("...ick,...k->...ic", dv, tqd) + e("...ick,...k->...ic", da, tqdd)


def torque_regressor(model, q, qd, qdd):
    """Y(q, q̇, q̈), shape (..., nv, 10·(nb − 1)): τ = Y π for π = ``model.dynamic_parameters()``;
    its derivative from ``Model.torque_regressor_derivatives``."""
    return _torque_regressor(model, q, qd, qdd)
