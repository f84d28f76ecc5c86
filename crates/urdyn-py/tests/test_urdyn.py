"""urdyn's Python package against Pinocchio (pip `pin`, the version the differential test
pins) on example-robot-data robots, fixed base and free-flyer, and its own contracts: batch =
loop, exceptions, pickling, lists accepted, closed forms, the Dask example."""

import glob
import os
import pickle
import subprocess
import sys

import numpy as np
import pytest

import urdyn

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
ROBOTS = {
    "ur5": "ur_description/urdf/ur5_robot.urdf",
    "panda": "panda_description/urdf/panda.urdf",
    "solo12": "solo_description/robots/solo12.urdf",
    "talos": "talos_data/robots/talos_full_v2.urdf",
}
ATOL, RTOL = 1e-9, 1e-8


def robot_dir():
    import pinocchio  # noqa: F401  (installs the cmeel prefix)

    for site in sys.path:
        cands = glob.glob(os.path.join(site, "cmeel.prefix", "share", "example-robot-data", "robots"))
        if cands:
            return cands[0]
    pytest.skip("example-robot-data is not installed")


def close(got, ref, what):
    got, ref = np.asarray(got, float), np.asarray(ref, float)
    assert got.shape == ref.shape, f"{what}: shape {got.shape} vs {ref.shape}"
    scale = ATOL + RTOL * max(1.0, float(np.max(np.abs(ref))) if ref.size else 0.0)
    err = float(np.max(np.abs(got - ref))) if ref.size else 0.0
    assert err <= scale * 10, f"{what}: off by {err:.3e} (scale {scale:.1e})"


class Pair:
    """A urdyn model and the Pinocchio model of the same URDF, with the maps between their
    coordinate orders (urdyn: depth-first, siblings by joint name; one angle per continuous
    joint where Pinocchio keeps (cos, sin))."""

    def __init__(self, path, floating):
        import pinocchio as pin

        self.pin = pin
        self.m = urdyn.Model.from_urdf(path, floating_base=floating, mimic="independent")
        self.pm = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(path)
        self.pd = self.pm.createData()
        assert self.m.nv == self.pm.nv
        ids = {self.pm.names[i]: i for i in range(1, self.pm.njoints)}
        self.blocks = []
        uq = uv = 0
        for name in self.m.joint_names:
            j = self.pm.joints[ids[name]]
            kind = {(7, 6): "free", (2, 1): "unbounded", (1, 1): "plain"}[(j.nq, j.nv)]
            bq, bv = {"free": (7, 6), "unbounded": (1, 1), "plain": (1, 1)}[kind]
            self.blocks.append((uq, uv, bq, bv, j.idx_q, j.idx_v, kind))
            uq, uv = uq + bq, uv + bv
        self.P = np.zeros(self.m.nv, dtype=int)
        for u_q, u_v, bq, bv, p_q, p_v, kind in self.blocks:
            self.P[u_v:u_v + bv] = np.arange(p_v, p_v + bv)

    def pin_q(self, q):
        out = np.zeros(self.pm.nq)
        for u_q, u_v, bq, bv, p_q, p_v, kind in self.blocks:
            if kind == "unbounded":
                out[p_q], out[p_q + 1] = np.cos(q[u_q]), np.sin(q[u_q])
            else:
                out[p_q:p_q + bq] = q[u_q:u_q + bq]
        return out

    def urdyn_q(self, pq):
        out = np.zeros(self.m.nq)
        for u_q, u_v, bq, bv, p_q, p_v, kind in self.blocks:
            if kind == "unbounded":
                out[u_q] = np.arctan2(pq[p_q + 1], pq[p_q])
            else:
                out[u_q:u_q + bq] = pq[p_q:p_q + bq]
        return out

    def integrate(self, q, dv):
        """q ⊕ dv (urdyn's coordinates) through Pinocchio's integrate."""
        return self.urdyn_q(self.pin.integrate(self.pm, self.pin_q(q), self.pin_v(dv)))

    def pin_v(self, v):
        out = np.zeros(self.pm.nv)
        out[self.P] = v
        return out

    def vec(self, x):
        return np.asarray(x)[self.P]

    def mat(self, x):
        return np.asarray(x)[np.ix_(self.P, self.P)]

    def cols(self, x):
        return np.asarray(x)[:, self.P]


def pairs():
    out = []
    for name in ["ur5", "panda", "solo12"]:
        for floating in [False, True]:
            out.append(pytest.param(name, floating, id=f"{name}-{'ff' if floating else 'fixed'}"))
    return out


