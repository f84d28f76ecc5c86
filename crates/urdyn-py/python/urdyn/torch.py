"""urdyn's dynamics as PyTorch autograd functions (optional: needs ``torch``).

::

    import torch, urdyn, urdyn.torch as ut
    m = urdyn.Model.from_urdf("panda.urdf")
    q = torch.tensor(m.random_configuration(1), requires_grad=True)
    tau = ut.rnea(m, q, torch.zeros(m.nv), torch.zeros(m.nv))   # shape (nv,)
    tau.square().sum().backward()                                 # q.grad, exact

Every function takes CPU tensors (or anything ``torch.as_tensor`` takes) whose last dimension
is nq (configurations) or nv (velocities, accelerations, torques); any leading dimensions are
a batch, the same on every argument, computed by urdyn's batch path (threads, SIMD lanes).
Values are computed in float64; float32 inputs give float32 results (computed in float64).

Gradients come from urdyn's analytical derivatives, never from finite differences:
for ``rnea``, ``nle`` and ``gravity_torque`` the vector–Jacobian products Gᵀ∂τ/∂q, Gᵀ∂τ/∂q̇
and M G in one O(n) pass per state (``Model.rnea_vjp_batch``, no nv × nv Jacobian formed);
∂q̈/∂q, ∂q̈/∂q̇ and M⁻¹ for ``aba``; ∂M/∂q for
``mass_matrix``; the frame Jacobian for ``frame_position`` and ``frame_rotation``, the
kinematic Hessian for ``jacobian``; the
joint-torque regressor for the inertial ``parameters`` of ``rnea``. Gradients with respect to
q are in q's own coordinates: urdyn's derivatives along q ⊕ δ times ``Model.chart_jacobian(q)``
(the identity for revolute and prismatic joints; for a quaternion, gradients orthogonal to
it, since its rotation does not depend on its norm).

Second derivatives (a backward with ``create_graph=True``: ``gradgradcheck``, Hessians,
gradient penalties) are supported for ``rnea`` with respect to q, q̇, q̈ on models whose
coordinates are their tangent space (revolute, prismatic and helical joints, mimic or not),
from ``Model.rnea_second_derivatives`` (∂²τ/∂q², ∂²τ/∂q̇², ∂²τ/∂q∂q̇, ∂M/∂q). Everywhere
else (the other functions, a floating base, the gradient with respect to ``parameters``) a
backward with ``create_graph=True`` raises ``RuntimeError`` naming the function. Tensors on
a GPU, integer, complex or boolean tensors, and shapes that do not match the model raise
``ValueError``/``TypeError`` naming the argument.
"""

from __future__ import annotations

import numpy as np
import torch

from . import Model
from ._tangent import chart, in_coordinates, per_state

__all__ = ["rnea", "aba", "mass_matrix", "gravity_torque", "nle", "frame_position", "frame_rotation", "jacobian",
           "torque_regressor"]

_FLOATS = (torch.float64, torch.float32)


def once_differentiable(backward):
    """A backward that refuses to be differentiated: with ``create_graph=True`` (grad mode
    on during backward) it raises at once, naming the function, instead of returning
    gradients without a graph."""

    def wrapped(ctx, *grads):
        if torch.is_grad_enabled():
            raise RuntimeError(
                f"urdyn.torch: second derivatives are not supported (backward of {ctx.name} with "
                "create_graph=True); rnea has them on models without a floating base or spherical joints")
        return backward(ctx, *grads)

    return wrapped


def _tensor(name, x, width, what):
    """`x` as a CPU float tensor whose last dimension is `width`, checked."""
    if not isinstance(x, torch.Tensor):
        try:
            x = torch.as_tensor(np.asarray(x, dtype=np.float64))
        except (TypeError, ValueError) as e:
            raise TypeError(f"{name}: not a tensor or array of numbers ({e})") from None
    if x.device.type != "cpu":
        raise ValueError(f"{name} is on {x.device}: urdyn.torch computes on the CPU (move it there with .cpu())")
    if x.dtype not in _FLOATS:
        raise TypeError(f"{name} has dtype {x.dtype}: urdyn.torch takes float64 or float32 tensors")
    if x.dim() == 0 or x.shape[-1] != width:
        raise ValueError(f"{name} has shape {tuple(x.shape)}: its last dimension must be {width} ({what})")
    return x


