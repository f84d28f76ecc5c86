"""``Model.compile``: the generated C compiled and loaded, against the Model's own methods."""

import os

import numpy as np
import pytest

import urdyn
from test_urdyn import ROBOTS, ROOT, robot_dir

TIP_MASS = """<robot name="tip_mass">
  <link name="base"/><link name="upper"/>
  <link name="fore"><inertial><origin xyz="0.7 0 0"/><mass value="2"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow" type="continuous"><origin xyz="1 0 0"/><parent link="upper"/><child link="fore"/><axis xyz="0 0 1"/></joint>
</robot>"""


def close(got, want):
    got, want = np.asarray(got), np.asarray(want)
    assert got.shape == want.shape
    scale = max(np.abs(want).max(initial=0.0), 1.0)
    assert np.abs(got - want).max(initial=0.0) <= 1e-12 * scale


def states(m, n, seed=3):
    rng = np.random.default_rng(seed)
    for k in range(n):
        yield m.random_configuration(seed + k), rng.uniform(-1, 1, m.nv), rng.uniform(-1, 1, m.nv)


@pytest.mark.parametrize(
    "name,floating",
    [("branched", False), ("panda", False), ("solo12", True)],
)
def test_compiled_methods_equal_the_model_methods(tmp_path, name, floating):
    path = os.path.join(ROOT, "robots", "branched.urdf") if name == "branched" else os.path.join(robot_dir(), ROBOTS[name])
    m = urdyn.Model.from_urdf(path, floating_base=floating)
    c = m.compile(cache_dir=tmp_path, flags=["-O1"])
    assert set(c.algorithms) == {
        "rnea", "nle", "gravity", "crba", "aba", "minv", "rnea_derivatives", "aba_derivatives", "fk", "jacobian",
    }
    for q, v, a in states(m, 25):
        close(c.rnea(q, v, a), m.rnea(q, v, a))
        close(c.nle(q, v), m.nonlinear_effects(q, v))
        close(c.gravity_torques(q), m.gravity_torques(q))
        close(c.mass_matrix(q), m.mass_matrix(q))
        close(c.aba(q, v, a), m.forward_dynamics(q, v, a))
        close(c.Minv(q), m.Minv(q))
        for got, want in zip(c.rnea_derivatives(q, v, a), m.rnea_derivatives(q, v, a)):
            close(got, want)
        for got, want in zip(c.aba_derivatives(q, v, a), m.aba_derivatives(q, v, a)):
            close(got, want)
        for f in c.frames[:: max(1, len(c.frames) // 5)]:
            close(c.fk(q, f), m.fk(q, f))
            close(c.jacobian(q, f), m.jacobian(q, f))


def test_the_cache_is_reused_and_keyed_by_what_is_compiled(tmp_path):
    m = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "planar_3r.urdf"))
    a = m.compile(["rnea"], cache_dir=tmp_path)
    stamp = a.library.stat().st_mtime_ns
    b = urdyn.compile(m, ["rnea"], cache_dir=tmp_path)
    assert b.library == a.library and b.library.stat().st_mtime_ns == stamp
    other = m.compile(["rnea", "crba"], cache_dir=tmp_path)
    assert other.library != a.library
    heavier = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "planar_3r.urdf"), gravity=[0, 0, -1.62])
    assert heavier.compile(["rnea"], cache_dir=tmp_path).library != a.library
    # No temporary build directory is left behind.
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []


def test_bad_input_and_missing_pieces_raise(tmp_path):
    m = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "branched.urdf"), floating_base=True)
    c = m.compile(["rnea", "fk"], frames=[m.frame_names[1]], cache_dir=tmp_path)
    q = m.random_configuration(1)
    z = np.zeros(m.nv)
    with pytest.raises(ValueError, match=r"qd\[2\]"):
        bad = z.copy()
        bad[2] = np.nan
        c.rnea(q, bad, z)
    with pytest.raises(ValueError, match="quaternion"):
        c.rnea(q * 2.0, z, z)
    with pytest.raises(ValueError, match="shape"):
        c.rnea(q[:-1], z, z)
    with pytest.raises(AttributeError, match="was not compiled"):
        c.mass_matrix(q)
    with pytest.raises(ValueError, match="was not compiled"):
        c.fk(q, "no_such_frame")
    with pytest.raises(ValueError, match="unknown algorithm"):
        m.compile(["rnea", "fast"], cache_dir=tmp_path)
    with pytest.raises(ValueError, match="planar"):
        m.compile(["jacobian"], convention="planar", cache_dir=tmp_path)
    with pytest.raises(ValueError, match="fast-math"):
        m.compile(["rnea"], flags=["-O3", "-ffast-math"], cache_dir=tmp_path)
    with pytest.raises(ValueError, match="exceed the limit"):
        m.compile(["rnea"], max_ops=10, cache_dir=tmp_path)
    with pytest.raises(urdyn.CompilerNotFoundError):
        m.compile(["rnea"], compiler="/nonexistent/cc", cache_dir=tmp_path)


def test_singular_states_raise_singular_error(tmp_path):
    m = urdyn.Model.from_urdf_string(TIP_MASS)
    c = m.compile(["aba", "minv"], cache_dir=tmp_path)
    q, v, t = np.array([0.3, 0.0]), np.zeros(2), np.ones(2)
    with pytest.raises(urdyn.SingularError):
        m.forward_dynamics(q, v, t)
    with pytest.raises(urdyn.SingularError):
        c.aba(q, v, t)
    with pytest.raises(urdyn.SingularError):
        c.Minv(q)
    q[1] = 0.4
    close(c.aba(q, v, t), m.forward_dynamics(q, v, t))