@pytest.mark.parametrize("name,floating", pairs())
def test_every_method_against_pinocchio(name, floating):
    pr = Pair(os.path.join(robot_dir(), ROBOTS[name]), floating)
    pin, pm, pd, m = pr.pin, pr.pm, pr.pd, pr.m
    rng = np.random.default_rng(7)
    for seed in range(3):
        q = m.random_configuration(seed)
        qd, qdd, tau = rng.normal(size=(3, m.nv))
        pq, pv, pa, pt = pr.pin_q(q), pr.pin_v(qd), pr.pin_v(qdd), pr.pin_v(tau)
        M = pin.crba(pm, pd, pq)
        M = np.triu(M) + np.triu(M, 1).T
        close(m.mass_matrix(q), pr.mat(M), "M")
        close(m.coriolis_matrix(q, qd), pr.mat(pin.computeCoriolisMatrix(pm, pd, pq, pv)), "C")
        close(m.gravity_torques(q), pr.vec(pin.computeGeneralizedGravity(pm, pd, pq)), "g")
        close(m.nonlinear_effects(q, qd), pr.vec(pin.nonLinearEffects(pm, pd, pq, pv)), "h")
        close(m.rnea(q, qd, qdd), pr.vec(pin.rnea(pm, pd, pq, pv, pa)), "rnea")
        close(m.forward_dynamics(q, qd, tau), pr.vec(pin.aba(pm, pd, pq, pv, pt)), "forward dynamics")
        # The aliases are the same methods under the old names.
        for alias, name, args in (("coriolis", "coriolis_matrix", (q, qd)), ("gravity_torque", "gravity_torques", (q,)),
                                  ("nle", "nonlinear_effects", (q, qd)), ("aba", "forward_dynamics", (q, qd, tau))):
            np.testing.assert_array_equal(getattr(m, alias)(*args), getattr(m, name)(*args))
        close(m.kinetic_energy(q, qd), pin.computeKineticEnergy(pm, pd, pq, pv), "T")
        close(m.potential_energy(q), pin.computePotentialEnergy(pm, pd, pq), "V")
        dq, dv, _ = pin.computeRNEADerivatives(pm, pd, pq, pv, pa)
        ud, uv = m.rnea_derivatives(q, qd, qdd)
        close(ud, pr.mat(dq), "dtau_dq")
        close(uv, pr.mat(dv), "dtau_dqd")
        close(m.dtau_dq(q, qd, qdd), pr.mat(dq), "dtau_dq method")
        close(m.dtau_dqd(q, qd, qdd), pr.mat(dv), "dtau_dqd method")
        close(m.gravity_derivatives(q), pr.mat(pin.computeGeneralizedGravityDerivatives(pm, pd, pq)), "dg_dq")
        aq, av, minv = pin.computeABADerivatives(pm, pd, pq, pv, pt)
        minv = np.triu(minv) + np.triu(minv, 1).T
        gq, gv, gm = m.aba_derivatives(q, qd, tau)
        close(gq, pr.mat(aq), "dqdd_dq")
        close(gv, pr.mat(av), "dqdd_dqd")
        close(gm, pr.mat(minv), "Minv (aba_derivatives)")
        close(m.dqdd_dq(q, qd, tau), pr.mat(aq), "dqdd_dq method")
        close(m.dqdd_dqd(q, qd, tau), pr.mat(av), "dqdd_dqd method")
        close(m.Minv(q), pr.mat(minv), "Minv")
        close(m.com(q), pin.centerOfMass(pm, pd, pq), "com")
        close(m.J_com(q), pr.cols(pin.jacobianCenterOfMass(pm, pd, pq)), "J_com")
        Ag = pin.ccrba(pm, pd, pq, pv)
        close(m.Ag(q), pr.cols(Ag), "Ag")
        close(m.hg(q, qd), np.concatenate([pd.hg.linear, pd.hg.angular]), "hg")
        pin.computeJointJacobians(pm, pd, pq)
        pin.updateFramePlacements(pm, pd)
        # Frame velocity / acceleration at (q, qd, qdd) and J̇ at (q, qd), Pinocchio's getters.
        pdm = pm.createData()
        pin.forwardKinematics(pm, pdm, pq, pv, pa)
        pin.computeJointJacobiansTimeVariation(pm, pdm, pq, pv)
        pin.updateFramePlacements(pm, pdm)
        for frame in m.frame_names[-3:]:
            if not pm.existFrame(frame):
                continue
            fid = pm.getFrameId(frame, pin.BODY) if pm.existFrame(frame, pin.BODY) else pm.getFrameId(frame)
            X = m.fk(q, frame)
            close(X[:3, :3], pd.oMf[fid].rotation, "fk.R")
            close(X[:3, 3], pd.oMf[fid].translation, "fk.p")
            close(X[3], [0, 0, 0, 1], "fk last row")
            for conv, ref in (("world", pin.WORLD), ("local", pin.LOCAL), ("world_aligned", pin.LOCAL_WORLD_ALIGNED)):
                J = m.jacobian(q, frame, convention=conv)
                close(J, pr.cols(pin.getFrameJacobian(pm, pd, fid, ref)), f"J {conv}")
                close(m.frame_velocity(q, qd, frame, convention=conv), J @ qd, f"frame velocity {conv}")
                v6 = pin.getFrameVelocity(pm, pdm, fid, ref)
                close(m.frame_velocity(q, qd, frame, convention=conv), np.concatenate([v6.linear, v6.angular]), f"v {conv}")
                a6 = pin.getFrameAcceleration(pm, pdm, fid, ref)
                close(m.frame_acceleration(q, qd, qdd, frame, convention=conv), np.concatenate([a6.linear, a6.angular]), f"a {conv}")
                jd = pin.getFrameJacobianTimeVariation(pm, pdm, fid, ref)
                close(m.frame_jacobian_time_variation(q, qd, frame, convention=conv), pr.cols(jd), f"Jdot {conv}")
                c6 = pin.getFrameClassicalAcceleration(pm, pdm, fid, ref)
                close(m.frame_classical_acceleration(q, qd, qdd, frame, convention=conv),
                      np.concatenate([c6.linear, c6.angular]), f"classical a {conv}")