def _inputs(model, names_kinds, values):
    """Checked tensors; the common batch shape; the result dtype."""
    if not isinstance(model, Model):
        raise TypeError(f"model: expected urdyn.Model, got {type(model).__name__}")
    tensors = []
    for (name, kind), x in zip(names_kinds, values):
        width = model.nq if kind == "q" else model.nv
        tensors.append(_tensor(name, x, width, f"{'nq' if kind == 'q' else 'nv'} of model '{model.name}'"))
    lead = tensors[0].shape[:-1]
    for (name, _), t in zip(names_kinds[1:], tensors[1:]):
        if t.shape[:-1] != lead:
            raise ValueError(f"{name} has batch shape {tuple(t.shape[:-1])}, {names_kinds[0][0]} has {tuple(lead)}: they must be equal")
    dtype = torch.float32 if all(t.dtype == torch.float32 for t in tensors) else torch.float64
    return tensors, lead, dtype


def _rows(t, width):
    """A tensor as a new C-contiguous float64 (N, width) array: a copy, so that the backward
    uses the values of the forward even if the caller changes the tensor in place between."""
    return np.array(t.detach().to(torch.float64).reshape(-1, width).numpy(), dtype=np.float64, order="C", copy=True)


def _out(a, lead, dtype, *tail):
    return torch.from_numpy(np.ascontiguousarray(a)).reshape(*lead, *tail).to(dtype)


def _grad(a, like):
    return torch.from_numpy(np.ascontiguousarray(a)).reshape(like.shape).to(like.dtype)


class _Rnea(torch.autograd.Function):
    @staticmethod
    def forward(ctx, model, parameters, q, qd, qdd):
        (q, qd, qdd), lead, dtype = _inputs(model, [("q", "q"), ("qd", "v"), ("qdd", "v")], (q, qd, qdd))
        m = model if parameters is None else model.with_dynamic_parameters(parameters.detach().to(torch.float64).numpy())
        Q, QD, QDD = _rows(q, model.nq), _rows(qd, model.nv), _rows(qdd, model.nv)
        ctx.model, ctx.rows, ctx.name = m, (Q, QD, QDD), "rnea"
        ctx.shapes = (q, qd, qdd)
        ctx.parameters_dtype = parameters.dtype if parameters is not None else None
        ctx.save_for_backward(q, qd, qdd)
        return _out(m.rnea_batch(Q, QD, QDD), lead, dtype, model.nv)

    @staticmethod
    def backward(ctx, g):
        if torch.is_grad_enabled():
            return _Rnea.differentiable_backward(ctx, g)
        m, (Q, QD, QDD) = ctx.model, ctx.rows
        q, qd, qdd = ctx.shapes
        G = _rows(g, m.nv)
        need_p, need_q, need_qd, need_qdd = ctx.needs_input_grad[1:5]
        grads = [None, None, None, None, None]
        if need_q or need_qd or need_qdd:
            # Gᵀ ∂τ/∂q, Gᵀ ∂τ/∂q̇ and M G in one O(n) pass per state (no nv × nv Jacobian).
            gq, gv, ga = m.rnea_vjp_batch(Q, QD, QDD, G)
            if need_q:
                grads[2] = _grad(in_coordinates(m, Q, gq), q)
            if need_qd:
                grads[3] = _grad(gv, qd)
            if need_qdd:
                grads[4] = _grad(ga, qdd)
        if need_p:
            # τ = Y(q, q̇, q̈) π: ∂/∂π of Σ gᵀτ is Σ Yᵀg.
            grad_p = np.zeros(len(m.dynamic_parameters()))
            for n in range(len(Q)):
                grad_p += m.torque_regressor(Q[n], QD[n], QDD[n]).T @ G[n]
            grads[1] = torch.from_numpy(grad_p).to(ctx.parameters_dtype)
        return tuple(grads)

    @staticmethod
    def differentiable_backward(ctx, g):
        """The backward as differentiable operations (``create_graph=True``): Gᵀ ∂τ/∂q and
        Gᵀ ∂τ/∂q̇ from ``_RneaJacobians``, M G from ``mass_matrix``, whose own backwards use
        the second-order derivatives. The inputs are the saved tensors, so their in-place
        changes since the forward raise (PyTorch's version check) instead of being ignored."""
        m = ctx.model
        if chart(m, ctx.rows[0][:1]) is not None:
            raise RuntimeError(
                "urdyn.torch: second derivatives of rnea (create_graph=True) are supported on models whose "
                f"coordinates are their tangent space; model '{m.name}' has a floating base or spherical joints")
        if ctx.needs_input_grad[1]:
            raise RuntimeError(
                "urdyn.torch: second derivatives of rnea with respect to parameters are not supported "
                "(backward with create_graph=True while parameters requires grad)")
        q, qd, qdd = ctx.saved_tensors
        dq, dv = _RneaJacobians.apply(m, q, qd, qdd)
        g64 = g.to(torch.float64)
        need_q, need_qd, need_qdd = ctx.needs_input_grad[2:5]
        return (
            None,
            None,
            torch.einsum("...i,...ij->...j", g64, dq).to(q.dtype) if need_q else None,
            torch.einsum("...i,...ij->...j", g64, dv).to(qd.dtype) if need_qd else None,
            torch.einsum("...ij,...j->...i", mass_matrix(m, q).to(torch.float64), g64).to(qdd.dtype) if need_qdd else None,
        )


