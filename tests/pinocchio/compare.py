#!/usr/bin/env python3
"""Differential test: urdyn against Pinocchio on every URDF of example-robot-data.

For every URDF that Pinocchio loads (fixed base, again with a free-flyer root, and for files with
<mimic> joints once more in reduced coordinates: urdyn --mimic follow vs Pinocchio mimic=True;
the shipped robots/*.urdf are included), this runs
`urdyn eval` and Pinocchio at seeded random states and compares M, C, g, h, tau = RNEA,
qdd = ABA, FK of every link and the three frame Jacobians of every link.

Also, without mimic joints: the RNEA and gravity derivatives, the ABA derivatives and M⁻¹, the
COM, its Jacobian, A_g, h_g, and for every link its spatial velocity, acceleration and J̇ in the
three conventions and its classical acceleration (Pinocchio's getFrameClassicalAcceleration).

Agreement, entry by entry: |urdyn_ij - pinocchio_ij| <= 1e-9 + 1e-8 * sqrt(r_i c_j) for matrices,
with r_i, c_j the largest magnitudes of row i and column j of Pinocchio's matrix (so small
entries of a large matrix do not hide behind its largest one), and <= 1e-9 + 1e-8 * max|ref| for
vectors. Also compared: kinetic and potential energy, the placement of every joint frame
(Pinocchio's oMi against urdyn's child link frame). Where M is ill-conditioned (cond(M) > 1e6,
computed) qdd, M⁻¹ and dqdd/dx are checked by their identities instead (|M qdd + h - tau|,
M M⁻¹ = 1, M dqdd/dx + dtau/dx = 0 with Pinocchio's M and derivatives) to the tolerance times
cond(M). On mimic models (where Pinocchio 4.1's computeCoriolisMatrix is inconsistent) C is
checked entry by entry against the Christoffel identity C = 1/2 dh/dv, with h Pinocchio's
nonLinearEffects differentiated exactly (h is quadratic in v), plus C v = h - g; the derivatives
against differences of Pinocchio's RNEA and forward dynamics (exact in v, central in q with
step FD_STEP to FD_RTOL) and M⁻¹ against the inverse of its M. What is not compared (a singular
M, a massless robot, mimic COM/centroidal/frame motion) is listed with its count of states,
apart from the worst-error table. Variants Pinocchio cannot build are counted as skipped.

Usage: python3 tests/pinocchio/compare.py [--urdyn target/release/urdyn] [--states 4] [--venv DIR]
The script creates a venv (default .venv-pinocchio) and installs `pin` and
`example-robot-data` there if needed, then re-runs itself inside it.
Exit status: 0 if every loadable robot agrees and urdyn loads every file Pinocchio loads.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pinenv import DEFAULT_VENV, ROOT, ensure_venv, robot_dir  # noqa: E402

ATOL, RTOL = 1e-9, 1e-8
# Central differences of Pinocchio's own functions (mimic models, where its derivative
# algorithms do not apply): step and tolerance of the comparison. The step balances the
# truncation error (~step²) against rounding, which forward dynamics amplifies by cond(M): at
# 1e-6 robots/branched.urdf's ∂q̈/∂q differed by 1.8× the tolerance, at 1e-4 by 0.03×.
FD_STEP, FD_RTOL = 1e-4, 1e-5
# What eval is asked for: its default set plus the opt-in frame-motion quantities.
CONVENTIONS = (("world", "WORLD"), ("local", "LOCAL"), ("world_aligned", "LOCAL_WORLD_ALIGNED"))
QUANTITIES = ["M", "C", "g", "h", "tau", "qdd_fd", "kinetic_energy", "potential_energy", "fk", "J_world", "J_local",
              "J_world_aligned", "dtau_dq", "dtau_dqd", "dqdd_dq", "dqdd_dqd", "Minv", "com", "J_com", "Ag", "hg", "dg_dq"] + \
    [f"{k}_{c}" for c, _ in CONVENTIONS for k in ("v", "a", "a_classical", "Jdot")] + ["Y"]
# The second-order derivatives (against Pinocchio's C++ ComputeRNEASecondOrderDerivatives,
# tests/pinocchio/second_order.cpp), on the first state of every model without mimic joints.
SECOND_ORDER = ["d2tau_dq2", "d2tau_dqd2", "d2tau_dqdqd", "dM_dq"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdyn", default=os.path.join(ROOT, "target", "release", "urdyn"))
    ap.add_argument("--states", type=int, default=4)
    ap.add_argument("--venv", default=DEFAULT_VENV)
    ap.add_argument("--only", default=None, help="substring filter on the URDF path")
    ap.add_argument("--verbose", action="store_true")
    args = ap.parse_args()
    ensure_venv(args.venv)

    import numpy as np
    import pinocchio as pin

    files = sorted(glob.glob(os.path.join(robot_dir(), "**", "*.urdf"), recursive=True))
    # The project's own robots too (branched.urdf has a mimic joint).
    files += sorted(glob.glob(os.path.join(ROOT, "robots", "*.urdf")))
    if args.only:
        files = [f for f in files if args.only in f]
    worst = {}
    skips = {}  # what was not compared, and on how many states
    counts = {"compared": 0, "pinocchio_rejects": 0, "urdyn_rejects": 0, "mismatch": 0, "skipped": 0}
    failures = []
    rng = np.random.default_rng(20261212)

    for path in files:
        rel = os.path.relpath(path, robot_dir()) if path.startswith(robot_dir()) else os.path.relpath(path, ROOT)
        has_mimic = "<mimic" in open(path, errors="replace").read()
        variants = [(False, False), (True, False)] + ([(False, True)] if has_mimic else [])
        for floating, mimic in variants:
            label = f"{rel}{' [floating]' if floating else ''}{' [mimic]' if mimic else ''}"
            try:
                if floating:
                    pm = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer(), mimic=mimic)
                else:
                    pm = pin.buildModelFromUrdf(path, mimic=mimic)
            except Exception as e:  # noqa: BLE001
                if not floating and not mimic:
                    counts["pinocchio_rejects"] += 1
                    print(f"skip  {label}: Pinocchio rejects it ({str(e).splitlines()[0][:100]})")
                    break
                counts["skipped"] += 1
                print(f"skip  {label}: Pinocchio cannot build this variant ({str(e).splitlines()[0][:100]})")
                continue
            res = compare_one(path, pm, floating, mimic, args, rng, np, pin, skips)
            if res[0] == "reject":
                counts["urdyn_rejects"] += 1
                failures.append(f"{label}: urdyn rejects a file Pinocchio loads: {res[1]}")
                print(f"FAIL  {label}: urdyn rejects it: {res[1]}")
                break
            counts["compared"] += 1
            errs, bad = res[1], res[2]
            for k, v in errs.items():
                if v > worst.get(k, (0, ""))[0]:
                    worst[k] = (v, label)
            if bad:
                counts["mismatch"] += 1
                failures.append(f"{label}: {', '.join(bad)}")
                print(f"FAIL  {label}: {', '.join(bad)}")
            else:
                print(f"ok    {label}: nv={pm.nv}, worst normalized error {max(errs.values(), default=0.0):.2e}")

    print("\nworst error per quantity (max over entries of |diff| / tolerance, must be <= 1):")
    for k in sorted(worst):
        v, where = worst[k]
        print(f"  {k:24s} {v:9.3e}   ({where})")
    print("\nnot compared (count of states):" + ("" if skips else " nothing"))
    for k in sorted(skips):
        print(f"  {k}: {skips[k]}")
    print(f"\nPinocchio {pin.__version__}; files: {len(files)}; model variants compared: {counts['compared']}; "
          f"variants skipped (Pinocchio cannot build them): {counts['skipped']}; Pinocchio rejects: {counts['pinocchio_rejects']}; "
          f"urdyn rejects: {counts['urdyn_rejects']}; mismatching: {counts['mismatch']}")
    passed = counts["compared"] - counts["mismatch"]
    print(f"pinocchio-diff: {passed} passed, {len(failures)} failed")
    sys.exit(1 if failures else 0)


def amax(x):
    import numpy as np

    x = np.asarray(x, dtype=float)
    return float(np.max(np.abs(x))) if x.size else 0.0


def compare_one(path, pm, floating, mimic, args, rng, np, pin, skips):
    pd = pm.createData()
    # Model order of urdyn (inspect through eval with no states).
    # Pinocchio computes with whatever inertias a file has (romeo's LHipPitch_link is not
    # positive semi-definite); the comparison is of the numbers, so urdyn is asked to as well.
    cmd = [args.urdyn, "eval", path, "--input", "-", "--allow-impossible-inertia",
           "--mimic", "follow" if mimic else "independent"] + (["--floating-base"] if floating else [])
    head = subprocess.run(cmd, input=json.dumps({"states": []}), capture_output=True, text=True)
    if head.returncode != 0:
        return ("reject", head.stderr.strip().splitlines()[0] if head.stderr.strip() else "exit %d" % head.returncode)
    meta = json.loads(head.stdout)
    names, nq, nv = meta["joint_names"], meta["nq"], meta["nv"]
    if nv != pm.nv:
        return ("ok", {"nv": float("inf")}, [f"nv {nv} != Pinocchio {pm.nv}"])
    # Index maps: urdyn (q, v) blocks <-> Pinocchio joints.
    uq, uv, blocks = 0, 0, []
    pin_joint = {pm.names[i]: i for i in range(1, pm.njoints)}
    for n in names:
        jid = pin_joint[n]
        j = pm.joints[jid]
        if (j.nq, j.nv) == (7, 6):
            bq, bv, kind = 7, 6, "free"
        elif (j.nq, j.nv) == (4, 3):
            bq, bv, kind = 3, 3, "planar"
        elif (j.nq, j.nv) == (2, 1):
            bq, bv, kind = 1, 1, "unbounded"
        elif (j.nq, j.nv) == (1, 1):
            bq, bv, kind = 1, 1, "plain"
        else:
            return ("ok", {"joints": float("inf")}, [f"joint {n}: Pinocchio joint type {j.shortname()} has no urdyn counterpart"])
        blocks.append((uq, uv, bq, bv, j.idx_q, j.idx_v, kind, jid))
        uq += bq
        uv += bv
    perm_v = np.zeros(nv, dtype=int)  # urdyn v index -> pinocchio v index
    for (u_q, u_v, bq, bv, p_q, p_v, kind, jid) in blocks:
        for k in range(bv):
            perm_v[u_v + k] = p_v + k

    def to_pin_q(q):
        out = np.zeros(pm.nq)
        for (u_q, u_v, bq, bv, p_q, p_v, kind, jid) in blocks:
            if kind == "unbounded":
                out[p_q], out[p_q + 1] = np.cos(q[u_q]), np.sin(q[u_q])
            elif kind == "planar":
                out[p_q], out[p_q + 1] = q[u_q], q[u_q + 1]
                out[p_q + 2], out[p_q + 3] = np.cos(q[u_q + 2]), np.sin(q[u_q + 2])
            else:
                out[p_q:p_q + bq] = q[u_q:u_q + bq]
        return out

    states = []
    for _ in range(args.states):
        q = np.zeros(nq)
        for (u_q, u_v, bq, bv, p_q, p_v, kind, jid) in blocks:
            if kind == "free":
                q[u_q:u_q + 3] = rng.uniform(-1, 1, 3)
                quat = rng.normal(size=4)
                q[u_q + 3:u_q + 7] = quat / np.linalg.norm(quat)
            elif kind == "planar":
                q[u_q:u_q + 3] = rng.uniform(-1, 1, 3)
            else:
                lo, hi = pm.lowerPositionLimit[p_q], pm.upperPositionLimit[p_q]
                if kind == "plain" and np.isfinite(lo) and np.isfinite(hi) and hi > lo and hi - lo < 1e3:
                    q[u_q] = rng.uniform(lo, hi)
                else:
                    q[u_q] = rng.uniform(-np.pi, np.pi)
        states.append({"q": q.tolist(), "qd": rng.normal(size=nv).tolist(), "qdd": rng.normal(size=nv).tolist(), "tau": rng.normal(size=nv).tolist()})
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump({"quantities": QUANTITIES, "states": states}, f)
        inp = f.name
    run = subprocess.run(cmd[:4] + [inp] + cmd[5:], capture_output=True, text=True)
    os.unlink(inp)
    if run.returncode != 0:
        return ("reject", run.stderr.strip())
    out = json.loads(run.stdout)

    errs, bad = {}, set()

    def check(name, got, ref, rtol=RTOL, scale=None):
        """|got - ref| <= tolerance entry by entry (module doc); `scale` replaces the tolerance
        (a residual's, whose reference is 0)."""
        got, ref = np.asarray(got, dtype=float), np.asarray(ref, dtype=float)
        if got.size == 0 and ref.size == 0:  # a 0x0 matrix is [] in JSON
            return
        if got.shape != ref.shape:
            errs[name] = float("inf")
            bad.add(f"{name} shape {got.shape} vs {ref.shape}")
            return
        if scale is None and ref.ndim == 2 and ref.size:
            rows = np.max(np.abs(ref), axis=1)
            cols = np.max(np.abs(ref), axis=0)
            scale = ATOL + rtol * np.sqrt(np.outer(rows, cols))
        elif scale is None:
            scale = ATOL + rtol * amax(ref)
        e = float(np.max(np.abs(got - ref) / scale)) if ref.size else 0.0
        errs[name] = max(errs.get(name, 0.0), e)
        if not e <= 1.0:
            bad.add(f"{name} off by {e:.2e}")

    P = perm_v
    for s in out["states"]:
        q = np.array(s["q"])
        v, a, tau_in = (np.array(s[k]) for k in ("qd", "qdd", "tau_in"))
        pq = to_pin_q(q)
        pv, pa, ptau = np.zeros(nv), np.zeros(nv), np.zeros(nv)
        pv[P], pa[P], ptau[P] = v, a, tau_in

        def back(x):  # pinocchio vector -> urdyn order
            return np.asarray(x)[P]

        def backm(m):
            return np.asarray(m)[np.ix_(P, P)]

        M = pin.crba(pm, pd, pq)
        M = np.triu(M) + np.triu(M, 1).T
        check("M", s["M"], backm(M))
        if mimic:
            # Pinocchio 4.1's computeCoriolisMatrix is inconsistent on mimic models (its C v
            # differs from its own h - g), so check urdyn's C entry by entry against the
            # Christoffel identity C = 1/2 dh/dv (v = qdot here: mimic variants are fixed base
            # with 1-DoF joints), differentiating Pinocchio's h exactly (quadratic in v).
            Cu = np.array(s["C"])
            g_ref = back(pin.computeGeneralizedGravity(pm, pd, pq))
            h_ref = back(pin.nonLinearEffects(pm, pd, pq, pv))
            check("C(mimic) Cv=h-g", Cu @ v, h_ref - g_ref)
            dh = np.zeros((nv, nv))
            for k in range(nv):
                e = np.zeros(nv)
                e[P[k]] = 1.0
                hp = back(pin.nonLinearEffects(pm, pd, pq, pv + e))
                hm = back(pin.nonLinearEffects(pm, pd, pq, pv - e))
                dh[:, k] = (hp - hm) / 2.0
            check("C(mimic) = 1/2 dh/dv", Cu, 0.5 * dh)
        else:
            check("C", s["C"], backm(pin.computeCoriolisMatrix(pm, pd, pq, pv)))
        check("g", s["g"], back(pin.computeGeneralizedGravity(pm, pd, pq)))
        h = pin.nonLinearEffects(pm, pd, pq, pv)
        check("h", s["h"], back(h))
        check("tau", s["tau"], back(pin.rnea(pm, pd, pq, pv, pa)))
        if mimic:  # Pinocchio's ABA does not support mimic joints: solve with its own M and h
            qdd_ref = np.linalg.solve(backm(M), tau_in - back(h))
        else:
            qdd_ref = back(pin.aba(pm, pd, pq, pv, ptau))
        if s["qdd_fd"] is None:
            # urdyn reports a singular M (e.g. a massless leaf); Pinocchio must agree (NaN/inf).
            ev = np.linalg.eigvalsh(backm(M))
            singular = (not np.all(np.isfinite(qdd_ref))) or ev[0] <= 1e-12 * max(ev[-1], 1e-300)
            if singular:
                skips["qdd (M singular on both sides)"] = skips.get("qdd (M singular on both sides)", 0) + 1
            else:
                bad.add(f"qdd: urdyn says singular ({s.get('qdd_fd_error')}) but M is regular (eig {ev[0]:.2e}..{ev[-1]:.2e})")
        else:
            got = np.array(s["qdd_fd"])
            scale = ATOL + RTOL * amax(qdd_ref)
            direct = amax(got - qdd_ref) / scale
            cond = np.linalg.cond(backm(M)) if nv else 1.0
            if direct <= 1.0 or cond <= 1e6:
                errs["qdd"] = max(errs.get("qdd", 0.0), float(direct))
                if not direct <= 1.0:
                    bad.add(f"qdd off by {direct:.2e} with a well-conditioned M (cond {cond:.1e})")
            else:
                Mu, hu = np.array(s["M"]), np.array(s["h"])
                resid = Mu @ got + hu - tau_in
                rscale = ATOL + RTOL * (amax(Mu) * amax(got) + amax(hu) + amax(tau_in))
                e = amax(resid) / rscale
                errs["qdd(residual)"] = max(errs.get("qdd(residual)", 0.0), e)
                if args.verbose:
                    print(f"   qdd direct {direct:.2e}, cond(M) {np.linalg.cond(Mu):.2e}, residual {e:.2e}")
                if not e <= 1.0:
                    bad.add(f"qdd off by {direct:.2e} (residual {e:.2e})")
        # Energies (Pinocchio's take q and v; its potential energy is -sum m g.c like urdyn's).
        # On mimic models Pinocchio 4.1 has no energy algorithms: T = 1/2 v.Mv with its M, and
        # the potential energy is left out.
        if mimic:
            check("kinetic_energy", [s["kinetic_energy"]], [0.5 * v @ backm(M) @ v])
        else:
            check("kinetic_energy", [s["kinetic_energy"]], [pin.computeKineticEnergy(pm, pd, pq, pv)])
            check("potential_energy", [s["potential_energy"]], [pin.computePotentialEnergy(pm, pd, pq)])
        if not mimic:
            derivative_checks(s, pm, pd, pq, pv, pa, ptau, M, back, backm, check, skips, np, pin)
            # The regressor: urdyn's column blocks are its bodies, in coordinate order here.
            if nv:
                cols = np.concatenate([np.arange(10 * (pin_joint[n] - 1), 10 * pin_joint[n]) for n in names])
                Y = np.asarray(pin.computeJointTorqueRegressor(pm, pd, pq, pv, pa))
                check("Y", s["Y"], Y[np.ix_(P, cols)])
        else:
            # Pinocchio 4.1's derivative, inverse-inertia and centroidal algorithms assume no
            # mimic joints: central differences of its mimic model's RNEA and forward dynamics
            # (its CRBA and h) instead, in urdyn's reduced coordinates.
            mimic_derivative_checks(s, pm, pd, blocks, to_pin_q, P, M, back, backm, check, skips, np, pin)
        pin.computeJointJacobians(pm, pd, pq)
        pin.updateFramePlacements(pm, pd)
        if not mimic and pm.nv:
            # Frame velocity and acceleration at (q, qd, qdd), J̇ at (q, qd): Pinocchio's getters.
            pdm = pm.createData()
            pin.forwardKinematics(pm, pdm, pq, pv, pa)
            pin.computeJointJacobiansTimeVariation(pm, pdm, pq, pv)
            pin.updateFramePlacements(pm, pdm)
        # Joint frames: Pinocchio's oMi of every joint is the frame of its child link in urdyn.
        for jid in range(1, pm.njoints):
            child = next((f.name for f in pm.frames if f.parentJoint == jid and f.type == pin.BODY and f.placement.isIdentity()), None)
            if child is not None and child in s["fk"]:
                check("joint frame.p", s["fk"][child]["p"], pd.oMi[jid].translation)
                check("joint frame.R", s["fk"][child]["R"], pd.oMi[jid].rotation)
        for link, fk in s["fk"].items():
            fid = pm.getFrameId(link, pin.BODY) if pm.existFrame(link, pin.BODY) else pm.getFrameId(link)
            oMf = pd.oMf[fid]
            check("fk.p", fk["p"], oMf.translation)
            check("fk.R", fk["R"], oMf.rotation)
            if pm.nv == 0:  # Pinocchio's getFrameJacobian crashes on a 6x0 Jacobian
                continue
            for key, ref in (("J_world", pin.WORLD), ("J_local", pin.LOCAL), ("J_world_aligned", pin.LOCAL_WORLD_ALIGNED)):
                J = pin.getFrameJacobian(pm, pd, fid, ref)
                check(key, s[key][link], np.asarray(J)[:, P])
            if mimic:
                skips["frame motion (mimic model)"] = skips.get("frame motion (mimic model)", 0) + 1
                continue
            for conv, ref in CONVENTIONS:
                rf = getattr(pin, ref)
                m6 = pin.getFrameVelocity(pm, pdm, fid, rf)
                check(f"v_{conv}", s[f"v_{conv}"][link], np.concatenate([m6.linear, m6.angular]))
                m6 = pin.getFrameAcceleration(pm, pdm, fid, rf)
                check(f"a_{conv}", s[f"a_{conv}"][link], np.concatenate([m6.linear, m6.angular]))
                check(f"Jdot_{conv}", s[f"Jdot_{conv}"][link], np.asarray(pin.getFrameJacobianTimeVariation(pm, pdm, fid, rf))[:, P])
                m6 = pin.getFrameClassicalAcceleration(pm, pdm, fid, rf)
                check(f"a_classical_{conv}", s[f"a_classical_{conv}"][link], np.concatenate([m6.linear, m6.angular]))
    if not mimic and nv and out["states"]:
        second_order_checks(cmd, out["states"][0], to_pin_q, P, nv, floating, path, check, skips, np)
    return ("ok", errs, sorted(bad))


def second_order_checks(cmd, s, to_pin_q, P, nv, floating, path, check, skips, np):
    """urdyn eval's d2tau_dq2, d2tau_dqd2, d2tau_dqdqd, dM_dq at one state against Pinocchio's
    ComputeRNEASecondOrderDerivatives (d2tau_dqdq, d2tau_dvdv, dtau_dqdv, dtau_dadq), all
    indexed [i][j][k] (tensor T(i, j, k)); tangent-space q derivatives on both sides."""
    if nv > 64:
        skips["second order (nv > 64)"] = skips.get("second order (nv > 64)", 0) + 1
        return
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump({"quantities": SECOND_ORDER, "states": [{k: s[k] for k in ("q", "qd", "qdd")}]}, f)
        inp = f.name
    run = subprocess.run(cmd[:4] + [inp] + cmd[5:], capture_output=True, text=True)
    os.unlink(inp)
    if run.returncode != 0:
        check("second order (eval failed)", [1.0], [0.0])
        return
    got = json.loads(run.stdout)["states"][0]
    q, v, a = (np.array(s[k]) for k in ("q", "qd", "qdd"))
    pv, pa = np.zeros(nv), np.zeros(nv)
    pv[P], pa[P] = v, a
    line = " ".join(repr(float(x)) for x in np.concatenate([to_pin_q(q), pv, pa]))
    ref = subprocess.run([second_order_program(), path, "floating" if floating else "fixed"],
                         input=line + "\n", capture_output=True, text=True)
    if ref.returncode != 0:
        skips["second order (Pinocchio failed)"] = skips.get("second order (Pinocchio failed)", 0) + 1
        return
    tensors = np.array(ref.stdout.split(), dtype=float).reshape(4, nv, nv, nv)
    for key, t in zip(SECOND_ORDER, tensors):
        ref_t = t[np.ix_(P, P, P)]
        # Tolerance per entry from the scale of the tensor (its entries span many magnitudes).
        check(key, got[key], ref_t, scale=ATOL + RTOL * amax(ref_t))


_second_order = None


def second_order_program():
    """tests/pinocchio/second_order.cpp, compiled once against the venv's Pinocchio."""
    global _second_order
    if _second_order is None:
        sys.path.insert(0, os.path.join(ROOT, "benches"))
        import compare_pinocchio as cp
        _second_order = cp.build_against_pinocchio(os.path.join(ROOT, "tests", "pinocchio", "second_order.cpp"),
                                                   os.path.join(ROOT, "target", "pinocchio_second_order"))
    return _second_order


def derivative_checks(s, pm, pd, pq, pv, pa, ptau, M, back, backm, check, skips, np, pin):
    """computeRNEADerivatives, computeGeneralizedGravityDerivatives, computeABADerivatives,
    computeMinverse, centerOfMass, jacobianCenterOfMass and ccrba against urdyn eval's dtau_dq,
    dtau_dqd, dg_dq, dqdd_dq, dqdd_dqd, Minv, com, J_com, Ag and hg (tangent-space q
    derivatives on both sides). Where M is ill-conditioned (cond > 1e6) M⁻¹ and ∂q̈/∂x are
    checked by their defining identities with Pinocchio's M and RNEA derivatives instead:
    M·M⁻¹ = 1 and M ∂q̈/∂x + ∂τ/∂x (at urdyn's q̈) = 0, to the tolerance scaled by cond(M)."""
    nv = pm.nv
    if nv == 0:
        return
    dq, dv, _ = pin.computeRNEADerivatives(pm, pd, pq, pv, pa)
    check("dtau_dq", s["dtau_dq"], backm(dq))
    check("dtau_dqd", s["dtau_dqd"], backm(dv))
    check("dg_dq", s["dg_dq"], backm(pin.computeGeneralizedGravityDerivatives(pm, pd, pq)))
    Mr = backm(M)
    cond = np.linalg.cond(Mr)
    if s.get("Minv") is None:
        skips["Minv, dqdd_* (M singular)"] = skips.get("Minv, dqdd_* (M singular)", 0) + 1
    elif cond <= 1e6:
        minv = np.asarray(pin.computeMinverse(pm, pd, pq))
        minv = np.triu(minv) + np.triu(minv, 1).T
        check("Minv", s["Minv"], backm(minv))
        aq, av, _ = pin.computeABADerivatives(pm, pd, pq, pv, ptau)
        check("dqdd_dq", s["dqdd_dq"], backm(aq))
        check("dqdd_dqd", s["dqdd_dqd"], backm(av))
    else:
        rtol = RTOL * cond
        Mi = np.array(s["Minv"])
        check("Minv(cond>1e6: M Minv = 1)", Mr @ Mi, np.eye(nv), scale=ATOL + rtol * amax(Mr) * amax(Mi))
        # RNEA derivatives at urdyn's own qdd = FD(q, qd, tau), in Pinocchio's order.
        P = perm_inverse(back, nv, np)
        pqdd = np.zeros(nv)
        pqdd[P] = s["qdd_fd"]
        rq, rv, _ = pin.computeRNEADerivatives(pm, pd, pq, pv, pqdd)
        for key, d in (("dqdd_dq", rq), ("dqdd_dqd", rv)):
            dqdd = np.array(s[key])
            resid = Mr @ dqdd + backm(d)
            check(f"{key}(cond>1e6: M dqdd + dtau = 0)", resid, np.zeros((nv, nv)),
                  scale=ATOL + rtol * (amax(Mr) * amax(dqdd) + amax(d)))
    if s.get("com") is None:
        skips["com, J_com, Ag, hg (massless)"] = skips.get("com, J_com, Ag, hg (massless)", 0) + 1
        return
    check("com", s["com"], pin.centerOfMass(pm, pd, pq))
    Jc = pin.jacobianCenterOfMass(pm, pd, pq)
    check("J_com", s["J_com"], np.asarray(Jc)[:, perm_inverse(back, nv, np)])
    Ag = pin.ccrba(pm, pd, pq, pv)
    check("Ag", s["Ag"], np.asarray(Ag)[:, perm_inverse(back, nv, np)])
    check("hg", s["hg"], np.concatenate([pd.hg.linear, pd.hg.angular]))


def mimic_derivative_checks(s, pm, pd, blocks, to_pin_q, P, M, back, backm, check, skips, np, pin):
    """On a mimic model (Pinocchio mimic=True, urdyn --mimic follow: the same reduced
    coordinates), urdyn's derivatives and M⁻¹ against central differences of Pinocchio's RNEA
    and of its forward dynamics M⁻¹(τ − h), and M⁻¹ against the inverse of its M. RNEA and the
    forward dynamics are quadratic in q̇, so their q̇ differences (unit step) are exact; the q
    differences (step FD_STEP) are compared to FD_RTOL."""
    nv = pm.nv
    if nv == 0:
        return
    if any(kind not in ("plain", "unbounded") for (_, _, _, _, _, _, kind, _) in blocks):
        skips["mimic derivatives (a multi-DoF joint)"] = skips.get("mimic derivatives (a multi-DoF joint)", 0) + 1
        return
    q, v, a, tau = (np.array(s[k]) for k in ("q", "qd", "qdd", "tau_in"))

    def pin_v(x):
        out = np.zeros(nv)
        out[P] = x
        return out

    def tau_at(qq, vv):
        return back(pin.rnea(pm, pd, to_pin_q(qq), pin_v(vv), pin_v(a)))

    def qdd_at(qq, vv):
        pq = to_pin_q(qq)
        Mq = pin.crba(pm, pd, pq)
        Mq = np.triu(Mq) + np.triu(Mq, 1).T
        return np.linalg.solve(backm(Mq), tau - back(pin.nonLinearEffects(pm, pd, pq, pin_v(vv))))

    def central(f, x, step, other):
        cols = []
        for k in range(nv):
            e = np.zeros(nv)
            e[k] = step
            cols.append((f(x + e, other) - f(x - e, other)) / (2 * step))
        return np.column_stack(cols)

    check("dtau_dqd(mimic)", s["dtau_dqd"], central(lambda vv, qq: tau_at(qq, vv), v, 1.0, q))
    check("dtau_dq(mimic, fd)", s["dtau_dq"], central(tau_at, q, FD_STEP, v), FD_RTOL)
    Mr = backm(M)
    if s.get("Minv") is None or np.linalg.cond(Mr) > 1e6:
        skips["mimic Minv, dqdd_* (M singular or cond > 1e6)"] = skips.get("mimic Minv, dqdd_* (M singular or cond > 1e6)", 0) + 1
        return
    check("Minv(mimic)", s["Minv"], np.linalg.inv(Mr))
    check("dqdd_dqd(mimic)", s["dqdd_dqd"], central(lambda vv, qq: qdd_at(qq, vv), v, 1.0, q))
    check("dqdd_dq(mimic, fd)", s["dqdd_dq"], central(qdd_at, q, FD_STEP, v), FD_RTOL)


def perm_inverse(back, nv, np):
    """The column order that maps Pinocchio's v order to urdyn's (back applied to indices)."""
    return np.asarray(back(np.arange(nv)), dtype=int)


if __name__ == "__main__":
    main()