@pytest.mark.parametrize("name,floating", pairs())
def test_regressor_hessians_and_second_order_against_pinocchio(name, floating):
    pr = Pair(os.path.join(robot_dir(), ROBOTS[name]), floating)
    pin, pm, pd, m = pr.pin, pr.pm, pr.pd, pr.m
    rng = np.random.default_rng(11)
    # urdyn's parameter blocks are its bodies, in coordinate order here (one joint each).
    ids = {pm.names[i]: i for i in range(1, pm.njoints)}
    cols = np.concatenate([np.arange(10 * (ids[n] - 1), 10 * ids[n]) for n in m.joint_names])
    pi = m.dynamic_parameters()
    ref_pi = np.concatenate([pm.inertias[i].toDynamicParameters() for i in range(1, pm.njoints)])
    close(pi, ref_pi[cols], "dynamic parameters")
    q = m.random_configuration(3)
    qd, qdd = rng.normal(size=(2, m.nv))
    pq, pv, pa = pr.pin_q(q), pr.pin_v(qd), pr.pin_v(qdd)
    Y = m.torque_regressor(q, qd, qdd)
    close(Y, np.asarray(pin.computeJointTorqueRegressor(pm, pd, pq, pv, pa))[np.ix_(pr.P, cols)], "Y")
    close(Y @ pi, m.rnea(q, qd, qdd), "Y pi = tau")
    close(m.kinetic_energy_regressor(q, qd) @ pi, m.kinetic_energy(q, qd), "Y_T pi = T")
    close(m.potential_energy_regressor(q) @ pi, m.potential_energy(q), "Y_V pi = V")
    # Kinematic Hessians of joint frames (a joint's frame is its child link's in urdyn).
    pin.computeJointKinematicHessians(pm, pd, pq)
    for jid in (pm.njoints - 1, max(1, pm.njoints // 2)):
        child = next(f.name for f in pm.frames if f.parentJoint == jid and f.type == pin.BODY and f.placement.isIdentity())
        for conv, ref in (("world", pin.WORLD), ("local", pin.LOCAL), ("world_aligned", pin.LOCAL_WORLD_ALIGNED)):
            # Pinocchio 4.1's binding hands the memory of its column-major Eigen::Tensor
            # H(r, j, k) to numpy as if it were row-major (with the right shape): read it back
            # in column-major order (checked against finite differences of getJointJacobian).
            H = np.asarray(pin.getJointKinematicHessian(pm, pd, jid, ref))
            H = H.flatten(order="C").reshape(H.shape, order="F")
            close(m.kinematic_hessian(q, child, convention=conv), H[:, pr.P][:, :, pr.P], f"kinematic Hessian {conv}")
    # Second order against finite differences of the analytical first derivatives.
    d2q, d2v, dqv, dmq = m.rnea_second_derivatives(q, qd, qdd)
    assert d2q.shape == (m.nv, m.nv, m.nv)
    h = 1e-6
    for k in range(m.nv):
        e = np.zeros(m.nv)
        e[k] = h
        qp, qm = pr.integrate(q, e), pr.integrate(q, -e)
        dp, vp = m.rnea_derivatives(qp, qd, qdd)
        dm_, vm_ = m.rnea_derivatives(qm, qd, qdd)
        close(d2q[:, :, k], (dp - dm_) / (2 * h), f"d2tau_dq2[:, :, {k}]")
        close(dqv[:, k, :], (vp - vm_) / (2 * h), f"d2tau_dqdqd[:, {k}, :]")
        close(dmq[:, :, k], (m.mass_matrix(qp) - m.mass_matrix(qm)) / (2 * h), f"dM_dq[:, :, {k}]")
        _, vp = m.rnea_derivatives(q, qd + e, qdd)
        _, vm_ = m.rnea_derivatives(q, qd - e, qdd)
        close(d2v[:, :, k], (vp - vm_) / (2 * h), f"d2tau_dqd2[:, :, {k}]")


@pytest.mark.parametrize("floating", [False, True])
def test_with_dynamic_parameters_changes_the_dynamics_and_pickles(floating):
    # branched.urdf has a mimic joint; τ = Y(q, qd, qdd) π with Y of the original model.
    m = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "branched.urdf"), floating_base=floating)
    rng = np.random.default_rng(5)
    q = m.random_configuration(3)
    qd, qdd = rng.uniform(-1, 1, m.nv), rng.uniform(-1, 1, m.nv)
    pi = m.dynamic_parameters()
    pi2 = pi * rng.uniform(0.5, 2.0, pi.size)
    m2 = m.with_dynamic_parameters(pi2)
    tau2 = m2.rnea(q, qd, qdd)
    close(tau2, m.torque_regressor(q, qd, qdd) @ pi2, "rnea with the new parameters")
    assert np.array_equal(m2.dynamic_parameters(), pi2)
    close(m.rnea(q, qd, qdd), m.torque_regressor(q, qd, qdd) @ pi, "the original is unchanged")
    assert not np.allclose(tau2, m.rnea(q, qd, qdd))
    back = pickle.loads(pickle.dumps(m2))
    assert np.array_equal(back.rnea(q, qd, qdd), tau2)
    with pytest.raises(ValueError, match="length"):
        m.with_dynamic_parameters(pi[:-1])
    with pytest.raises(ValueError):
        m.with_dynamic_parameters(np.where(np.arange(pi.size) == 3, np.nan, pi))
    bad = pi.copy()
    bad[10] = -1.0  # the second body's mass
    with pytest.raises(ValueError, match="mass"):
        m.with_dynamic_parameters(bad)