class _RneaJacobians(torch.autograd.Function):
    """(∂τ/∂q, ∂τ/∂q̇) of RNEA, each (..., nv, nv), for models whose chart is the identity;
    the backward from ``Model.rnea_second_derivatives``."""

    @staticmethod
    def forward(ctx, model, q, qd, qdd):
        (q, qd, qdd), lead, _ = _inputs(model, [("q", "q"), ("qd", "v"), ("qdd", "v")], (q, qd, qdd))
        Q, QD, QDD = _rows(q, model.nq), _rows(qd, model.nv), _rows(qdd, model.nv)
        ctx.model, ctx.rows, ctx.shapes, ctx.name = model, (Q, QD, QDD), (q, qd, qdd), "rnea's derivatives"
        dq, dv = model.rnea_derivatives_batch(Q, QD, QDD)
        nv = model.nv
        return _out(dq, lead, torch.float64, nv, nv), _out(dv, lead, torch.float64, nv, nv)

    @staticmethod
    @once_differentiable
    def backward(ctx, gq, gv):
        m, (Q, QD, QDD) = ctx.model, ctx.rows
        nv = m.nv
        GQ = np.ascontiguousarray(gq.detach().to(torch.float64).reshape(-1, nv, nv).numpy())
        GV = np.ascontiguousarray(gv.detach().to(torch.float64).reshape(-1, nv, nv).numpy())
        def one(gq, gv, q, qd, qdd):
            # [i, j, k]: ∂²τᵢ/∂qⱼ∂qₖ, ∂²τᵢ/∂q̇ⱼ∂q̇ₖ, ∂²τᵢ/∂qⱼ∂q̇ₖ, ∂Mᵢⱼ/∂qₖ.
            d2q, d2v, dqdv, dm = m.rnea_second_derivatives(q, qd, qdd)
            # ∂(∂τᵢ/∂qⱼ)/∂q̈ₖ = ∂Mᵢₖ/∂qⱼ; ∂τ/∂q̇ does not depend on q̈.
            return (np.einsum("ij,ijk->k", gq, d2q) + np.einsum("ij,ikj->k", gv, dqdv),
                    np.einsum("ij,ijk->k", gq, dqdv) + np.einsum("ij,ijk->k", gv, d2v),
                    np.einsum("ij,ikj->k", gq, dm))

        out = per_state(one, [(nv,)] * 3, GQ, GV, Q, QD, QDD)
        q, qd, qdd = ctx.shapes
        return None, _grad(out[0], q), _grad(out[1], qd), _grad(out[2], qdd)


