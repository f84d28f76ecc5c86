"""The closed forms `urdyn derive` prints and emits, checked against an outside reference.

For one planar URDF:
  * the plain-text equations (numeric and `--symbolic`), read by the independent parser of
    equations.py, at random states: M, C, g and the frame's position and task Jacobian;
  * the `--emit python` module (numeric and symbolic): M, C, g, h, T, V, fk, jacobian;
  * optionally the `--emit sympy` module: M, C, g through sympy.lambdify;
against Pinocchio (M = crba, C = computeCoriolisMatrix, g = computeGeneralizedGravity, frame
placement and LOCAL_WORLD_ALIGNED Jacobian) when Pinocchio reads the file as urdyn does (no
mimic joint, planar joints with axis ±z), else against `urdyn eval` (M, C, g, h, energies).
The closed form is in coordinate rates q̇; for URDF planar joints it is mapped to the
child-frame velocity v both libraries use (q̇ = S(q) v): M_v = SᵀMS, C_v = Sᵀ(CS + MṠ),
g_v = Sᵀg, J_v = J S.
"""
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import equations  # noqa: E402

TOL = 1e-11


def _run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()[:300]}")
    return r.stdout


def _load_module(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


class Reference:
    """M, C, g (and the frame) in urdyn's velocity coordinates at closed-form coordinates q."""

    def __init__(self, urdyn, path, meta, np, pin):
        self.np, self.pin, self.urdyn, self.path = np, pin, urdyn, path
        self.coords = meta["coordinates"]
        self.plane = meta["plane"]
        self.frame = meta["frame"]
        self.n = len(self.coords)
        self.pm = None
        if pin is not None:
            pm = pin.buildModelFromUrdf(path)
            # A mimic joint is a joint of its own in Pinocchio's parser: the counts differ.
            joints = [pm.names[i] for i in range(1, pm.njoints) for _ in range(pm.joints[i].nv)]
            if joints == [c["joint"] for c in self.coords] and self._planar_axes_z(path):
                self.pm, self.pd = pm, pm.createData()
        self.via = "Pinocchio" if self.pm is not None else "urdyn eval"

    @staticmethod
    def _planar_axes_z(path):
        import xml.etree.ElementTree as ET
        for j in ET.parse(path).getroot().iter("joint"):
            if j.get("type") == "planar":
                a = j.find("axis")
                xyz = [float(x) for x in (a.get("xyz") if a is not None else "1 0 0").split()]
                if abs(abs(xyz[2]) - math.sqrt(sum(x * x for x in xyz))) > 1e-12:
                    return False
        return True

    def s_map(self, q, v):
        np = self.np
        s, sd = np.eye(self.n), np.zeros((self.n, self.n))
        for k, c in enumerate(self.coords):
            if c["coordinate"] == "x":
                th, w = q[k + 2], v[k + 2]
                ct, st = math.cos(th), math.sin(th)
                s[k:k + 2, k:k + 2] = [[ct, -st], [st, ct]]
                sd[k:k + 2, k:k + 2] = [[-st * w, -ct * w], [ct * w, -st * w]]
        return s, sd

    def pin_q(self, q):
        out = []
        pm = self.pm
        k = 0
        for i in range(1, pm.njoints):
            j = pm.joints[i]
            if (j.nq, j.nv) == (2, 1):
                out += [math.cos(q[k]), math.sin(q[k])]
            elif (j.nq, j.nv) == (4, 3):
                out += [q[k], q[k + 1], math.cos(q[k + 2]), math.sin(q[k + 2])]
            else:
                out += list(q[k:k + j.nv])
            k += j.nv
        return self.np.array(out)

    def at(self, states):
        """Per state: dict with M, C, g (v coordinates) and, with Pinocchio, the frame's plane
        position and planar Jacobian rows (a, b, φ)."""
        np, pin = self.np, self.pin
        out = []
        if self.pm is None:
            inp = {"quantities": ["M", "C", "g", "h", "kinetic_energy", "potential_energy"],
                   "states": [{"q": list(q), "qd": list(v), "qdd": [0.0] * self.n, "tau": [0.0] * self.n} for q, v in states]}
            with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
                json.dump(inp, f)
            try:
                res = json.loads(_run([self.urdyn, "eval", self.path, "--input", f.name]))
            finally:
                os.unlink(f.name)
            for r in res["states"]:
                out.append({"M": np.array(r["M"]), "C": np.array(r["C"]), "g": np.array(r["g"]),
                            "h": np.array(r["h"]), "T": r["kinetic_energy"], "V": r["potential_energy"]})
            return out
        pm, pd = self.pm, self.pd
        fid = pm.getFrameId(self.frame)
        e1, e2, nrm = (np.array(self.plane[k]) for k in ("e1", "e2", "normal"))
        for q, v in states:
            qp = self.pin_q(q)
            vv = np.array(v)
            m = pin.crba(pm, pd, qp)
            m = np.triu(m) + np.triu(m, 1).T
            c = pin.computeCoriolisMatrix(pm, pd, qp, vv).copy()
            g = pin.computeGeneralizedGravity(pm, pd, qp).copy()
            pin.framesForwardKinematics(pm, pd, qp)
            p = pd.oMf[fid].translation
            jac = pin.computeFrameJacobian(pm, pd, qp, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            jp = np.vstack([e1 @ jac[:3], e2 @ jac[:3], nrm @ jac[3:]])
            out.append({"M": m, "C": c, "g": g, "h": c @ vv + g,
                        "T": 0.5 * vv @ m @ vv, "V": None,
                        "pos": np.array([e1 @ p, e2 @ p]), "J": jp})
        return out


def _states(n, coords, rng, count):
    out = []
    for _ in range(count):
        q = [rng.uniform(-math.pi, math.pi) if c["unit"] == "rad" else rng.uniform(-1, 1) for c in coords]
        v = [rng.uniform(-2, 2) for _ in range(n)]
        out.append((q, v))
    return out


def _worst(pairs):
    diff = max((abs(a - b) for a, b in pairs), default=0.0)
    scale = max((abs(b) for _, b in pairs), default=0.0)
    return diff / scale if scale > 1e-300 and diff > 1e-14 else 0.0


def check(urdyn, path, np, pin, sympy=None, states=5, seed=1, mutate=None):
    """Returns (reference name, list of failure strings). `mutate(text)`, when given, edits
    the printed equations and the emitted Python before they are read (the self-test: a
    dropped term must fail)."""
    mutate = mutate or (lambda t: t)
    import random
    rng = random.Random(seed)
    meta = json.loads(_run([urdyn, "derive", path, "--emit", "json"]))
    ref = Reference(urdyn, path, meta, np, pin)
    n = ref.n
    st = _states(n, ref.coords, rng, states)
    want = ref.at(st)
    fails = []

    def compare(label, got_fn):
        """got_fn(q, qd) -> dict of closed-form values in q̇ coordinates."""
        worst = {}
        for (q, v), w in zip(st, want):
            s, sd = ref.s_map(q, v)
            qd = s @ np.array(v)
            got = got_fn(q, list(qd))
            mq = np.array(got["M"])
            mapped = {"M": s.T @ mq @ s}
            if "C" in got:
                mapped["C"] = s.T @ (np.array(got["C"]) @ s + mq @ sd)
            mapped["g"] = s.T @ np.array(got["g"])
            if "h" in got:
                mapped["h"] = s.T @ (np.array(got["h"]) + mq @ sd @ np.array(v))
            for k in ("T", "V"):
                if k in got and w.get(k) is not None:
                    mapped[k] = np.array([got[k]])
            if "pos" in got and "pos" in w:
                mapped["pos"] = np.array(got["pos"])
                mapped["J"] = np.array(got["J"]) @ s
            for k, val in mapped.items():
                ref_val = np.array(w[k]) if k not in ("T", "V") else np.array([w[k]])
                worst.setdefault(k, []).extend(zip(np.ravel(val), np.ravel(ref_val)))
        for k, pairs in worst.items():
            rel = _worst(pairs)
            if rel > TOL:
                fails.append(f"{label}: {k} differs from {ref.via} by {rel:.2e} relative")

    for symbolic in (False, True):
        flag = ["--symbolic"] if symbolic else []
        form = "symbolic" if symbolic else "numeric"
        text = _run([urdyn, "derive", path] + flag + ["--frame", ref.frame])
        eqs = equations.parse(mutate(text))
        if eqs.n != n:
            fails.append(f"text ({form}): {eqs.n} coordinates, json says {n}")
            continue
        sub = (lambda i, j: f"{i + 1},{j + 1}") if n >= 10 else (lambda i, j: f"{i + 1}{j + 1}")

        def text_values(q, qd, eqs=eqs, sub=sub):
            val = lambda name: eqs.value(name, q, qd)  # noqa: E731
            m = [[val(f"M{sub(min(i, j), max(i, j))}") for j in range(n)] for i in range(n)]
            out = {"M": m, "C": [[val(f"C{sub(i, j)}") for j in range(n)] for i in range(n)],
                   "g": [val(f"g{i + 1}") for i in range(n)]}
            a, b = eqs.frame_axes
            out["pos"] = [val(a), val(b)]
            out["J"] = [[val(f"J{sub(r, k)}") for k in range(n)] for r in range(3)]
            return out

        compare(f"text ({form})", text_values)
        with tempfile.TemporaryDirectory() as d:
            py = os.path.join(d, "closed_form_module.py")
            _run([urdyn, "derive", path, "--emit", "python", "-o", py, "--frame", ref.frame] + flag)
            with open(py) as f:
                src = mutate(f.read())
            with open(py, "w") as f:
                f.write(src)
            mod = _load_module(py, f"cf_{form}")
            compare(f"--emit python ({form})", lambda q, qd, mod=mod: {
                "M": mod.mass_matrix(q), "C": mod.coriolis(q, qd), "g": mod.gravity(q), "h": mod.nle(q, qd),
                "T": mod.kinetic_energy(q, qd), "V": mod.potential_energy(q),
                "pos": list(mod.fk(q))[:2], "J": mod.jacobian(q)})
            if sympy is not None:
                sp = os.path.join(d, "closed_form_sympy.py")
                _run([urdyn, "derive", path, "--emit", "sympy", "-o", sp] + flag)
                d_ = _load_module(sp, f"cf_sympy_{form}").matrices()
                syms = list(d_["q"]) + list(d_["qd"])
                subs = d_["parameters"]
                fns = {k: sympy.lambdify(syms, d_[k].subs(subs), "numpy") for k in ("mass_matrix", "coriolis", "gravity")}
                compare(f"--emit sympy ({form})", lambda q, qd, fns=fns: {
                    "M": np.array(fns["mass_matrix"](*q, *qd), dtype=float),
                    "C": np.array(fns["coriolis"](*q, *qd), dtype=float),
                    "g": np.array(fns["gravity"](*q, *qd), dtype=float).ravel()})
    return ref.via, fails


def drop_last_term_of_m11(text):
    """The mutation of the self-test: M11 (text) or m0_0 (Python) loses its last term."""
    out = []
    for line in text.splitlines(keepends=True):
        for lhs in ("  M11 = ", "    m0_0 = "):
            if line.startswith(lhs):
                body = line.rstrip("\n")
                cut = max(body.rfind(" + "), body.rfind(" − "), body.rfind(" - "))
                if cut > len(lhs):
                    line = body[:cut] + "\n"
        out.append(line)
    return "".join(out)