def test_float32_inputs_compute_in_float32():
    m = urdyn.Model.from_urdf(os.path.join(robot_dir(), ROBOTS["panda"]))
    q = m.random_configuration(1)
    rng = np.random.default_rng(2)
    qd, qdd = rng.normal(size=(2, m.nv))
    c = lambda x: np.asarray(x, dtype=np.float32)  # noqa: E731
    for name, args in (("rnea", (q, qd, qdd)), ("mass_matrix", (q,)), ("gravity_torques", (q,)),
                       ("forward_dynamics", (q, qd, qdd)), ("coriolis_matrix", (q, qd))):
        got = getattr(m, name)(*map(c, args))
        ref = getattr(m, name)(*args)
        assert got.dtype == np.float32, name
        assert np.max(np.abs(got - ref)) <= 1e-3 * (1 + np.max(np.abs(ref))), name
    assert isinstance(m.kinetic_energy(c(q), c(qd)), float)
    # Mixed dtypes compute in float64.
    assert m.rnea(c(q), qd, qdd).dtype == np.float64
    with pytest.raises(ValueError):
        m.rnea(c(q[:-1]), c(qd), c(qdd))


@pytest.mark.parametrize("name,floating", pairs())
def test_integrate_difference_and_chart_against_pinocchio(name, floating):
    """integrate/difference are Pinocchio's; chart_jacobian is the coordinate derivative of
    difference (central differences) and maps Pinocchio's tangent map back to the identity."""
    pr = Pair(os.path.join(robot_dir(), ROBOTS[name]), floating)
    pin, pm, m = pr.pin, pr.pm, pr.m
    rng = np.random.default_rng(11)
    for seed in range(5):
        q0, q1 = m.random_configuration(seed), m.random_configuration(seed + 100)
        v = rng.uniform(-1, 1, m.nv)
        close(m.integrate(q0, v), pr.integrate(q0, v), "integrate")
        close(m.integrate(q0, v, 0.25), pr.integrate(q0, 0.25 * v), "integrate dt")
        close(m.difference(q0, q1), pr.vec(pin.difference(pm, pr.pin_q(q0), pr.pin_q(q1))), "difference")
        close(m.difference(q0, m.integrate(q0, 0.1 * v)), 0.1 * v, "difference of integrate")
        t = m.chart_jacobian(q0)
        fd = np.stack([(m.difference(q0, q0 + 1e-6 * e) - m.difference(q0, q0 - 1e-6 * e)) / 2e-6 for e in np.eye(m.nq)], axis=1)
        np.testing.assert_allclose(t, fd, atol=1e-8)
        # q̇ = rate(q) v: the chart of q̇ is v again.
        qdot = np.array([(a - b) / 2e-7 for a, b in zip(m.integrate(q0, v, 1e-7), m.integrate(q0, v, -1e-7))])
        np.testing.assert_allclose(t @ qdot, v, atol=1e-6)
    with pytest.raises(ValueError, match="dt must be finite"):
        m.integrate(m.neutral(), np.zeros(m.nv), float("nan"))
    with pytest.raises(ValueError, match="q1"):
        m.difference(m.neutral(), np.zeros(m.nq + 1))


@pytest.mark.parametrize("name,floating", pairs())
def test_configurations_against_pinocchio(name, floating):
    """neutral is Pinocchio's neutral; random_configuration has unit quaternions and stays in
    position_limits, which are Pinocchio's limits for the bounded joints."""
    pr = Pair(os.path.join(robot_dir(), ROBOTS[name]), floating)
    pin, pm, m = pr.pin, pr.pm, pr.m
    np.testing.assert_allclose(pr.pin_q(m.neutral()), pin.neutral(pm), atol=1e-15)
    lo, hi = m.position_limits
    for u_q, u_v, bq, bv, p_q, p_v, kind in pr.blocks:
        if kind == "plain":
            assert lo[u_q] == pm.lowerPositionLimit[p_q] and hi[u_q] == pm.upperPositionLimit[p_q]
    for seed in range(50):
        q = m.random_configuration(seed)
        assert np.all(q >= lo) and np.all(q <= hi), seed
        for u_q, u_v, bq, bv, p_q, p_v, kind in pr.blocks:
            if kind == "free":
                assert abs(np.linalg.norm(q[u_q + 3:u_q + 7]) - 1.0) < 1e-14
    assert not np.array_equal(m.random_configuration(1), m.random_configuration(2))
    np.testing.assert_array_equal(m.random_configuration(3), m.random_configuration(3))