def rnea(model, q, qd, qdd, parameters=None):
    """τ = M(q) q̈ + C(q, q̇) q̇ + g(q) (RNEA), shape (..., nv). Twice differentiable in
    q, q̇, q̈ on models without a floating base or spherical joints (see the module notes).

    ``parameters``: optional inertial parameters (a tensor of length 10·(nb − 1), the layout of
    ``Model.dynamic_parameters()``) used instead of the model's; its gradient is Σ Yᵀ ∂L/∂τ
    (Y the joint-torque regressor), so masses and inertias can be learned by gradient descent.
    """
    if parameters is not None:
        n = len(model.dynamic_parameters())
        parameters = _tensor("parameters", parameters, n, f"10·(nb − 1) of model '{model.name}'")
        if parameters.dim() != 1:
            raise ValueError(f"parameters has shape {tuple(parameters.shape)}: expected ({n},), one set for the whole batch")
    return _Rnea.apply(model, parameters, q, qd, qdd)


class _Aba(torch.autograd.Function):
    @staticmethod
    def forward(ctx, model, q, qd, tau):
        (q, qd, tau), lead, dtype = _inputs(model, [("q", "q"), ("qd", "v"), ("tau", "v")], (q, qd, tau))
        Q, QD, T = _rows(q, model.nq), _rows(qd, model.nv), _rows(tau, model.nv)
        ctx.model, ctx.rows, ctx.shapes, ctx.name = model, (Q, QD, T), (q, qd, tau), "aba"
        return _out(model.aba_batch(Q, QD, T), lead, dtype, model.nv)

    @staticmethod
    @once_differentiable
    def backward(ctx, g):
        m, (Q, QD, T) = ctx.model, ctx.rows
        q, qd, tau = ctx.shapes
        G = _rows(g, m.nv)
        dq, dv, minv = m.aba_derivatives_batch(Q, QD, T)
        need_q, need_qd, need_tau = ctx.needs_input_grad[1:4]
        return (
            None,
            _grad(in_coordinates(m, Q, np.einsum("ni,nij->nj", G, dq)), q) if need_q else None,
            _grad(np.einsum("ni,nij->nj", G, dv), qd) if need_qd else None,
            _grad(np.einsum("ni,nij->nj", G, minv), tau) if need_tau else None,
        )


def aba(model, q, qd, tau):
    """q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)) (ABA; CRBA + Cholesky for mimic models), (..., nv).
    Raises ``urdyn.SingularError`` where M is singular."""
    return _Aba.apply(model, q, qd, tau)


class _MassMatrix(torch.autograd.Function):
    @staticmethod
    def forward(ctx, model, q):
        (q,), lead, dtype = _inputs(model, [("q", "q")], (q,))
        Q = _rows(q, model.nq)
        ctx.model, ctx.rows, ctx.shape, ctx.name = model, Q, q, "mass_matrix"
        return _out(model.mass_matrix_batch(Q), lead, dtype, model.nv, model.nv)

    @staticmethod
    @once_differentiable
    def backward(ctx, g):
        m, Q = ctx.model, ctx.rows
        G = np.ascontiguousarray(g.detach().to(torch.float64).reshape(-1, m.nv, m.nv).numpy())
        zero = np.zeros(m.nv)
        # ∂M_ij/∂q_k: the fourth of RNEA's second-order derivatives (at any q̇, q̈).
        tangent = per_state(lambda g, x: np.einsum("ij,ijk->k", g, m.rnea_second_derivatives(x, zero, zero)[3]), (m.nv,), G, Q)
        return None, _grad(in_coordinates(m, Q, tangent), ctx.shape)


def mass_matrix(model, q):
    """M(q), shape (..., nv, nv) (CRBA). Its gradient uses ∂M/∂q from
    ``Model.rnea_second_derivatives`` (models with nv ≤ 128)."""
    return _MassMatrix.apply(model, q)


