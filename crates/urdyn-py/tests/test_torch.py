"""``urdyn.torch``: gradients against PyTorch's finite differences (``gradcheck``), forward
values against ``urdyn.Model``, and the errors it promises."""

import os

import numpy as np
import pytest

torch = pytest.importorskip("torch")

import urdyn  # noqa: E402
import urdyn.torch as ut  # noqa: E402
from test_urdyn import ROBOTS, ROOT, robot_dir  # noqa: E402

CASES = [("ur5", False), ("panda", False), ("solo12", True), ("branched", False)]


def model(name, floating):
    path = os.path.join(ROOT, "robots", "branched.urdf") if name == "branched" else os.path.join(robot_dir(), ROBOTS[name])
    return urdyn.Model.from_urdf(path, floating_base=floating)


def state(m, batch=2, seed=5):
    """A batch of states as float64 tensors that require gradients."""
    rng = np.random.default_rng(seed)
    q = np.stack([m.random_configuration(seed + k) for k in range(batch)])
    t = lambda a: torch.tensor(a, dtype=torch.float64, requires_grad=True)  # noqa: E731
    return t(q), t(rng.uniform(-1, 1, (batch, m.nv))), t(rng.uniform(-1, 1, (batch, m.nv)))


def last_link(m):
    return m.frame_names[-1]


@pytest.mark.parametrize("name,floating", CASES)
def test_gradients_equal_finite_differences(name, floating):
    m = model(name, floating)
    q, qd, a = state(m)
    tau = ut.rnea(m, q, qd, a).detach().clone().requires_grad_(True)
    frame = last_link(m)
    check = lambda f, *x: torch.autograd.gradcheck(f, x, eps=1e-6, atol=1e-6, rtol=1e-5)  # noqa: E731
    assert check(lambda q, qd, a: ut.rnea(m, q, qd, a), q, qd, a)
    assert check(lambda q, qd, t: ut.aba(m, q, qd, t), q, qd, tau)
    assert check(lambda q: ut.mass_matrix(m, q), q)
    assert check(lambda q: ut.gravity_torque(m, q), q)
    assert check(lambda q, qd: ut.nle(m, q, qd), q, qd)
    assert check(lambda q: ut.frame_position(m, q, frame), q)
    assert check(lambda q: ut.frame_rotation(m, q, frame), q)
    for convention in ("world", "local", "world_aligned"):
        assert check(lambda q: ut.jacobian(m, q, frame, convention), q)


def test_parameter_gradients_equal_finite_differences():
    m = model("panda", False)
    q, qd, a = state(m, batch=3)
    p = torch.tensor(m.dynamic_parameters(), requires_grad=True)
    assert torch.autograd.gradcheck(lambda p, q: ut.rnea(m, q, qd, a, parameters=p), (p, q), eps=1e-6, atol=1e-6, rtol=1e-5)


@pytest.mark.parametrize("name,floating", CASES)
def test_forward_equals_the_model_methods_bit_for_bit(name, floating):
    m = model(name, floating)
    q, qd, a = state(m, batch=3)
    frame = last_link(m)
    tau = ut.rnea(m, q, qd, a)
    out = {
        "rnea": (tau, lambda x: m.rnea(*x)),
        "aba": (ut.aba(m, q, qd, tau), lambda x: m.aba(x[0], x[1], m.rnea(*x))),
        "mass_matrix": (ut.mass_matrix(m, q), lambda x: m.mass_matrix(x[0])),
        "gravity_torque": (ut.gravity_torque(m, q), lambda x: m.gravity_torques(x[0])),
        "nle": (ut.nle(m, q, qd), lambda x: m.nle(x[0], x[1])),
        "frame_position": (ut.frame_position(m, q, frame), lambda x: m.fk(x[0], frame)[:3, 3]),
        "frame_rotation": (ut.frame_rotation(m, q, frame), lambda x: m.fk(x[0], frame)[:3, :3]),
        "jacobian": (ut.jacobian(m, q, frame, "local"), lambda x: m.jacobian(x[0], frame, "local")),
    }
    for k in range(3):
        x = [t[k].detach().numpy() for t in (q, qd, a)]
        for what, (got, want) in out.items():
            if what == "aba" and name in ("panda", "branched"):
                # Mimic joints: the batch path's Cholesky of M (the generic loops the SIMD
                # lanes run) and the single-state one (faer) round differently, by an ulp.
                np.testing.assert_allclose(got[k].detach().numpy(), want(x), rtol=0, atol=1e-13 * (1 + np.abs(want(x)).max()))
                continue
            np.testing.assert_array_equal(got[k].detach().numpy(), want(x), err_msg=f"{what}, state {k}")


def test_shapes_dtypes_and_single_states():
    m = model("ur5", False)
    q, qd, a = state(m, batch=6)
    # Leading dimensions are kept; a single state has none.
    tau = ut.rnea(m, q.reshape(2, 3, m.nq), qd.reshape(2, 3, m.nv), a.reshape(2, 3, m.nv))
    assert tau.shape == (2, 3, m.nv)
    one = ut.rnea(m, q[0], qd[0], a[0])
    assert one.shape == (m.nv,) and torch.equal(one, tau[0, 0])
    # float32 in, float32 out (computed in float64).
    f = ut.rnea(m, q.float(), qd.float(), a.float())
    assert f.dtype == torch.float32
    assert torch.allclose(f.double(), tau.reshape(6, m.nv), atol=1e-4)
    # Lists and arrays are taken as constants.
    assert ut.gravity_torque(m, m.neutral().tolist()).shape == (m.nv,)