def test_batches_equal_loops():
    m = urdyn.Model.from_urdf(os.path.join(robot_dir(), ROBOTS["panda"]), floating_base=True)
    rng = np.random.default_rng(3)
    n = 257
    Q = np.stack([m.random_configuration(k) for k in range(n)])
    QD, QDD = rng.normal(size=(2, n, m.nv))
    T = m.rnea_batch(Q, QD, QDD)
    assert T.shape == (n, m.nv)
    for k in range(0, n, 17):
        np.testing.assert_array_equal(T[k], m.rnea(Q[k], QD[k], QDD[k]))
    A = m.aba_batch(Q, QD, T)
    np.testing.assert_allclose(A, QDD, rtol=1e-8, atol=1e-8)
    for k in range(0, n, 31):
        # panda's fingers are a mimic pair: forward dynamics by CRBA and a Cholesky factor,
        # which the single-state path hands to faer and the batch's lanes compute in plain
        # loops (another rounding): equal to 1e-13 of the scale, not bit for bit.
        one = m.aba(Q[k], QD[k], T[k])
        assert np.abs(A[k] - one).max() <= 1e-13 * (1 + np.abs(one).max())
    MM = m.mass_matrix_batch(Q[:20])
    assert MM.shape == (20, m.nv, m.nv)
    for k in range(20):
        np.testing.assert_array_equal(MM[k], m.mass_matrix(Q[k]))
    # Lists and non-contiguous arrays are accepted: a strided column, a Fortran-order batch.
    np.testing.assert_array_equal(m.rnea_batch(Q[:3].tolist(), QD[:3].tolist(), QDD[:3].tolist()), T[:3])
    strided = np.zeros((m.nv, 2))
    strided[:, 0] = QD[0]
    assert not strided[:, 0].flags.c_contiguous
    np.testing.assert_array_equal(m.rnea(list(Q[0]), strided[:, 0], QDD[0]), T[0])
    np.testing.assert_array_equal(m.rnea_batch(np.asfortranarray(Q[:5]), QD[:5], QDD[:5]), T[:5])
    empty = m.rnea_batch(np.zeros((0, m.nq)), np.zeros((0, m.nv)), np.zeros((0, m.nv)))
    assert empty.shape == (0, m.nv)


def test_exceptions():
    with pytest.raises(urdyn.UrdfError) as e:
        urdyn.Model.from_urdf_string('<robot name="r">\n  <link name="a"/>\n  <joint name="j" type="revolute"><parent link="a"/><child link="missing"/></joint>\n</robot>')
    assert e.value.line == 3 and e.value.column is not None
    with pytest.raises(FileNotFoundError) as missing:
        urdyn.Model.from_urdf("/nonexistent/robot.urdf")
    assert missing.value.filename == "/nonexistent/robot.urdf"
    m = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "planar_2r.urdf"))
    with pytest.raises(ValueError, match="q has length 3, expected 2"):
        m.mass_matrix([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"qd\[1\] is not finite"):
        m.rnea([0, 0], [0, float("nan")], [0, 0])
    with pytest.raises(ValueError, match="qd has shape"):
        m.rnea_batch(np.zeros((4, 2)), np.zeros((4, 3)), np.zeros((4, 2)))
    with pytest.raises(ValueError, match="qdd has 3 rows, q has 4"):
        m.rnea_batch(np.zeros((4, 2)), np.zeros((4, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="unknown frame"):
        m.fk([0, 0], "nope")
    with pytest.raises(ValueError, match="convention"):
        m.jacobian([0, 0], "tool", convention="body")
    with pytest.raises(ValueError, match="mimic"):
        urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "planar_2r.urdf"), mimic="sometimes")
    massless_leaf = '<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>'
    s = urdyn.Model.from_urdf_string(massless_leaf)
    with pytest.raises(urdyn.SingularError) as singular:
        s.aba([0.0], [0.0], [1.0])
    assert singular.value.joint == "j" and singular.value.pivot == 0.0 and singular.value.row is None
    with pytest.raises(urdyn.SingularError) as singular:
        s.aba_batch([[0.0], [0.0], [0.0]], [[0.0]] * 3, [[1.0]] * 3)
    assert singular.value.joint == "j" and singular.value.row == 0
    with pytest.raises(ValueError, match="convention"):
        s.frame_velocity([0.0], [0.0], "b", convention="planar")
    with pytest.raises(ValueError, match="zero total mass"):
        s.com([0.0])
    with pytest.raises(ValueError, match="not planar"):
        urdyn.derive(urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "branched.urdf"), floating_base=True))


