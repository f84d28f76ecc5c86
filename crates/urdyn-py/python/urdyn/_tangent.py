"""From urdyn's tangent-space derivatives to derivatives in q's coordinates, for the autodiff
front ends (``urdyn.torch``, ``urdyn.jax``)."""

import numpy as np


def chart(model, Q):
    """``Model.chart_jacobian`` of every row of ``Q`` (N, nv, nq), or None when the chart is
    the identity for this model (revolute, prismatic and helical joints only: then nq = nv
    and the derivative along q ⊕ δ is the coordinate derivative)."""
    probe = model.chart_jacobian(model.random_configuration(7))
    if probe.shape[0] == probe.shape[1] and np.array_equal(probe, np.eye(model.nv)):
        return None
    return np.stack([model.chart_jacobian(q) for q in Q]) if len(Q) else np.zeros((0, model.nv, model.nq))


def in_coordinates(model, Q, d):
    """Derivatives along q ⊕ δ, shape (N, …, nv), as derivatives with respect to the
    coordinates of q, (N, …, nq)."""
    t = chart(model, Q)
    return d if t is None else np.einsum("n...j,njk->n...k", d, t)
