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


ARM = os.path.join(ROOT, "robots", "planar_3r.urdf")


def _entry(tmp_path, m, algorithms=("rnea",)):
    """The cache entry directory and library of compiling ``m`` into ``tmp_path``."""
    c = m.compile(list(algorithms), cache_dir=tmp_path)
    return c.library.parent, c.library


def test_a_cache_others_can_write_is_never_loaded(tmp_path):
    """A library is loaded only from a cache only its user can write: a group- or
    world-writable root or entry, an entry or library that is a symbolic link, or a library
    owned by someone else are refused before anything is loaded."""
    m = urdyn.Model.from_urdf(ARM)
    entry, library = _entry(tmp_path, m)
    for path in (tmp_path, entry):
        for mode in (0o770, 0o777):
            os.chmod(path, mode)
            with pytest.raises(urdyn.UnsafeCacheError, match="writable by others"):
                m.compile(["rnea"], cache_dir=tmp_path)
            os.chmod(path, 0o700)
    os.chmod(library, 0o766)
    with pytest.raises(urdyn.UnsafeCacheError, match="mode 766"):
        m.compile(["rnea"], cache_dir=tmp_path)
    os.chmod(library, 0o700)
    # A library planted elsewhere and linked in, or an entry that is a link.
    elsewhere = tmp_path.parent / (tmp_path.name + "-elsewhere")
    elsewhere.mkdir(mode=0o700)
    os.rename(library, elsewhere / library.name)
    os.symlink(elsewhere / library.name, library)
    with pytest.raises(urdyn.UnsafeCacheError, match="symbolic link"):
        m.compile(["rnea"], cache_dir=tmp_path)
    os.unlink(library)
    os.rename(elsewhere / library.name, library)
    os.rename(entry, elsewhere / "entry")
    os.symlink(elsewhere / "entry", entry)
    with pytest.raises(urdyn.UnsafeCacheError, match="symbolic link"):
        m.compile(["rnea"], cache_dir=tmp_path)
    os.unlink(entry)
    os.rename(elsewhere / "entry", entry)
    link_root = tmp_path.parent / (tmp_path.name + "-link")
    os.symlink(tmp_path, link_root)
    with pytest.raises(urdyn.UnsafeCacheError, match="symbolic link"):
        m.compile(["rnea"], cache_dir=link_root)
    if os.getuid() == 0:  # root can give the library to another user
        os.chown(library, 65534, 65534)
        with pytest.raises(urdyn.UnsafeCacheError, match="owned by uid 65534"):
            m.compile(["rnea"], cache_dir=tmp_path)
        os.chown(library, 0, 0)
    # Put right, it loads again, and computes.
    c = m.compile(["rnea"], cache_dir=tmp_path)
    q = np.array([0.1, 0.2, 0.3])
    close(c.rnea(q, q, q), m.rnea(q, q, q))


def test_a_world_writable_folder_above_the_cache_is_refused(tmp_path):
    shared = tmp_path / "shared"
    shared.mkdir()
    os.chmod(shared, 0o777)  # no sticky bit: anyone could rename the cache away
    m = urdyn.Model.from_urdf(ARM)
    with pytest.raises(urdyn.UnsafeCacheError, match="sticky"):
        m.compile(["rnea"], cache_dir=shared / "cache")
    os.chmod(shared, 0o1777)  # as /tmp: fine
    m.compile(["rnea"], cache_dir=shared / "cache")
    assert (os.stat(shared / "cache").st_mode & 0o777) == 0o700


@pytest.mark.parametrize(
    "flag",
    ["-ffast-math", "-Ofast", "-ffinite-math-only", "-fno-honor-nans", "-fno-honor-infinities",
     "-funsafe-math-optimizations", "-fassociative-math", "-ffp-model=fast"],
)
def test_flags_that_assume_finite_math_are_refused(tmp_path, flag):
    m = urdyn.Model.from_urdf(ARM)
    with pytest.raises(ValueError, match="flags"):
        m.compile(["rnea"], flags=["-O2", flag], cache_dir=tmp_path)


def test_a_library_that_does_not_refuse_nan_is_not_returned(tmp_path):
    # Flags no list foresees that remove the NaN test: the self-test after loading sees it.
    header = tmp_path / "nonan.h"
    header.write_text("#include <math.h>\n#undef isfinite\n#define isfinite(x) 1\n")
    cache = tmp_path / "cache"
    m = urdyn.Model.from_urdf(ARM)
    with pytest.raises(RuntimeError, match="did not refuse a NaN"):
        m.compile(["rnea"], flags=["-O2", "-include", str(header)], cache_dir=cache)


def test_the_compiler_is_what_was_asked_or_an_error(tmp_path, monkeypatch):
    import shutil

    m = urdyn.Model.from_urdf(ARM)
    monkeypatch.setenv("CC", "/nonexistent/gcc")
    with pytest.raises(urdyn.CompilerNotFoundError, match=r"\$CC names '/nonexistent/gcc'"):
        m.compile(["rnea"], cache_dir=tmp_path)
    monkeypatch.setenv("CC", "no-such-wrapper gcc")
    with pytest.raises(urdyn.CompilerNotFoundError, match="no-such-wrapper"):
        m.compile(["rnea"], cache_dir=tmp_path)
    # A command line works: the program and its arguments.
    cc = shutil.which("cc") or shutil.which("gcc")
    monkeypatch.setenv("CC", f"{cc} -DURDYN_TEST_WRAPPER=1")
    c = m.compile(["rnea"], cache_dir=tmp_path)
    q = np.array([0.1, 0.2, 0.3])
    close(c.rnea(q, q, q), m.rnea(q, q, q))
    with pytest.raises(urdyn.CompilerNotFoundError, match="compiler="):
        m.compile(["rnea"], compiler="", cache_dir=tmp_path)


SAME_NAMES = """<robot name="same">
  <link name="base"/>
  <link name="j2"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tip"><inertial><origin xyz="0.3 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="j2"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/></joint>
  <joint name="j2" type="continuous"><origin xyz="1 0 0" rpy="0.3 0 0"/><parent link="j2"/><child link="tip"/><axis xyz="0 1 0"/></joint>
</robot>"""


def test_a_name_shared_by_a_link_and_a_joint_means_the_same_frame_everywhere(tmp_path):
    m = urdyn.Model.from_urdf_string(SAME_NAMES)
    c = m.compile(["fk", "jacobian"], cache_dir=tmp_path)
    q = np.array([0.4, -0.7])
    for name in ("j2", "j1", "tip", "base"):
        close(c.fk(q, name), m.fk(q, name))
        close(c.jacobian(q, name), m.jacobian(q, name))
    # Two compiled frames are called j2 (the link's and the joint's) and they differ, so a
    # lookup that took the other one would fail above.
    every = c._call("fk", q)[0]
    both = [every[k] for k, n in enumerate(c.frames) if n == "j2"]
    assert len(both) == 2 and np.abs(both[0] - both[1]).max() > 1e-3


def test_a_huge_robot_name_compiles(tmp_path):
    m = urdyn.Model.from_urdf_string(SAME_NAMES.replace('name="same"', 'name="' + "x" * 100_000 + '"'))
    c = m.compile(["rnea"], cache_dir=tmp_path)
    assert len(c.library.name) < 80 and len(c.library.parent.name) < 100
    q = np.array([0.4, -0.7])
    close(c.rnea(q, q, q), m.rnea(q, q, q))