class _Bias(torch.autograd.Function):
    """g(q) (qd None) or h(q, q̇) = C(q, q̇) q̇ + g(q)."""

    @staticmethod
    def forward(ctx, model, q, qd):
        kinds = [("q", "q")] + ([("qd", "v")] if qd is not None else [])
        ts, lead, dtype = _inputs(model, kinds, (q,) + ((qd,) if qd is not None else ()))
        Q = _rows(ts[0], model.nq)
        QD = _rows(ts[1], model.nv) if qd is not None else np.zeros((len(Q), model.nv))
        ctx.model, ctx.rows, ctx.shapes, ctx.has_qd = model, (Q, QD), ts, qd is not None
        ctx.name = "nle" if qd is not None else "gravity_torque"
        out = model.nonlinear_effects_batch(Q, QD) if qd is not None else model.gravity_torques_batch(Q)
        return _out(out, lead, dtype, model.nv)

    @staticmethod
    @once_differentiable
    def backward(ctx, g):
        m, (Q, QD) = ctx.model, ctx.rows
        G = _rows(g, m.nv)
        # h = RNEA(q, q̇, 0) and g = RNEA(q, 0, 0): their vector–Jacobian products, O(n) per state.
        gq, gv, _ = m.rnea_vjp_batch(Q, QD, np.zeros_like(QD), G)
        grad_q = _grad(in_coordinates(m, Q, gq), ctx.shapes[0]) if ctx.needs_input_grad[1] else None
        grad_qd = _grad(gv, ctx.shapes[1]) if ctx.has_qd and ctx.needs_input_grad[2] else None
        return None, grad_q, grad_qd


def gravity_torque(model, q):
    """g(q), the generalized gravity, shape (..., nv)."""
    return _Bias.apply(model, q, None)


def nle(model, q, qd):
    """h(q, q̇) = C(q, q̇) q̇ + g(q), the nonlinear effects, shape (..., nv)."""
    return _Bias.apply(model, q, qd)


class _Frame(torch.autograd.Function):
    @staticmethod
    def forward(ctx, model, q, frame, rotation):
        (q,), lead, dtype = _inputs(model, [("q", "q")], (q,))
        if not isinstance(frame, str):
            raise TypeError(f"frame: expected a frame name (str), got {type(frame).__name__}")
        Q = _rows(q, model.nq)
        x = model.fk_batch(Q, frame)
        ctx.model, ctx.rows, ctx.shape, ctx.frame, ctx.rotation = model, Q, q, frame, rotation
        ctx.name = "frame_rotation" if rotation else "frame_position"
        if rotation:
            ctx.save_for_backward(torch.from_numpy(np.ascontiguousarray(x[:, :3, :3])))
            return _out(x[:, :3, :3], lead, dtype, 3, 3)
        return _out(x[:, :3, 3], lead, dtype, 3)

    @staticmethod
    @once_differentiable
    def backward(ctx, g):
        m, Q = ctx.model, ctx.rows
        # The world-aligned Jacobian: linear rows ∂p/∂δ, angular rows ω_k with ∂R/∂δ_k = [ω_k]× R.
        j = m.jacobian_batch(Q, ctx.frame, "world_aligned")
        if ctx.rotation:
            (r,) = ctx.saved_tensors
            G = np.ascontiguousarray(g.detach().to(torch.float64).reshape(-1, 3, 3).numpy())
            # Σ_ij G_ij ([ω]× R)_ij = ω · (Σ_j r_j × g_j), r_j, g_j the columns of R and G.
            axial = np.cross(r.numpy(), G, axisa=1, axisb=1, axisc=1).sum(axis=2)
            tangent = np.einsum("nc,nck->nk", axial, j[:, 3:, :])
        else:
            tangent = np.einsum("nc,nck->nk", _rows(g, 3), j[:, :3, :])
        return None, _grad(in_coordinates(m, Q, tangent), ctx.shape), None, None


