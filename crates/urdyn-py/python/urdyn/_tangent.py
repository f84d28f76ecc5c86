"""What the autodiff front ends (``urdyn.torch``, ``urdyn.jax``) share: urdyn's tangent-space
derivatives as derivatives in q's coordinates, and single-state methods over a batch."""

import numpy as np


def per_state(f, shape, *rows):
    """``f`` applied to each row of ``rows`` (arrays of N rows), stacked: (N, *shape). When
    ``f`` returns a tuple, ``shape`` is a list of shapes and a list of stacked arrays comes
    back, one per element. N may be 0."""
    n = len(rows[0])
    out = [f(*x) for x in zip(*rows)]
    if isinstance(shape, list):
        return [np.stack([o[w] for o in out]) if n else np.zeros((0, *s)) for w, s in enumerate(shape)]
    return np.stack(out) if n else np.zeros((0, *shape))


def chart(model, Q):
    """``Model.chart_jacobian`` of every row of ``Q`` (N, nv, nq), or None when the chart is
    the identity for this model (revolute, prismatic and helical joints only: then nq = nv
    and the derivative along q ⊕ δ is the coordinate derivative)."""
    probe = model.chart_jacobian(model.random_configuration(7))
    if probe.shape[0] == probe.shape[1] and np.array_equal(probe, np.eye(model.nv)):
        return None
    return per_state(model.chart_jacobian, (model.nv, model.nq), Q)


def in_coordinates(model, Q, d):
    """Derivatives along q ⊕ δ, shape (N, …, nv), as derivatives with respect to the
    coordinates of q, (N, …, nq)."""
    t = chart(model, Q)
    return d if t is None else np.einsum("n...j,njk->n...k", d, t)
