"""Hostile input through the Python package (issue "Hostile input, round 2"): no NaN/inf
result without an exception, no abort on huge models, no deadlock from a garbage-collector
re-entry, Ctrl-C honoured in long batches, and no silent conversion of bytes or complex
numbers."""

import gc
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import urdyn

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
ARM3 = os.path.join(ROOT, "robots", "planar_3r.urdf")


def long_arm(length):
    return f"""<robot name="long"><link name="base"/>
<link name="l1"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
<link name="l2"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="1" iyz="0" izz="0"/></inertial></link>
<joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="{length} 0 0"/><axis xyz="0 1 0"/></joint>
</robot>"""


def test_non_finite_results_raise_floating_point_error():
    m = urdyn.Model.from_urdf(ARM3)
    q, z = np.array([0.3, -0.5, 0.8]), np.zeros(3)
    big = np.full(3, 1e200)
    with pytest.raises(FloatingPointError, match="rnea"):
        m.rnea(q, big, z)
    with pytest.raises(FloatingPointError, match="nle"):
        m.nle(q, big)
    with pytest.raises(FloatingPointError, match="kinetic_energy"):
        m.kinetic_energy(q, big)
    with pytest.raises(FloatingPointError, match="aba"):
        m.aba(q, z, np.array([1e308, -1e308, 1e308]))
    g = urdyn.Model.from_urdf(ARM3, gravity=[0, 0, -1e308])
    with pytest.raises(FloatingPointError, match="gravity_torque"):
        g.gravity_torque(q)
    far = urdyn.Model.from_urdf_string(long_arm("1e160"))
    with pytest.raises(FloatingPointError, match="mass_matrix"):
        far.mass_matrix([0.1, 0.2])
    # Batches name the lowest failing row.
    n = 40000
    Q, QD, QDD = np.tile(q, (n, 1)), np.zeros((n, 3)), np.zeros((n, 3))
    QD[31000] = big
    QD[20001] = big
    with pytest.raises(FloatingPointError, match="state 20001"):
        m.rnea_batch(Q, QD, QDD)
    with pytest.raises(FloatingPointError, match="state 20001"):
        m.aba_batch(Q, QD, QDD)
    # A finite result is unchanged by the checks.
    assert np.all(np.isfinite(m.rnea_batch(Q[:10], np.zeros((10, 3)), QDD[:10])))


def test_bytes_complex_and_unaligned_inputs():
    m = urdyn.Model.from_urdf(ARM3)
    with pytest.raises(TypeError, match="bytes"):
        m.mass_matrix(b"abc")
    with pytest.raises(TypeError, match="str"):
        m.mass_matrix("abc")
    with pytest.raises(TypeError, match="complex"):
        m.mass_matrix(np.array([0.1, 0.2, 0.3 + 1j]))
    with pytest.raises(TypeError, match="complex"):
        m.mass_matrix([0.1, 0.2, 0.3 + 1j])
    with pytest.raises(TypeError, match="complex"):
        m.mass_matrix_batch(np.zeros((2, 3), complex))
    # An unaligned float64 array is read correctly (copied), not as "length 0".
    buf = np.zeros(3 * 8 + 1, np.uint8)
    q = np.frombuffer(buf.data, dtype=np.float64, count=3, offset=1)
    assert not q.flags.aligned
    q = q.copy() if q.flags.writeable is False and False else q
    ref = m.mass_matrix(np.zeros(3))
    np.testing.assert_array_equal(m.mass_matrix(q), ref)


def test_huge_models_raise_instead_of_aborting():
    # A 20 000-joint star loads (kinematics work at any size); dense methods raise MemoryError
    # naming the limit instead of aborting the interpreter.
    n = 20000
    parts = ['<robot name="star"><link name="base"/>']
    for i in range(n):
        parts.append(
            f'<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>'
            f'<joint name="j{i}" type="continuous"><parent link="base"/><child link="l{i}"/><origin xyz="{i * 1e-3} 0 0"/><axis xyz="0 1 0"/></joint>'
        )
    parts.append("</robot>")
    m = urdyn.Model.from_urdf_string("".join(parts))
    q = np.zeros(n)
    assert m.fk(q, "l7")[0, 3] == pytest.approx(7e-3)
    assert m.rnea(q, q, q).shape == (n,)
    with pytest.raises(MemoryError, match="5000"):
        m.mass_matrix(q)