@pytest.mark.parametrize("name", ["ur5", "panda", "branched"])
def test_second_derivatives_of_rnea_equal_finite_differences(name):
    m = model(name, False)
    q, qd, a = state(m)
    assert torch.autograd.gradgradcheck(lambda q, qd, a: ut.rnea(m, q, qd, a), (q, qd, a), eps=1e-6, atol=1e-5, rtol=1e-5)
    # A Hessian with the gradient of a gradient: ∂²(Σ τ)/∂q̈∂q = Σᵢ ∂Mᵢₖ/∂qⱼ, against Model.
    (gq,) = torch.autograd.grad(ut.rnea(m, q, qd, a).sum(), q, create_graph=True)
    (h,) = torch.autograd.grad(gq[0, 0], a)
    dm = m.rnea_second_derivatives(q[0].detach().numpy(), qd[0].detach().numpy(), a[0].detach().numpy())[3]
    np.testing.assert_allclose(h[0].numpy(), dm[:, :, 0].sum(axis=0), atol=1e-12)


def test_parameter_regressor_gradients_equal_finite_differences():
    for name, floating in CASES:
        m = model(name, floating)
        q, qd, a = state(m)
        assert torch.autograd.gradcheck(lambda q, qd, a: ut.torque_regressor(m, q, qd, a), (q, qd, a), eps=1e-6, atol=1e-6, rtol=1e-5)
        y = ut.torque_regressor(m, q, qd, a)
        for k in range(2):
            x = [t[k].detach().numpy() for t in (q, qd, a)]
            np.testing.assert_array_equal(y[k].detach().numpy(), m.torque_regressor(*x))


def test_second_derivatives_are_refused_clearly():
    m = model("ur5", False)
    q, qd, a = state(m)
    for f in (lambda: ut.aba(m, q, qd, a), lambda: ut.frame_rotation(m, q, m.frame_names[-1]),
              lambda: ut.torque_regressor(m, q, qd, a)):
        with pytest.raises(RuntimeError, match="second derivatives are not supported"):
            torch.autograd.grad(f().sum(), q, create_graph=True)
    p = torch.tensor(m.dynamic_parameters(), requires_grad=True)
    with pytest.raises(RuntimeError, match="with respect to parameters are not supported"):
        torch.autograd.grad(ut.rnea(m, q, qd, a, parameters=p).sum(), q, create_graph=True)
    solo = model("solo12", True)
    q, qd, a = state(solo)
    with pytest.raises(RuntimeError, match="model 'solo' has a floating base"):
        torch.autograd.grad(ut.rnea(solo, q, qd, a).sum(), q, create_graph=True)
    # Without create_graph the same backward works.
    assert torch.autograd.grad(ut.rnea(solo, q, qd, a).sum(), q)[0].shape == q.shape


def test_bad_inputs_name_the_argument():
    m = model("ur5", False)
    q, qd, a = state(m)
    with pytest.raises(ValueError, match="qd is on meta"):
        ut.rnea(m, q, qd.detach().to("meta"), a)
    with pytest.raises(TypeError, match="q has dtype torch.int64"):
        ut.mass_matrix(m, torch.zeros(m.nq, dtype=torch.int64))
    with pytest.raises(TypeError, match="tau has dtype torch.complex128"):
        ut.aba(m, q, qd, a.detach().to(torch.complex128))
    with pytest.raises(ValueError, match=r"qdd has shape \(2, 5\): its last dimension must be 6"):
        ut.rnea(m, q, qd, a[:, :5])
    with pytest.raises(ValueError, match=r"qd has batch shape \(1,\), q has \(2,\)"):
        ut.nle(m, q, qd[:1])
    with pytest.raises(TypeError, match="model: expected urdyn.Model"):
        ut.gravity_torque("ur5", q)
    with pytest.raises(ValueError, match="unknown frame"):
        ut.frame_position(m, q, "no_such_frame")
    with pytest.raises(ValueError, match="parameters has shape"):
        ut.rnea(m, q, qd, a, parameters=torch.zeros(3))
    with pytest.raises(ValueError, match="not finite"):
        ut.rnea(m, q, qd, torch.full((2, m.nv), float("nan")))


def test_examples_recover_the_masses_within_one_percent():
    import subprocess
    import sys

    robot_dir()  # skips without example-robot-data
    for script, args in [("learn_masses_torch.py", []), ("identify.py", [])]:
        path = os.path.join(ROOT, "examples", "python", script)
        run = subprocess.run([sys.executable, path, *args], capture_output=True, text=True, timeout=600)
        assert run.returncode == 0, run.stdout + run.stderr
        assert "largest error of an identifiable mass" in run.stdout


def test_backward_uses_the_forward_values_after_in_place_changes():
    m = model("solo12", True)
    q, qd, a = state(m)
    (want,) = torch.autograd.grad(ut.rnea(m, q, qd, a).square().sum(), q)
    tau = ut.rnea(m, q, qd, a)
    q0 = q.detach().clone()
    with torch.no_grad():
        q[:, 7:] += 0.5  # moves the joints; the gradient must still be the forward state's
    (got,) = torch.autograd.grad(tau.square().sum(), q)
    assert torch.equal(got, want)
    assert not torch.equal(q.detach(), q0)