def test_pickle_round_trip():
    for floating, mimic, gravity in [(False, "follow", None), (True, "independent", [0.1, -9.0, 0.2])]:
        m = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "branched.urdf"), floating_base=floating, mimic=mimic, gravity=gravity)
        m2 = pickle.loads(pickle.dumps(m))
        assert repr(m2) == repr(m) and m2.joint_names == m.joint_names
        np.testing.assert_array_equal(m2.gravity, m.gravity)
        q = m.random_configuration(5)
        v = np.linspace(-1, 1, m.nv)
        np.testing.assert_array_equal(m2.rnea(q, v, v), m.rnea(q, v, v))


def test_closed_forms_and_repr():
    m = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "planar_2r.urdf"))
    assert repr(m) == "Model('planar_2r', nq=2, nv=2, floating_base=False, mimic='follow')"
    cf = urdyn.derive(m, symbolic=True)
    assert "M11" in cf.text and "\\begin{align*}" in cf.latex
    c = urdyn.compare(m, states=5)
    assert c["passed"] and {q["name"] for q in c["quantities"]} >= {"M", "C", "g", "qdd"}
    J = m.jacobian([0.3, -0.4], "tool", convention="planar")
    assert J.shape == (3, 2)
    assert m.Ag([0.3, -0.4]).shape == (6, 2) and m.J_com([0.3, -0.4]).shape == (3, 2)
    assert urdyn.Model.__doc__ and "Picklable" in urdyn.Model.__doc__
    assert "(nv, nv)" in urdyn.Model.mass_matrix.__doc__


def test_closed_form_as_code_and_sympy_against_the_recursive_algorithms():
    """urdyn.derive(model).emit("python") and .to_sympy() give the cart-pendulums' M, C, g of
    the recursive algorithms (checked here against Pinocchio's crba/Coriolis/gravity)."""
    import importlib.util
    import tempfile

    import pinocchio as pin

    path = os.path.join(ROOT, "tests", "fixtures", "planar", "cart_pendulums.urdf")
    m = urdyn.Model.from_urdf(path)
    pm = pin.buildModelFromUrdf(path)
    pd = pm.createData()
    rng = np.random.default_rng(4)
    for symbolic in (False, True):
        cf = urdyn.derive(m, symbolic=symbolic)
        assert cf.symbolic == symbolic
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "cf.py")
            with open(f, "w") as out:
                out.write(cf.emit("python"))
            spec = importlib.util.spec_from_file_location("cf", f)
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
        for _ in range(5):
            q = rng.uniform(-np.pi, np.pi, 3)
            v = rng.uniform(-2, 2, 3)
            qp = np.array([q[0], np.cos(q[1]), np.sin(q[1]), np.cos(q[2]), np.sin(q[2])])
            M = pin.crba(pm, pd, qp)
            M = np.triu(M) + np.triu(M, 1).T
            np.testing.assert_allclose(mod.mass_matrix(q), M, rtol=1e-12, atol=1e-14)
            np.testing.assert_allclose(mod.coriolis(q, v), pin.computeCoriolisMatrix(pm, pd, qp, v), rtol=1e-12, atol=1e-14)
            np.testing.assert_allclose(mod.gravity(q), pin.computeGeneralizedGravity(pm, pd, qp), rtol=1e-12, atol=1e-14)
    for lang in ("rust", "c", "json"):
        assert "mass_matrix" in cf.emit(lang)
    with pytest.raises(ValueError, match="fortran"):
        cf.emit("fortran")
    with pytest.raises(KeyError, match="nowhere"):
        cf.emit("python", frame="nowhere")
    assert "front_tip" in cf.emit("python", frame="front_tip")
    assert cf.render(latex=True).startswith("\\begin{align*}")
    with pytest.raises(ValueError, match="digits"):
        cf.render(digits=0)
    # sympy is optional: without it, a clear ImportError.
    saved = sys.modules.get("sympy")
    sys.modules["sympy"] = None
    try:
        with pytest.raises(ImportError, match="pip install sympy"):
            cf.to_sympy()
    finally:
        if saved is None:
            del sys.modules["sympy"]
        else:
            sys.modules["sympy"] = saved
    sympy = pytest.importorskip("sympy")
    d = cf.to_sympy()
    Ms = sympy.lambdify(list(d["q"]), d["mass_matrix"].subs(d["parameters"]), "numpy")
    q = [0.3, -0.7, 1.1]
    qp = np.array([q[0], np.cos(q[1]), np.sin(q[1]), np.cos(q[2]), np.sin(q[2])])
    M = pin.crba(pm, pd, qp)
    np.testing.assert_allclose(np.array(Ms(*q), dtype=float), np.triu(M) + np.triu(M, 1).T, rtol=1e-12)