def test_a_gc_reentry_does_not_deadlock():
    # A __del__ that calls the model while the garbage collector runs inside a result
    # allocation: run in a subprocess with a timeout so a deadlock fails instead of hanging.
    code = textwrap.dedent(
        f"""
        import gc, numpy as np, urdyn
        m = urdyn.Model.from_urdf({ARM3!r})
        class Trap:
            def __init__(self):
                self.me = self
            def __del__(self):
                m.mass_matrix([0.1, 0.2, 0.3])
        gc.set_threshold(1, 1, 1)
        for _ in range(2000):
            Trap()
            m.mass_matrix([0.3, -0.5, 0.8])
            m.rnea_derivatives([0.3, -0.5, 0.8], [0, 0, 0], [0, 0, 0])
        print("ok")
        """
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


@pytest.mark.parametrize("threshold", [1, 2, 3, 5, 8])
@pytest.mark.parametrize("kind", ["array", "list", "float32"])
def test_a_gc_reentry_of_any_state_method_does_not_deadlock(kind, threshold):
    """Every state method of the Model (found from its signatures: each whose arguments are
    among q, qd, qdd, tau, tau_bar), called from a fresh interpreter with NumPy arrays, lists
    or float32 arrays while code the garbage collector runs (a gc callback, as a ``__del__``
    would) calls them too, at every collection: inside the first calls (NumPy's one-time
    setup included) and inside result allocations. A wait on anything held by the interrupted
    call hangs the child, which the timeout turns into a failure. (The cause once: a
    once-cell of rust-numpy first filled inside a call, re-entered from that same fill.)"""
    # The methods are listed here, not in the child: reading every attribute of a Model there
    # would make NumPy's one-time setup happen before the garbage collector is provoked.
    import inspect

    probe = urdyn.Model.from_urdf(ARM3)
    calls = []
    for name in sorted(dir(probe)):
        f = getattr(probe, name)
        if name.startswith("_") or not callable(f) or name.endswith("_batch"):
            continue
        try:
            params = list(inspect.signature(f).parameters.values())
        except (TypeError, ValueError):
            continue
        needed = [p for p in params if p.default is inspect.Parameter.empty]
        if needed and all(p.name in ("q", "qd", "qdd", "tau", "tau_bar") for p in needed):
            calls.append((name, len(needed)))
    assert len(calls) >= 20, calls
    code = textwrap.dedent(
        f"""
        import gc, numpy as np, urdyn
        m = urdyn.Model.from_urdf({ARM3!r})
        kind = {kind!r}
        calls = {calls!r}
        def arg(i):
            a = np.array([0.3, -0.5, 0.8]) * (1 + 0.1 * i)
            if kind == "list":
                return a.tolist()
            return a.astype(np.float32) if kind == "float32" else a
        # The same arguments inside and outside the __del__ (a re-entered call borrows the
        # arrays the interrupted one holds), and fresh ones as well.
        shared = [arg(i) for i in range(4)]
        def args(n, fresh):
            return [arg(i) for i in range(n)] if fresh else shared[:n]
        # Code the collector runs (a __del__, a gc callback) calls urdyn at every collection,
        # wherever the interpreter is: inside the first borrow of an array (NumPy's one-time
        # setup imports a module, which allocates), inside result allocations, ...
        turn = [0]
        busy = [False]
        def reenter(phase, info):
            if phase != "start" or busy[0]:
                return
            busy[0] = True
            name, n = calls[turn[0] % len(calls)]
            turn[0] += 1
            try:
                getattr(m, name)(*args(n, turn[0] % 2))
            except (ValueError, ArithmeticError):
                pass
            finally:
                busy[0] = False
        # The very first call, with the collector counting from 0 and firing after
        # `threshold` allocations: over the thresholds, one collection lands inside the
        # allocations of NumPy's one-time setup (the test parameters cover them).
        first, first_args = getattr(m, calls[0][0]), shared[: calls[0][1]]
        gc.collect()
        gc.callbacks.append(reenter)
        gc.set_threshold({threshold}, 1, 1)
        first(*first_args)
        gc.set_threshold(1, 1, 1)
        for rep in range(4):
            for name, n in calls:
                try:
                    getattr(m, name)(*args(n, rep % 2))
                except (ValueError, ArithmeticError):
                    pass
        print("ok", len(calls))
        """
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("ok"), out.stdout


def test_ctrl_c_interrupts_a_long_batch():
    """Ctrl-C at any moment of a call — the first one too, which used to load NumPy's C API
    and panic when interrupted there — raises KeyboardInterrupt promptly, from inside the
    batch. The child repeats the call until interrupted, so a loaded machine that delivers
    the signal late cannot let it finish."""
    code = textwrap.dedent(
        f"""
        import numpy as np, urdyn, time
        m = urdyn.Model.from_urdf({ARM3!r})
        Q = np.zeros((2_000_000, 3))
        inside = False
        try:
            print("ready", flush=True)
            deadline = time.time() + 60
            while time.time() < deadline:
                inside = True
                m.aba_batch(Q, Q, Q)
                inside = False
            print("finished", time.time(), inside)
        except KeyboardInterrupt:
            print("interrupted", time.time(), inside)
        """
    )
    for delay in (0.0, 0.02, 0.5):
        p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        assert p.stdout.readline().strip() == "ready"
        threading.Event().wait(delay)
        sent = time.time()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
        assert "panicked" not in err and "PanicException" not in err, err
        word, at, inside = out.split()
        assert word == "interrupted", (delay, out, err)
        if delay >= 0.5:  # by then the child is in a call (the first ones test the loading)
            assert inside == "True", (delay, out)
        assert float(at) - sent < 5.0, (delay, out)


def test_derive_and_compare_have_the_cli_limit():
    parts = ['<robot name="chain"><link name="l0"/>']
    for i in range(1, 31):
        parts.append(
            f'<link name="l{i}"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0"/></inertial></link>'
            f'<joint name="j{i}" type="continuous"><parent link="l{i - 1}"/><child link="l{i}"/><origin xyz="0.2 0 0"/><axis xyz="0 1 0"/></joint>'
        )
    parts.append("</robot>")
    m = urdyn.Model.from_urdf_string("".join(parts))
    with pytest.raises(ValueError, match="at most 24"):
        urdyn.derive(m)
    with pytest.raises(ValueError, match="at most 24"):
        urdyn.compare(m)


def test_compare_fails_on_non_finite_values():
    far = urdyn.Model.from_urdf_string(long_arm("1e160"))
    r = urdyn.compare(far, states=3)
    assert not r["passed"]
    assert any(q["non_finite"] > 0 for q in r["quantities"])


MOBILE = """<robot name="mobile"><link name="world"/>
<link name="bx"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="by"><inertial><mass value="3"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<link name="a1"><inertial><origin xyz="0.3 0.1 0"/><mass value="1"/><inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.01"/></inertial></link>
<link name="a2"><inertial><origin xyz="0.2 0 0.1"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
<joint name="px" type="prismatic"><parent link="world"/><child link="bx"/><axis xyz="1 0 0"/><limit lower="-1e12" upper="1e12" effort="1" velocity="1"/></joint>
<joint name="py" type="prismatic"><parent link="bx"/><child link="by"/><axis xyz="0 1 0"/><limit lower="-1e12" upper="1e12" effort="1" velocity="1"/></joint>
<joint name="r1" type="continuous"><parent link="by"/><child link="a1"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/></joint>
<joint name="r2" type="continuous"><parent link="a1"/><child link="a2"/><origin xyz="0.6 0 0"/><axis xyz="0 1 0"/></joint>
</robot>"""


def test_a_mobile_base_far_out_has_the_dynamics_it_has_at_the_origin():
    m = urdyn.Model.from_urdf_string(MOBILE)
    qd, tau = np.array([0.1, 0.2, 0.3, 0.4]), np.array([1.0, 2.0, 3.0, 4.0])
    at = lambda y: np.array([0.3, y, 0.4, -0.7])
    for y in [1e6, 1e7]:
        np.testing.assert_array_equal(m.mass_matrix(at(y)), m.mass_matrix(at(0.0)))
        np.testing.assert_array_equal(m.coriolis(at(y), qd), m.coriolis(at(0.0), qd))
        np.testing.assert_array_equal(m.Minv(at(y)), m.Minv(at(0.0)))
        for a, b in zip(m.aba_derivatives(at(y), qd, tau), m.aba_derivatives(at(0.0), qd, tau)):
            np.testing.assert_array_equal(a, b)
        for a, b in zip(m.rnea_derivatives(at(y), qd, tau), m.rnea_derivatives(at(0.0), qd, tau)):
            np.testing.assert_array_equal(a, b)

