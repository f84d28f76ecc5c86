"""Constraints from Python: constrained forward dynamics and impulses against Pinocchio 4.1
(solo12's feet), derivatives against central differences, the errors as ConstraintError."""

import numpy as np
import pytest

import urdyn
from test_urdyn import ROBOTS, robot_dir

FEET = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]


@pytest.fixture(scope="module")
def solo():
    import pinocchio as pin

    path = f"{robot_dir()}/{ROBOTS['solo12']}"
    pm = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    return urdyn.Model.from_urdf(path, floating_base=True), pm, pin


def pin_contacts(pm, pin, reference):
    cms = pin.StdVec_RigidConstraintModel()
    for f in FEET:
        fr = pm.frames[pm.getFrameId(f)]
        cms.append(pin.RigidConstraintModel(pin.ContactType.CONTACT_3D, pm, fr.parentJoint, fr.placement, reference))
    cds = pin.StdVec_RigidConstraintData()
    for c in cms:
        cds.append(c.createData())
    return cms, cds


@pytest.mark.parametrize("reference", ["local", "local_world_aligned"])
def test_constrained_dynamics_and_impulses_match_pinocchio(solo, reference):
    m, pm, pin = solo
    pref = pin.ReferenceFrame.LOCAL if reference == "local" else pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    cms, cds = pin_contacts(pm, pin, pref)
    pd = pm.createData()
    pin.initConstraintDynamics(pm, pd, cms, cds)
    contacts = [urdyn.Contact(f, "3d", reference) for f in FEET]
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = m.random_configuration(seed=int(rng.integers(1 << 30)))
        qd, tau = rng.normal(size=m.nv), rng.normal(size=m.nv)
        qdd, lam = m.constrained_forward_dynamics(q, qd, tau, contacts)
        ref = pin.constraintDynamics(pm, pd, q, qd, tau, cms, cds, pin.ProximalSettings(1e-12, 1e-12, 0.0, 1))
        ref_lam = np.concatenate([cd.contact_force.linear for cd in cds])
        assert np.allclose(qdd, ref, rtol=1e-8, atol=1e-8 * np.abs(ref).max())
        assert np.allclose(lam, ref_lam, rtol=1e-8, atol=1e-8 * np.abs(ref_lam).max())
        after, imp = m.impulse_dynamics(q, qd, contacts, restitution=0.3)
        ref_after = pin.impulseDynamics(pm, pd, q, qd, cms, cds, 0.3, pin.ProximalSettings(1e-12, 1e-12, 0.0, 1))
        assert np.allclose(after, ref_after, rtol=1e-8, atol=1e-8 * np.abs(ref_after).max())
        assert m.kinetic_energy(q, after) <= m.kinetic_energy(q, qd)


def test_derivatives_match_central_differences(solo):
    m, _, _ = solo
    contacts = [urdyn.Contact(f) for f in FEET]
    q = m.random_configuration(seed=5)
    rng = np.random.default_rng(5)
    qd, tau = rng.normal(size=m.nv), rng.normal(size=m.nv)
    d = m.constrained_dynamics_derivatives(q, qd, tau, contacts)
    eps = 1e-6
    for k in range(m.nv):
        e = np.zeros(m.nv)
        e[k] = eps
        plus = m.constrained_forward_dynamics(q, qd + e, tau, contacts)
        minus = m.constrained_forward_dynamics(q, qd - e, tau, contacts)
        fd = (plus[0] - minus[0]) / (2 * eps)
        assert np.allclose(d[1][:, k], fd, rtol=1e-5, atol=1e-5 * max(1.0, np.abs(fd).max()))
        plus = m.constrained_forward_dynamics(q, qd, tau + e, contacts)
        minus = m.constrained_forward_dynamics(q, qd, tau - e, contacts)
        fl = (plus[1] - minus[1]) / (2 * eps)
        assert np.allclose(d[5][:, k], fl, rtol=1e-5, atol=1e-5 * max(1.0, np.abs(fl).max()))


def test_contact_inverse_dynamics_inverts_the_contact_model(solo):
    m, _, _ = solo
    contacts = [urdyn.Contact(f) for f in FEET]
    q = m.random_configuration(seed=9)
    rng = np.random.default_rng(9)
    qd, qdd = rng.normal(size=m.nv), rng.normal(size=m.nv)
    tau, lam = m.contact_inverse_dynamics(q, qd, qdd, contacts, dt=1e-3, friction=0.7, compliance=1e-4, ncp=False)
    J, _ = m.constraint_jacobian(q, qd, contacts)
    assert np.allclose(tau, m.rnea(q, qd, qdd) - J.T @ lam, rtol=1e-10, atol=1e-8)
    # Each contact's force is in its friction cone.
    f = lam.reshape(4, 3)
    assert np.all(np.hypot(f[:, 0], f[:, 1]) <= 0.7 * f[:, 2] + 1e-9)


def test_errors_name_the_constraint(solo):
    m, _, _ = solo
    q, z = m.neutral(), np.zeros(m.nv)
    with pytest.raises(urdyn.ConstraintError, match="closest: FL_FOOT") as e:
        m.constrained_forward_dynamics(q, z, z, [urdyn.Contact("FL_FOOTT")])
    assert e.value.constraint == "FL_FOOTT"
    with pytest.raises(urdyn.ConstraintError, match="redundant") as e:
        m.constrained_forward_dynamics(q, z, z, [urdyn.Contact("base_link", "6d"), urdyn.Contact("FL_FOOT")])
    assert e.value.constraint == "FL_FOOT"
    with pytest.raises(urdyn.ConstraintError, match="kp"):
        m.constrained_forward_dynamics(q, z, z, [urdyn.Contact("FL_FOOT", kp=float("nan"))])
    with pytest.raises(ValueError, match="type"):
        urdyn.Contact("FL_FOOT", "2d")
    with pytest.raises(ValueError, match="4, 4"):
        urdyn.Contact("FL_FOOT", placement=np.eye(3))
    with pytest.raises(TypeError):
        m.constrained_forward_dynamics(q, z, z, ["FL_FOOT"])
    with pytest.raises(ValueError, match="closest"):
        m.fk(q, "FL_FOT")


def test_contacts_pickle(solo):
    import pickle

    m, _, _ = solo
    place = np.eye(4)
    place[:3, 3] = [0.01, 0.0, -0.02]
    anchor = np.eye(4)
    anchor[2, 3] = 0.1
    c = urdyn.Contact("FL_FOOT", "3d", "local_world_aligned", placement=place, anchor=anchor, kp=3.0, kd=1.0, name="fl")
    back = pickle.loads(pickle.dumps(c))
    assert back == c and back.reference == "local_world_aligned" and back.frame == "FL_FOOT"
    loop = urdyn.Contact("FL_FOOT", "6d", frame2="FR_FOOT", placement2=place)
    assert pickle.loads(pickle.dumps(loop)) == loop
    q, z = m.neutral(), np.zeros(m.nv)
    a = m.constrained_forward_dynamics(q, z, z, [c])
    b = m.constrained_forward_dynamics(q, z, z, [back])
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
