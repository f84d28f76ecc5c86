"""``urdyn.jax``: derivatives against JAX's numerical check (forward and reverse mode), values
under ``jit`` and ``vmap`` against ``urdyn.Model``, and the errors."""

import numpy as np
import pytest

jax = pytest.importorskip("jax")
jax.config.update("jax_enable_x64", True)

import jax.numpy as jnp  # noqa: E402
from jax.test_util import check_grads  # noqa: E402

import urdyn.jax as uj  # noqa: E402
from test_torch import CASES, last_link, model  # noqa: E402


def state(m, batch=2, seed=5):
    rng = np.random.default_rng(seed)
    q = np.stack([m.random_configuration(seed + k) for k in range(batch)])
    return jnp.asarray(q), jnp.asarray(rng.uniform(-1, 1, (batch, m.nv))), jnp.asarray(rng.uniform(-1, 1, (batch, m.nv)))


@pytest.mark.parametrize("name,floating", CASES)
def test_derivatives_equal_numerical_ones(name, floating):
    m = model(name, floating)
    q, qd, a = state(m)
    tau = uj.rnea(m, q, qd, a)
    frame = last_link(m)
    check = lambda f, *x: check_grads(f, x, order=1, modes=("fwd", "rev"), eps=1e-6, atol=1e-5, rtol=1e-5)  # noqa: E731
    check(lambda q, qd, a: uj.rnea(m, q, qd, a), q, qd, a)
    check(lambda q, qd, t: uj.aba(m, q, qd, t), q, qd, tau)
    check(lambda q: uj.mass_matrix(m, q), q)
    check(lambda q: uj.gravity_torque(m, q), q)
    check(lambda q, qd: uj.nle(m, q, qd), q, qd)
    check(lambda q: uj.frame_position(m, q, frame), q)
    check(lambda q: uj.frame_rotation(m, q, frame), q)
    check(lambda q, qd, a: uj.torque_regressor(m, q, qd, a), q, qd, a)
    check(lambda q: uj.jacobian(m, q, frame, "world"), q)


@pytest.mark.parametrize("name", ["ur5", "panda", "branched"])
def test_second_derivatives_of_rnea_equal_numerical_ones(name):
    m = model(name, False)
    q, qd, a = state(m)
    check_grads(lambda q, qd, a: uj.rnea(m, q, qd, a), (q, qd, a), order=2, modes=("fwd", "rev"), eps=1e-6, atol=1e-5, rtol=1e-5)
    # jax.hessian under jit: ∂²τ₀/∂q² against Model.rnea_second_derivatives.
    h = jax.jit(jax.hessian(lambda q: uj.rnea(m, q, qd[0], a[0])[0]))(q[0])
    d2q = m.rnea_second_derivatives(np.asarray(q[0]), np.asarray(qd[0]), np.asarray(a[0]))[0]
    np.testing.assert_allclose(np.asarray(h), d2q[0], atol=1e-12)


def test_second_derivatives_are_refused_on_a_floating_base():
    m = model("solo12", True)
    q, qd, a = state(m)
    with pytest.raises(NotImplementedError, match="model 'solo' has a floating base"):
        jax.hessian(lambda q: uj.rnea(m, q, qd[0], a[0]).sum())(q[0])


def test_jit_and_vmap_give_the_model_values_bit_for_bit():
    m = model("panda", False)
    q, qd, a = state(m, batch=4)
    f = jax.jit(lambda q, qd, a: uj.rnea(m, q, qd, a))
    batched = jax.vmap(lambda q, qd, a: uj.rnea(m, q, qd, a))(q, qd, a)
    grad = jax.jit(jax.grad(lambda q: uj.rnea(m, q, qd[0], a[0]).sum()))(q[0])
    for k in range(4):
        want = m.rnea(np.asarray(q[k]), np.asarray(qd[k]), np.asarray(a[k]))
        np.testing.assert_array_equal(np.asarray(f(q, qd, a)[k]), want)
        np.testing.assert_array_equal(np.asarray(batched[k]), want)
    dq, _ = m.rnea_derivatives(np.asarray(q[0]), np.asarray(qd[0]), np.asarray(a[0]))
    np.testing.assert_allclose(np.asarray(grad), dq.sum(axis=0), atol=1e-10)


def test_bad_inputs_name_the_argument():
    m = model("ur5", False)
    q, qd, a = state(m)
    with pytest.raises(ValueError, match=r"qdd has shape \(2, 5\)"):
        uj.rnea(m, q, qd, a[:, :5])
    with pytest.raises(TypeError, match="q has dtype int"):
        uj.mass_matrix(m, jnp.zeros(m.nq, dtype=jnp.int32))
    with pytest.raises(ValueError, match=r"qd has batch shape \(1,\), q has \(2,\)"):
        uj.nle(m, q, qd[:1])
    with pytest.raises(ValueError, match="unknown frame"):
        uj.frame_position(m, q, "no_such_frame")