def frame_position(model, q, frame):
    """The world position of frame ``frame`` (a link or joint frame), shape (..., 3)."""
    return _Frame.apply(model, q, frame, False)


def frame_rotation(model, q, frame):
    """The world rotation matrix of frame ``frame``, shape (..., 3, 3)."""
    return _Frame.apply(model, q, frame, True)


class _Jacobian(torch.autograd.Function):
    @staticmethod
    def forward(ctx, model, q, frame, convention):
        (q,), lead, dtype = _inputs(model, [("q", "q")], (q,))
        if not isinstance(frame, str):
            raise TypeError(f"frame: expected a frame name (str), got {type(frame).__name__}")
        if convention not in ("world", "local", "world_aligned"):
            raise ValueError(f"convention: expected 'world', 'local' or 'world_aligned', got {convention!r}")
        Q = _rows(q, model.nq)
        ctx.model, ctx.rows, ctx.shape, ctx.frame, ctx.convention = model, Q, q, frame, convention
        ctx.name = "jacobian"
        return _out(model.jacobian_batch(Q, frame, convention), lead, dtype, 6, model.nv)

    @staticmethod
    @once_differentiable
    def backward(ctx, g):
        m, Q = ctx.model, ctx.rows
        G = np.ascontiguousarray(g.detach().to(torch.float64).reshape(-1, 6, m.nv).numpy())
        # ∂J[r, j]/∂δ_k: the kinematic Hessian, state by state.
        tangent = per_state(lambda g, x: np.einsum("rj,rjk->k", g, m.kinematic_hessian(x, ctx.frame, ctx.convention)), (m.nv,), G, Q)
        return None, _grad(in_coordinates(m, Q, tangent), ctx.shape), None, None


def jacobian(model, q, frame, convention="world_aligned"):
    """The geometric Jacobian of frame ``frame``, shape (..., 6, nv), rows [v; ω], in
    ``convention`` ("world", "local", "world_aligned"); its gradient from the kinematic Hessian
    (``Model.kinematic_hessian``)."""
    return _Jacobian.apply(model, q, frame, convention)


class _Regressor(torch.autograd.Function):
    @staticmethod
    def forward(ctx, model, q, qd, qdd):
        (q, qd, qdd), lead, dtype = _inputs(model, [("q", "q"), ("qd", "v"), ("qdd", "v")], (q, qd, qdd))
        Q, QD, QDD = _rows(q, model.nq), _rows(qd, model.nv), _rows(qdd, model.nv)
        ctx.model, ctx.rows, ctx.shapes, ctx.name = model, (Q, QD, QDD), (q, qd, qdd), "torque_regressor"
        n = len(model.dynamic_parameters())
        return _out(per_state(model.torque_regressor, (model.nv, n), Q, QD, QDD), lead, dtype, model.nv, n)

    @staticmethod
    @once_differentiable
    def backward(ctx, g):
        m, (Q, QD, QDD) = ctx.model, ctx.rows
        n = len(m.dynamic_parameters())
        G = np.ascontiguousarray(g.detach().to(torch.float64).reshape(-1, m.nv, n).numpy())
        out = per_state(lambda g, *x: [np.einsum("ic,ick->k", g, d) for d in m.torque_regressor_derivatives(*x)],
                        [(m.nv,)] * 3, G, Q, QD, QDD)
        q, qd, qdd = ctx.shapes
        need = ctx.needs_input_grad[1:4]
        return (
            None,
            _grad(in_coordinates(m, Q, out[0]), q) if need[0] else None,
            _grad(out[1], qd) if need[1] else None,
            _grad(out[2], qdd) if need[2] else None,
        )


def torque_regressor(model, q, qd, qdd):
    """Y(q, q̇, q̈), shape (..., nv, 10·(nb − 1)): τ = Y π for π = ``model.dynamic_parameters()``
    (linear in the inertial parameters, for identification). Its gradient comes from
    ``Model.torque_regressor_derivatives`` (dual numbers through the regressor)."""
    return _Regressor.apply(model, q, qd, qdd)
