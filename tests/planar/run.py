#!/usr/bin/env python3
"""Planar corpus: `urdyn compare` and `urdyn derive` (default gravity) on every URDF that
example-robot-data and pybullet_data ship (both installed from PyPI into the test venv) and on
the project's planar fixtures.

Each file ends in one of:
  planar      compare exits 0 ("agree"), derive and derive --symbolic exit 0, and the printed
              equations (read by the independent parser of equations.py) and the
              `--emit python` modules (numeric and symbolic) agree with Pinocchio, or with
              `urdyn eval` where Pinocchio reads the file differently (mimic joints, planar
              joints whose axis is not z) — closed_form_check.py; for the project's own files
              the `--emit sympy` module too;
  not planar  compare and derive both exit 2 with "the model is not planar" (same reason);
  no load     the file does not load (the corpus run checks loading);
and anything else (compare exit 1, a panic, a signal, a time-out, derive and compare
disagreeing on planarity) is a failure. The files listed in EXPECTED_PLANAR must end
"planar", and tests/fixtures/planar/acrobot_tilted.urdf must end "not planar".

Usage: python3 tests/planar/run.py [--urdyn target/release/urdyn] [--venv DIR] [--states N]
"""
import argparse
import glob
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pinocchio"))
from pinenv import DEFAULT_VENV, PYBULLET, ROOT, SYMPY, ensure_venv, robot_dir  # noqa: E402

# Planar robots users have: they must pass.
EXPECTED_PLANAR = [
    "erd:double_pendulum_description/urdf/double_pendulum.urdf",
    "erd:double_pendulum_description/urdf/double_pendulum_continuous.urdf",
    "erd:double_pendulum_description/urdf/double_pendulum_simple.urdf",
    "pybullet:cartpole.urdf",
    "pybullet:pendulum5.urdf",
    "own:robots/planar_2r.urdf",
    "own:robots/planar_2r_rods.urdf",
    "own:robots/planar_3r.urdf",
    "own:robots/planar_3r_points.urdf",
    "own:tests/fixtures/planar/acrobot.urdf",
    "own:tests/fixtures/planar/biped5.urdf",
    "own:tests/fixtures/planar/cart_pendulums.urdf",
    "own:tests/fixtures/planar/gripper2.urdf",
    "own:tests/fixtures/planar/cartpole.urdf",
    "own:tests/fixtures/planar/hopper.urdf",
    "own:tests/fixtures/planar/hopper_planar_joint.urdf",
    "own:tests/fixtures/planar/rrbot.urdf",
]
EXPECTED_NOT_PLANAR = ["own:tests/fixtures/planar/acrobot_tilted.urdf", "erd:ur_description/urdf/ur5_robot.urdf"]


def run(cmd, timeout):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return r.returncode, r.stdout, r.stderr
    except subprocess.TimeoutExpired:
        return "timeout", "", ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdyn", default=os.path.join(ROOT, "target", "release", "urdyn"))
    ap.add_argument("--venv", default=DEFAULT_VENV)
    ap.add_argument("--states", type=int, default=20)
    args = ap.parse_args()
    ensure_venv(args.venv, extra=[("pybullet_data", PYBULLET), ("sympy", SYMPY)])
    import numpy as np
    import pinocchio as pin
    import pybullet_data
    import sympy

    import closed_form_check

    # The check can fail: a dropped term of M11 in the text and in the emitted Python is seen.
    _, fails = closed_form_check.check(args.urdyn, os.path.join(ROOT, "robots", "planar_2r.urdf"), np, pin,
                                       mutate=closed_form_check.drop_last_term_of_m11)
    if len([f for f in fails if ": M differs" in f]) != 4:
        sys.exit(f"self-test: a dropped term of M went unnoticed: {fails}")

    files = []
    for p in sorted(glob.glob(os.path.join(robot_dir(), "**", "*.urdf"), recursive=True)):
        files.append(("erd:" + os.path.relpath(p, robot_dir()), p))
    pb = pybullet_data.getDataPath()
    for p in sorted(glob.glob(os.path.join(pb, "**", "*.urdf"), recursive=True)):
        files.append(("pybullet:" + os.path.relpath(p, pb), p))
    own = sorted(glob.glob(os.path.join(ROOT, "robots", "*.urdf")) + glob.glob(os.path.join(ROOT, "tests", "fixtures", "planar", "*.urdf")))
    files += [("own:" + os.path.relpath(p, ROOT), p) for p in own]

    outcome = {}
    failures = []
    for name, path in files:
        code, out, err = run([args.urdyn, "compare", path, "--states", str(args.states)], 120)
        if code == 0 and out.rstrip().endswith("agree") and "\ncoordinates" not in run([args.urdyn, "derive", path], 120)[1]:
            outcome[name] = "planar, no moving joint"
        elif code == 0 and out.rstrip().endswith("agree"):
            dcode, _, derr = run([args.urdyn, "derive", path], 120)
            scode, _, serr = run([args.urdyn, "derive", "--symbolic", path], 120)
            if dcode != 0:
                failures.append(f"{name}: compare agrees but derive exits {dcode}: {derr.strip()[:300]}")
            elif scode != 0:
                failures.append(f"{name}: derive --symbolic exits {scode}: {serr.strip()[:300]}")
            else:
                try:
                    via, fails = closed_form_check.check(args.urdyn, path, np, pin,
                                                         sympy if name.startswith("own:") else None)
                except Exception as e:  # a parse error, an emitted module that does not run
                    via, fails = "-", [f"{type(e).__name__}: {e}"]
                failures += [f"{name}: {f}" for f in fails]
                outcome[name] = f"planar (equations checked against {via})"
        elif code == 2 and "the model is not planar" in err:
            dcode, _, derr = run([args.urdyn, "derive", path], 120)
            if dcode != 2 or "the model is not planar" not in derr:
                failures.append(f"{name}: compare says not planar, derive exits {dcode}: {derr.strip()[:200]}")
            outcome[name] = "not planar"
        elif code == 2 and "no planar closed form" in err:
            outcome[name] = "no closed form"
        elif code == 2 and "closed forms are derived for at most" in err:
            outcome[name] = "planar, too many coordinates"
        elif code == 2:
            outcome[name] = "no load"
        else:
            failures.append(f"{name}: compare exit {code}: {(out + err).strip()[-400:]}")
            outcome[name] = "FAIL"
        if outcome.get(name, "").startswith("planar") and "no moving" not in outcome[name] or outcome.get(name) in ("FAIL", "no closed form"):
            print(f"{outcome[name]:<32} {name}")
    for name in EXPECTED_PLANAR:
        if not outcome.get(name, "").startswith("planar"):
            failures.append(f"{name}: expected planar, got {outcome.get(name, 'missing')}")
    for name in EXPECTED_NOT_PLANAR:
        if outcome.get(name) != "not planar":
            failures.append(f"{name}: expected not planar, got {outcome.get(name, 'missing')}")
    counts = {}
    for v in outcome.values():
        k = v.split(" (")[0]
        counts[k] = counts.get(k, 0) + 1
    print("planar corpus: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + f" of {len(files)} files")
    for f in failures:
        print("FAIL " + f)
    print(f"{len(files) - len(failures)} passed, {len(failures)} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