def test_dask_example_runs_on_a_local_cluster():
    pytest.importorskip("dask.distributed")
    script = os.path.join(ROOT, "examples", "python", "dask_batch.py")
    run = subprocess.run([sys.executable, script, "--states", "20000", "--workers", "2", "--check"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "agree with a local rnea_batch" in run.stdout


def test_tour_example_runs():
    script = os.path.join(ROOT, "examples", "python", "tour.py")
    run = subprocess.run([sys.executable, script, "--no-plot"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "closed form vs recursive" in run.stdout


def test_readme_python_blocks_run():
    """The README's Python command and tour block, verbatim, from the repository root."""
    readme = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    line = next(s for s in readme.splitlines() if s.startswith('python -c "import urdyn'))
    code = line[len('python -c "'):-1]
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    block = readme.split("### Python\n\n```python\n", 1)[1].split("```", 1)[0]
    run = subprocess.run([sys.executable, "-c", block], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert "ok" in run.stdout


def test_every_batch_method_equals_its_single_state_method():
    """Each *_batch method (SIMD lanes and threads) against its single-state method, a batch
    whose length is no multiple of the lane width, fixed and floating base."""
    for floating in (False, True):
        m = urdyn.Model.from_urdf(os.path.join(robot_dir(), ROBOTS["panda"]), floating_base=floating)
        rng = np.random.default_rng(8)
        n = 37
        Q = np.stack([m.random_configuration(k) for k in range(n)])
        QD, QDD = rng.normal(size=(2, n, m.nv))
        T = m.rnea_batch(Q, QD, QDD)
        cases = [
            (m.rnea_batch(Q, QD, QDD), lambda k: m.rnea(Q[k], QD[k], QDD[k])),
            (m.nonlinear_effects_batch(Q, QD), lambda k: m.nonlinear_effects(Q[k], QD[k])),
            (m.gravity_torques_batch(Q), lambda k: m.gravity_torques(Q[k])),
            (m.mass_matrix_batch(Q), lambda k: m.mass_matrix(Q[k])),
            (m.forward_dynamics_batch(Q, QD, T), lambda k: m.forward_dynamics(Q[k], QD[k], T[k])),
            (m.minv_batch(Q), lambda k: m.Minv(Q[k])),
            (m.fk_batch(Q, "panda_link7"), lambda k: m.fk(Q[k], "panda_link7")),
            (m.jacobian_batch(Q, "panda_hand", "local"), lambda k: m.jacobian(Q[k], "panda_hand", "local")),
        ]
        dq, dv = m.rnea_derivatives_batch(Q, QD, QDD)
        cases += [(dq, lambda k: m.rnea_derivatives(Q[k], QD[k], QDD[k])[0]),
                  (dv, lambda k: m.rnea_derivatives(Q[k], QD[k], QDD[k])[1])]
        for j, x in enumerate(m.aba_derivatives_batch(Q, QD, T)):
            cases.append((x, lambda k, j=j: m.aba_derivatives(Q[k], QD[k], T[k])[j]))
        for c, (got, one) in enumerate(cases):
            assert got.shape[0] == n
            for k in range(n):
                want = one(k)
                assert got[k].shape == want.shape
                # Forward dynamics and M⁻¹ of panda (a mimic finger pair: CRBA and a Cholesky
                # factor) and the ABA derivatives go through dense nv × nv solves that the
                # single-state path hands to faer (another rounding): two backward-stable
                # solves differ by up to about κ(M)·ε, so the bound scales with κ(M) there.
                dense = c in (4, 5) or c >= 10
                rel = max(1e-14, 10 * np.finfo(float).eps * np.linalg.cond(m.mass_matrix(Q[k]))) if dense else 1e-14
                tol = rel * (1 + np.abs(want).max())
                assert np.abs(got[k] - want).max() <= tol, (floating, c, k)


def test_rnea_vjp_is_the_contraction_of_the_jacobians():
    """rnea_vjp(_batch) (O(n), no Jacobian formed) against Gᵀ·rnea_derivatives and M·G
    (another algorithm), fixed and floating base, panda's mimic fingers included; the batch
    equals the single-state method."""
    for floating in (False, True):
        m = urdyn.Model.from_urdf(os.path.join(robot_dir(), ROBOTS["panda"]), floating_base=floating)
        rng = np.random.default_rng(9)
        n = 13
        Q = np.stack([m.random_configuration(k) for k in range(n)])
        QD, QDD, G = rng.normal(size=(3, n, m.nv))
        gq, gv, ga = m.rnea_vjp_batch(Q, QD, QDD, G)
        dq, dv = m.rnea_derivatives_batch(Q, QD, QDD)
        M = m.mass_matrix_batch(Q)
        for got, want in ((gq, np.einsum("ni,nij->nj", G, dq)), (gv, np.einsum("ni,nij->nj", G, dv)),
                          (ga, np.einsum("nij,nj->ni", M, G))):
            assert got.shape == (n, m.nv)
            assert np.abs(got - want).max() <= 1e-12 * (1 + np.abs(want).max()), floating
        for k in range(n):
            one = m.rnea_vjp(Q[k], QD[k], QDD[k], G[k])
            for j in range(3):
                assert np.abs(one[j] - (gq, gv, ga)[j][k]).max() <= 1e-14 * (1 + np.abs(one[j]).max())
    with pytest.raises(ValueError, match="tau_bar"):
        m.rnea_vjp_batch(Q, QD, QDD, np.full_like(G, np.nan))


def test_batch_inputs_across_blocks_aliasing_and_layouts():
    """A batch longer than one block (16384 states, copied block by block under the GIL):
    a bad state in a later block is refused before the first block is written; an input that
    is also `out=` is read before it is overwritten; float32, Fortran-ordered and list inputs
    (converted first) give what float64 C-contiguous ones give."""
    m = urdyn.Model.from_urdf(os.path.join(robot_dir(), ROBOTS["ur5"]))
    rng = np.random.default_rng(10)
    n = 16384 * 2 + 5
    Q = rng.uniform(-3, 3, size=(n, m.nq))
    QD, QDD = rng.normal(size=(2, n, m.nv))
    tau = m.rnea_batch(Q, QD, QDD)
    for k in (0, 16383, 16384, 20000, n - 1):
        np.testing.assert_allclose(tau[k], m.rnea(Q[k], QD[k], QDD[k]), rtol=0, atol=1e-12 * (1 + np.abs(tau[k]).max()))
    # A bad state in the third block: nothing written anywhere.
    bad = QDD.copy()
    bad[n - 2, 1] = np.nan
    out = np.full((n, m.nv), 7.0)
    with pytest.raises(ValueError, match=rf"state {n - 2}: qdd\[1\] is not finite"):
        m.rnea_batch(Q, QD, bad, out=out)
    assert np.all(out == 7.0)
    # out= is one of the inputs, or a view sharing its memory: the results of the originals.
    alias = QDD.copy()
    assert m.rnea_batch(Q, QD, alias, out=alias) is alias
    np.testing.assert_array_equal(alias, tau)
    buf = np.concatenate([QDD, np.zeros((1, m.nv))])
    m.rnea_batch(Q, QD, buf[:-1], out=buf[1:])  # each block's writes overlap the next block's qdd
    np.testing.assert_array_equal(buf[1:], tau)
    # Other layouts and dtypes are converted first; same numbers.
    np.testing.assert_array_equal(m.rnea_batch(np.asfortranarray(Q), QD, QDD), tau)
    q32 = Q[:50].astype(np.float32)
    np.testing.assert_array_equal(m.rnea_batch(q32, QD[:50], QDD[:50]), m.rnea_batch(q32.astype(float), QD[:50], QDD[:50]))
    np.testing.assert_array_equal(m.rnea_batch(Q[:3].tolist(), QD[:3], QDD[:3]), tau[:3])


def test_batch_out_arrays_and_errors():
    m = urdyn.Model.from_urdf(os.path.join(robot_dir(), ROBOTS["panda"]))
    rng = np.random.default_rng(9)
    n = 100
    Q = np.stack([m.random_configuration(k) for k in range(n)])
    QD, QDD = rng.normal(size=(2, n, m.nv))
    out = np.full((n, m.nv), 7.0)
    assert m.rnea_batch(Q, QD, QDD, out=out) is out
    np.testing.assert_array_equal(out, m.rnea_batch(Q, QD, QDD))
    pair = (np.empty((n, m.nv, m.nv)), np.empty((n, m.nv, m.nv)))
    got = m.rnea_derivatives_batch(Q, QD, QDD, out=pair)
    assert got[0] is pair[0] and got[1] is pair[1]
    with pytest.raises(ValueError, match=r"out \(tau\) has shape"):
        m.rnea_batch(Q, QD, QDD, out=np.empty((n, m.nv + 1)))
    with pytest.raises(TypeError, match="float64"):
        m.rnea_batch(Q, QD, QDD, out=np.empty((n, m.nv), np.float32))
    with pytest.raises(ValueError, match="C-contiguous"):
        m.rnea_batch(Q, QD, QDD, out=np.empty((m.nv, n)).T)
    ro = np.empty((n, m.nv))
    ro.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        m.rnea_batch(Q, QD, QDD, out=ro)
    with pytest.raises(TypeError, match="tuple of 2"):
        m.rnea_derivatives_batch(Q, QD, QDD, out=pair[0])
    with pytest.raises(ValueError, match="distinct"):
        m.rnea_derivatives_batch(Q, QD, QDD, out=(pair[0], pair[0]))
    # A bad entry: the lowest bad state and the field are named, nothing is written.
    bad = QD.copy()
    bad[61, 3] = np.nan
    bad[80, 0] = np.inf
    out[:] = 7.0
    with pytest.raises(ValueError, match=r"state 61: qd\[3\] is not finite"):
        m.rnea_batch(Q, bad, QDD, out=out)
    assert np.all(out == 7.0)
    with pytest.raises(ValueError, match="unknown frame"):
        m.fk_batch(Q, "nope")
    # A singular articulated inertia at some states only: j1's is m sin²(q2), singular at
    # q2 = 0. Lowest such row named; every state before it written, nothing from it on.
    s = urdyn.Model.from_urdf_string(
        '<robot name="s"><link name="a"/><link name="b"/><link name="c"><inertial><mass value="1"/>'
        '<origin xyz="0 0 1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>'
        '<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>'
        '<joint name="j2" type="continuous"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/></joint></robot>')
    q = np.full((3000, 2), 0.5)
    q[2001, 1] = q[2500, 1] = 0.0
    out = np.full((3000, 2), 7.0)
    with pytest.raises(urdyn.SingularError) as e:
        s.forward_dynamics_batch(q, q, q, out=out)
    assert e.value.row == 2001 and e.value.joint == "j1"
    assert np.all(out[:2001] != 7.0) and np.all(out[2001:] == 7.0)
