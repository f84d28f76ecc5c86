#!/usr/bin/env python3
"""Differential test of the constrained dynamics: urdyn eval against Pinocchio 4.1.

For each case (a robot, a base, a constraint set), at seeded random states (q, qd, tau):
  * constrained forward dynamics: `qdd_c`, `lambda` against `constraintDynamics` (contact
    forces in the same reference), and its derivatives (`dqdd_c_*`, `dlambda_*`) against
    `computeConstraintDynamicsDerivatives`, where the set is independent;
  * impulse dynamics: `qd_after`, `impulse` against `impulseDynamics` (restitution 0 and 0.5);
  * identities with Pinocchio's M and h: |M qdd_c + h - tau - J_c^T lambda| and
    |J_c qdd_c + gamma - a*| (a* = 0 without Baumgarte gains).
Cases: solo12 (free-flyer) four 3-D feet in local and local-world-aligned references and with
Baumgarte gains and anchors; talos_full_v2 (free-flyer) two 6-D soles, local and
local-world-aligned; panda's hand welded (6-D, local; and world, against Pinocchio's local
wrench moved to the world origin, which Pinocchio's constraintDynamics does not take); the
four-bar of robots/four_bar.urdf closed by robots/four_bar.constraints.json (a planar loop:
one of its three rows is redundant, solved with proximal damping as Pinocchio does).

Agreement: |urdyn - pinocchio| <= 1e-9 + 1e-8 * max|pinocchio| per vector, and per entry with
the row and column scales of compare.py for matrices (derivatives 1e-6: Pinocchio's analytic
derivatives and urdyn's implicit-function ones round differently through the KKT inverse).

Usage: python3 tests/pinocchio/constraints.py [--urdyn target/release/urdyn] [--states 3]
Exit status 0 when every case agrees.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pinenv import DEFAULT_VENV, ROOT, ensure_venv, robot_dir  # noqa: E402

ATOL, RTOL, DRTOL = 1e-9, 1e-8, 1e-6


def cases():
    r = robot_dir()
    solo = os.path.join(r, "solo_description", "robots", "solo12.urdf")
    talos = os.path.join(r, "talos_data", "robots", "talos_full_v2.urdf")
    panda = os.path.join(r, "panda_description", "urdf", "panda.urdf")
    feet = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
    soles = ["left_sole_link", "right_sole_link"]
    four_bar = os.path.join(ROOT, "robots", "four_bar.urdf")
    with open(os.path.join(ROOT, "robots", "four_bar.constraints.json")) as f:
        fb = json.load(f)
    return [
        ("solo12 4x3d local", solo, True, [{"frame": f, "type": "3d"} for f in feet], None),
        ("solo12 4x3d local_world_aligned", solo, True,
         [{"frame": f, "type": "3d", "reference": "local_world_aligned"} for f in feet], None),
        ("solo12 4x3d baumgarte", solo, True,
         [{"frame": f, "type": "3d", "reference": ref, "kp": 30.0, "kd": 4.0,
           "anchor": {"xyz": [0.2 * k - 0.3, 0.1, -0.25], "rpy": [0.1, -0.2, 0.3]}}
          for k, (f, ref) in enumerate(zip(feet, ["local", "local_world_aligned"] * 2))], None),
        ("talos_full_v2 2x6d local", talos, True, [{"frame": f, "type": "6d"} for f in soles], None),
        ("talos_full_v2 2x6d local baumgarte", talos, True,
         [{"frame": f, "type": "6d", "kp": 10.0, "kd": 2.0,
           "anchor": {"xyz": [0.0, 0.1 * (2 * k - 1), 0.0], "rpy": [0.0, 0.0, 0.2]}}
          for k, f in enumerate(soles)], None),
        ("talos_full_v2 2x6d local_world_aligned kd", talos, True,
         [{"frame": f, "type": "6d", "reference": "local_world_aligned", "kd": 2.0} for f in soles], None),
        # Pinocchio 4.1's computeConstraintDynamicsDerivatives leaves out the derivative of the
        # rotation that maps the Baumgarte position term to world axes (local_world_aligned
        # with Kp > 0): urdyn's d/dq agrees with central differences of its qdd_c
        # (tests/constraints.rs), Pinocchio's does not, so d/dq is not compared there.
        ("talos_full_v2 2x6d local_world_aligned kp (no d/dq)", talos, True,
         [{"frame": f, "type": "6d", "reference": "local_world_aligned", "kp": 10.0, "kd": 2.0,
           "anchor": {"xyz": [0.0, 0.1 * (2 * k - 1), 0.0], "rpy": [0.0, 0.0, 0.2]}}
          for k, f in enumerate(soles)], None),
        # A 6-D loop closure between the two soles (the relative twist's derivative has the
        # e × w term a contact lacks).
        ("talos_full_v2 6d sole-to-sole loop local", talos, True,
         [{"frame": "left_sole_link", "frame2": "right_sole_link", "type": "6d",
           "placement2": {"xyz": [0.0, 0.2, 0.0]}, "kp": 5.0, "kd": 1.0}], None),
        ("talos_full_v2 6d sole-to-sole loop local_world_aligned", talos, True,
         [{"frame": "left_sole_link", "frame2": "right_sole_link", "type": "6d", "reference": "local_world_aligned"}], None),
        ("panda hand weld 6d local", panda, False, [{"frame": "panda_hand", "type": "6d"}], None),
        ("panda hand weld 6d world", panda, False,
         [{"frame": "panda_hand", "type": "6d", "reference": "world"}], None),
        ("four_bar closure 3d (proximal)", four_bar, False, fb["constraints"], fb["proximal"]),
    ]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdyn", default=os.path.join(ROOT, "target", "release", "urdyn"))
    ap.add_argument("--states", type=int, default=3)
    ap.add_argument("--venv", default=DEFAULT_VENV)
    args = ap.parse_args()
    ensure_venv(args.venv)
    import numpy as np
    import pinocchio as pin

    rng = np.random.default_rng(20261218)
    failures = 0
    for (label, path, floating, contacts, proximal) in cases():
        errs, bad = run_case(label, path, floating, contacts, proximal, args, rng, np, pin)
        worst = max(errs.values()) if errs else 0.0
        status = "ok" if not bad else "FAIL"
        print(f"{status:4} {label:45} worst {worst:.2e}  " + " ".join(f"{k}={v:.1e}" for k, v in sorted(errs.items())))
        for b in sorted(bad):
            print(f"       {b}")
        failures += bool(bad)
    for (label, path, floating, frames) in contact_id_cases():
        errs, bad = contact_id_case(label, path, floating, frames, args, np, pin)
        worst = max(errs.values()) if errs else 0.0
        print(f"{'ok' if not bad else 'FAIL':4} {label:45} worst {worst:.2e}  " + " ".join(f"{k}={v:.1e}" for k, v in sorted(errs.items())))
        for b in sorted(bad):
            print(f"       {b}")
        failures += bool(bad)
    for (label, path, contacts, pd_gains) in stand_cases():
        bad = stand(label, path, contacts, pd_gains, args, pin)
        print(f"{'ok' if not bad else 'FAIL':4} {label}")
        for b in bad:
            print(f"       {b}")
        failures += bool(bad)
    total = len(cases()) + len(contact_id_cases()) + len(stand_cases())
    print(f"{total - failures}/{total} constraint cases agree with Pinocchio")
    sys.exit(1 if failures else 0)


def placement(pin, np, p):
    if p is None:
        return pin.SE3.Identity()
    xyz = np.array(p.get("xyz", [0, 0, 0]), dtype=float)
    r, pp, y = p.get("rpy", [0, 0, 0])
    return pin.SE3(pin.rpy.rpyToMatrix(r, pp, y), xyz)


def run_case(label, path, floating, contacts, proximal, args, rng, np, pin):
    pm = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(path)
    pd = pm.createData()
    cmd = [args.urdyn, "eval", path, "--input", "-", "--mimic", "independent"] + (["--floating-base"] if floating else [])
    meta = json.loads(subprocess.run(cmd, input=json.dumps({"states": []}), capture_output=True, text=True, check=True).stdout)
    names, nq, nv = meta["joint_names"], meta["nq"], meta["nv"]
    # urdyn v index -> Pinocchio v index; configurations both ways (continuous joints are an
    # angle in urdyn, (cos, sin) in Pinocchio).
    perm, blocks, uq = [], [], 0
    for n in names:
        j = pm.joints[pm.getJointId(n)]
        if (j.nq, j.nv) not in ((1, 1), (7, 6), (2, 1)):
            raise SystemExit(f"{label}: joint {n} of kind {j.shortname()} is not mapped by this script")
        perm += list(range(j.idx_v, j.idx_v + j.nv))
        bq = 1 if (j.nq, j.nv) == (2, 1) else j.nq
        blocks.append((uq, bq, j.idx_q, j.nq))
        uq += bq
    perm = np.array(perm)

    def to_urdyn_q(pq):
        return np.concatenate([[np.arctan2(pq[p + 1], pq[p])] if pn == 2 else pq[p:p + pn] for (_, _, p, pn) in blocks])

    def to_pin_q(q):
        out = np.zeros(pm.nq)
        for (u, bq, p, pn) in blocks:
            out[p:p + pn] = [np.cos(q[u]), np.sin(q[u])] if pn == 2 else q[u:u + bq]
        return out

    refs = {"local": pin.ReferenceFrame.LOCAL, "local_world_aligned": pin.ReferenceFrame.LOCAL_WORLD_ALIGNED,
            "world": pin.ReferenceFrame.LOCAL}  # world: compared through the local solution
    models = []
    for c in contacts:
        f1 = pm.frames[pm.getFrameId(c["frame"])]
        p1 = f1.placement * placement(pin, np, c.get("placement"))
        kind = pin.ContactType.CONTACT_3D if c["type"] == "3d" else pin.ContactType.CONTACT_6D
        ref = refs[c.get("reference", "local")]
        if "frame2" in c:
            f2 = pm.frames[pm.getFrameId(c["frame2"])]
            cm = pin.RigidConstraintModel(kind, pm, f1.parentJoint, p1, f2.parentJoint,
                                          f2.placement * placement(pin, np, c.get("placement2")), ref)
        else:
            cm = pin.RigidConstraintModel(kind, pm, f1.parentJoint, p1, 0, placement(pin, np, c.get("anchor")), ref)
        dim = 3 if c["type"] == "3d" else 6
        if c.get("kp") or c.get("kd"):
            # urdyn: no position error for a contact without an anchor (Pinocchio's would
            # pull towards the world origin), so such cases are given an anchor.
            bp = cm.m_baumgarte_parameters
            bp.Kp, bp.Kd = c.get("kp", 0.0), c.get("kd", 0.0)
            cm.setBaumgarteCorrectorParameters(bp)
        models.append((cm, dim, c))
    cms = pin.StdVec_RigidConstraintModel()
    for cm, _, _ in models:
        cms.append(cm)
    cds = pin.StdVec_RigidConstraintData()
    for cm in cms:
        cds.append(cm.createData())
    pin.initConstraintDynamics(pm, pd, cms, cds)
    prox = pin.ProximalSettings(1e-12, 1e-12, proximal.get("mu", 0.0) if proximal else 0.0,
                                proximal.get("max_iter", 1) if proximal else 1)

    states = []
    for _ in range(args.states):
        pq = pin.randomConfiguration(pm, -np.ones(pm.nq), np.ones(pm.nq)) if floating else pin.randomConfiguration(pm)
        q = to_urdyn_q(np.asarray(pq))
        states.append({"q": q.tolist(), "qd": rng.normal(size=nv).tolist(), "tau": (5 * rng.normal(size=nv)).tolist()})
    quantities = ["M", "h", "qdd_c", "lambda", "J_c", "gamma", "qd_after", "impulse"]
    redundant = proximal is not None
    if not redundant:
        quantities += ["dqdd_c_dq", "dqdd_c_dqd", "dqdd_c_dtau", "dlambda_dq", "dlambda_dqd", "dlambda_dtau"]
    errs, bad = {}, set()

    def check(name, got, ref, rtol=RTOL, scale=None):
        got, ref = np.asarray(got, dtype=float), np.asarray(ref, dtype=float)
        if got.shape != ref.shape:
            errs[name], _ = float("inf"), bad.add(f"{name} shape {got.shape} vs {ref.shape}")
            return
        if scale is None and ref.ndim == 2:
            rows, cols = np.max(np.abs(ref), axis=1), np.max(np.abs(ref), axis=0)
            scale = ATOL + rtol * np.sqrt(np.outer(rows, cols))
        elif scale is None:
            scale = ATOL + rtol * (np.max(np.abs(ref)) if ref.size else 0.0)
        e = float(np.max(np.abs(got - ref) / scale)) if ref.size else 0.0
        errs[name] = max(errs.get(name, 0.0), e)
        if not e <= 1.0:
            bad.add(f"{name} off by {e:.2e}")

    for restitution in (0.0, 0.5):
        inp = {"contacts": contacts, "quantities": quantities, "restitution": restitution, "states": states}
        if proximal:
            inp["proximal"] = proximal
        run = subprocess.run(cmd, input=json.dumps(inp), capture_output=True, text=True)
        if run.returncode != 0:
            bad.add(f"urdyn eval failed: {run.stderr.strip()}")
            return errs, bad
        out = json.loads(run.stdout)
        for s in out["states"]:
            q = np.array(s["q"])
            pq = to_pin_q(q)
            pv, ptau = np.zeros(nv), np.zeros(nv)
            pv[perm], ptau[perm] = s["qd"], s["tau_in"]

            def back(x):
                return np.asarray(x)[..., perm] if np.ndim(x) == 1 else np.asarray(x)[:, perm]

            # World reference: urdyn's wrench at the world origin = Pinocchio's local one moved there.
            def lam_ref(lam_local):
                out_l, row = [], 0
                for cm, dim, c in models:
                    seg = np.asarray(lam_local[row:row + dim])
                    if c.get("reference") == "world":
                        pin.forwardKinematics(pm, pd, pq)
                        oMc = pd.oMi[cm.joint1_id] * cm.joint1_placement
                        seg = oMc.act(pin.Force(seg)).vector
                    out_l.append(seg)
                    row += dim
                return np.concatenate(out_l)

            qdd = pin.constraintDynamics(pm, pd, pq, pv, ptau, cms, cds, prox)
            lam = np.concatenate([cd.contact_force.vector[:dim] if dim == 6 else cd.contact_force.linear
                                  for cd, (_, dim, _) in zip(cds, models)])
            check("qdd_c", s["qdd_c"], back(qdd))
            check("lambda", s["lambda"], lam_ref(lam))
            # Identities with Pinocchio's M, h.
            M = np.triu(pin.crba(pm, pd, pq))
            M = M + np.triu(M, 1).T
            h = pin.nonLinearEffects(pm, pd, pq, pv)
            Mu, hu = M[np.ix_(perm, perm)], h[perm]
            Jc, lam_u, qdd_u = np.array(s["J_c"]), np.array(s["lambda"]), np.array(s["qdd_c"])
            res = Mu @ qdd_u + hu - np.array(s["tau_in"]) - Jc.T @ lam_u
            check("M qdd + h - tau - Jc^T lambda", res, np.zeros(nv),
                  scale=ATOL + RTOL * max(np.max(np.abs(Mu @ qdd_u)), np.max(np.abs(hu)), 1.0))
            if not any(c.get("kp") or c.get("kd") for c in contacts):
                res2 = Jc @ qdd_u + np.array(s["gamma"])
                check("Jc qdd + gamma", res2, np.zeros(len(res2)),
                      scale=ATOL + 1e-7 * max(np.max(np.abs(Jc @ qdd_u)), 1.0))
            if not redundant:
                d = pin.computeConstraintDynamicsDerivatives(pm, pd, cms, cds)
                ddq_dq, ddq_dv, ddq_dtau, dl_dq, dl_dv, dl_dtau = (np.asarray(x) for x in d)
                world_rows = any(c.get("reference") == "world" for c in contacts)
                no_dq = "(no d/dq)" in label
                if not no_dq:
                    check("dqdd_c_dq", s["dqdd_c_dq"], ddq_dq[np.ix_(perm, perm)], rtol=DRTOL)
                check("dqdd_c_dqd", s["dqdd_c_dqd"], ddq_dv[np.ix_(perm, perm)], rtol=DRTOL)
                check("dqdd_c_dtau", s["dqdd_c_dtau"], ddq_dtau[np.ix_(perm, perm)], rtol=DRTOL)
                if not world_rows:
                    if not no_dq:
                        check("dlambda_dq", s["dlambda_dq"], dl_dq[:, perm], rtol=DRTOL)
                    check("dlambda_dqd", s["dlambda_dqd"], dl_dv[:, perm], rtol=DRTOL)
                    check("dlambda_dtau", s["dlambda_dtau"], dl_dtau[:, perm], rtol=DRTOL)
            # Impulses.
            vplus = pin.impulseDynamics(pm, pd, pq, pv, cms, cds, restitution, prox)
            imp = np.concatenate([cd.contact_force.vector[:dim] if dim == 6 else cd.contact_force.linear
                                  for cd, (_, dim, _) in zip(cds, models)])
            if all("frame2" not in c for c in contacts):  # Pinocchio's impulses are for contacts
                check("qd_after", s["qd_after"], back(vplus))
                check("impulse", s["impulse"], lam_ref(imp))
    return errs, bad


def stand_cases():
    """The robots of the README's standing demos: solo12 on its four feet and talos on the four
    corners of each sole (0.2 x 0.1 m), both from their neutral configuration with the PD
    posture controller documented in docs/constraints.md."""
    r = robot_dir()
    corners = ",".join(f"{s}@{x}:{y}:0" for s in ("left_sole_link", "right_sole_link")
                       for x in (0.1, -0.1) for y in (0.05, -0.05))
    return [
        ("solo12 stands 2 s on its feet (simulate --pd 5,0.2)", os.path.join(r, "solo_description", "robots", "solo12.urdf"),
         "FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT", "5,0.2"),
        ("talos_full_v2 stands 2 s on its soles (simulate --pd 1000,20)", os.path.join(r, "talos_data", "robots", "talos_full_v2.urdf"),
         corners, "1000,20"),
    ]


def stand(label, path, contacts, pd_gains, args, pin):
    """The base stays within 1 mm of its start over 2 s; no contact point sinks 1 mm; the weight
    is carried (the normal forces sum to m g, Pinocchio's total mass, within 1 % at the end)."""
    import csv
    import io
    run = subprocess.run([args.urdyn, "simulate", path, "--floating-base", "--contacts", contacts, "--ground", "z=0",
                          "--pd", pd_gains, "--duration", "2", "--dt", "1e-3", "--every", "10", "--output", "-"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        return [f"simulate failed: {run.stderr.strip()}"]
    rows = list(csv.reader(io.StringIO(run.stdout)))
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    base = [head.index(f"q_root_joint.{c} [m]") for c in "xyz"]
    moved = max(max(abs(r[k] - data[0][k]) for k in base) for r in data)
    bad = []
    if not moved < 1e-3:
        bad.append(f"the base moved {moved:.3e} m")
    depth = max(-r[k] for r in data for k, h in enumerate(head) if h.startswith("distance_"))
    if not depth < 1e-3:
        bad.append(f"a contact point sank {depth:.3e} m")
    fz = sum(data[-1][k] for k, h in enumerate(head) if h.startswith("fz_"))
    weight = 9.81 * pin.computeTotalMass(pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()))
    if not abs(fz - weight) < 0.01 * weight:
        bad.append(f"the feet carry {fz:.3f} N of the weight {weight:.3f} N")
    return bad


def contact_id_cases():
    r = robot_dir()
    return [
        ("solo12 contact inverse dynamics (4 feet)", os.path.join(r, "solo_description", "robots", "solo12.urdf"), True,
         ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]),
        ("talos_full_v2 contact inverse dynamics (soles)", os.path.join(r, "talos_data", "robots", "talos_full_v2.urdf"), True,
         ["left_sole_link", "right_sole_link"]),
    ]


def contact_id_case(label, path, floating, frames, args, np, pin):
    """contact_id_tau/lambda against Pinocchio 4.1's contactInverseDynamics (compliant point
    contacts, Coulomb (ncp) and convex). Pinocchio's PointContactConstraintModel measures the
    velocity of the world anchor relative to body 1 (J = -R_c^T J_point, with the anchor at the
    contact point): with the contact frame turned by pi about x, its rows are urdyn's local rows
    with x negated, and so are its forces."""
    pm = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(path)
    pd = pm.createData()
    cmd = [args.urdyn, "eval", path, "--input", "-", "--mimic", "independent"] + (["--floating-base"] if floating else [])
    meta = json.loads(subprocess.run(cmd, input=json.dumps({"states": []}), capture_output=True, text=True, check=True).stdout)
    names = meta["joint_names"]
    if any(pm.joints[pm.getJointId(n)].nq not in (1, 7) for n in names) or \
            [pm.getJointId(n) for n in names] != sorted(pm.getJointId(n) for n in names):
        return {}, {f"{label}: joint order differs from Pinocchio's; not mapped"}
    rng = np.random.default_rng(11)
    errs, bad = {}, set()
    dt, mu, r = 1e-3, 0.7, 1e-4
    flip = pin.SE3(pin.utils.rotate("x", np.pi), np.zeros(3))
    flipv = np.tile([-1.0, 1.0, 1.0], len(frames))
    prox = pin.ProximalSettings(1e-12, 1e-12, 1e-6, 2000)
    forces = {"ncp": 0.0, "ccp": 0.0}
    for _ in range(args.states * 2):
        q = pin.randomConfiguration(pm, -np.ones(pm.nq), np.ones(pm.nq))
        v, a = rng.normal(size=pm.nv), rng.normal(size=pm.nv)
        pin.forwardKinematics(pm, pd, q)
        cms = pin.StdVec_PointContactConstraintModel()
        for f in frames:
            fr = pm.frames[pm.getFrameId(f)]
            p1 = fr.placement * flip
            cm = pin.PointContactConstraintModel(pm, fr.parentJoint, p1, 0, pd.oMi[fr.parentJoint] * p1)
            cm.setFriction(mu)
            cm.setCompliance(np.array([r, r, r]))
            cms.append(cm)
        cds = pin.StdVec_PointContactConstraintData()
        for cm in cms:
            cds.append(cm.createData())
        for ncp in (True, False):
            # With no initial guess Pinocchio 4.1 returns zero forces whatever it solved: give one.
            guess = np.zeros(3 * len(frames))
            # Pinocchio's constraint Jacobians read data.J: computed here, as its calc assumes.
            pin.computeJointJacobians(pm, pd, q)
            for cm, cd in zip(cms, cds):
                cm.calc(pm, pd, cd)
            ok, tau, lam = pin.contactInverseDynamics(pm, pd, q, v, a, dt, cms, cds, np.zeros(3 * len(frames)), prox, guess, ncp)
            tau, lam = np.asarray(tau), np.asarray(lam)
            inp = {"contacts": [{"frame": f, "type": "3d"} for f in frames],
                   "compliant": {"dt": dt, "friction": mu, "compliance": r, "ncp": ncp},
                   "proximal": {"mu": 1e-6, "max_iter": 2000, "tolerance": 1e-12},
                   "quantities": ["contact_id_tau", "contact_id_lambda"],
                   "states": [{"q": list(q), "qd": list(v), "qdd": list(a)}]}
            run = subprocess.run(cmd, input=json.dumps(inp), capture_output=True, text=True)
            if run.returncode != 0:
                bad.add(f"urdyn eval failed: {run.stderr.strip()}")
                continue
            s = json.loads(run.stdout)["states"][0]
            key = "ncp" if ncp else "ccp"
            for name, got, ref in ((f"tau {key}", s["contact_id_tau"], tau), (f"lambda {key}", s["contact_id_lambda"], flipv * lam)):
                got, ref = np.asarray(got), np.asarray(ref)
                e = float(np.max(np.abs(got - ref)) / (ATOL + 1e-7 * max(np.max(np.abs(ref)), 1.0)))
                errs[name] = max(errs.get(name, 0.0), e)
                if not e <= 1.0:
                    bad.add(f"{name} off by {e:.2e}")
            forces[key] = max(forces[key], float(np.max(np.abs(lam))))
    return errs, bad


if __name__ == "__main__":
    main()
