#!/usr/bin/env python3
"""Corpus run: every URDF of example-robot-data and pybullet_data (both from PyPI) plus the
project's own fixtures through
`urdyn check --json`, reporting loaded / rejected (with the reason) / panicked.

A file urdyn rejects is offered to urdfdom (through Pinocchio's URDF parser): if urdfdom
accepts it, that is a failure (urdyn must load every file the reference parser accepts).
A panic (exit status 101 or a signal) is always a failure. The project's fixtures under
tests/fixtures/bad must be rejected; everything else under tests/fixtures must load.

Usage: python3 tests/corpus/run.py [--urdyn target/release/urdyn] [--venv DIR]
"""
import argparse
import glob
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pinocchio"))
from pinenv import DEFAULT_VENV, PYBULLET, ROOT, ensure_venv, robot_dir  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdyn", default=os.path.join(ROOT, "target", "release", "urdyn"))
    ap.add_argument("--venv", default=DEFAULT_VENV)
    args = ap.parse_args()
    ensure_venv(args.venv, extra=[("pybullet_data", PYBULLET)])
    import pinocchio as pin
    import pybullet_data

    corpus = sorted(glob.glob(os.path.join(robot_dir(), "**", "*.urdf"), recursive=True))
    corpus += sorted(glob.glob(os.path.join(pybullet_data.getDataPath(), "**", "*.urdf"), recursive=True))
    own = sorted(glob.glob(os.path.join(ROOT, "robots", "*.urdf")) + glob.glob(os.path.join(ROOT, "tests", "fixtures", "**", "*.urdf"), recursive=True))
    counts = {"loaded": 0, "rejected": 0, "panicked": 0}
    failures = []
    for path in corpus + own:
        pb = pybullet_data.getDataPath()
        if path.startswith(robot_dir()):
            rel = os.path.relpath(path, robot_dir())
        elif path.startswith(pb):
            rel = "pybullet_data/" + os.path.relpath(path, pb)
        else:
            rel = os.path.relpath(path, ROOT)
        r = subprocess.run([args.urdyn, "check", path, "--json", "--mimic", "follow"], capture_output=True, text=True, timeout=120)
        if r.returncode not in (0, 1, 2):
            counts["panicked"] += 1
            failures.append(f"{rel}: exit status {r.returncode} ({r.stderr.strip()[:200]})")
            print(f"PANIC     {rel}: {r.stderr.strip()[:200]}")
            continue
        out = json.loads(r.stdout)
        must_fail = os.sep + os.path.join("fixtures", "bad") + os.sep in path
        note = ""
        if not out["loaded"] and "mimic" in out["error"] and not must_fail:
            # urdfdom does not interpret <mimic>; a mimic tag that cannot be followed still
            # leaves a file that loads with --mimic independent.
            r2 = subprocess.run([args.urdyn, "check", path, "--json", "--mimic", "independent"], capture_output=True, text=True, timeout=120)
            out2 = json.loads(r2.stdout) if r2.returncode in (0, 1, 2) else {"loaded": False}
            if out2["loaded"]:
                note = f" [--mimic follow rejects it: {out['error'].replace(path, os.path.basename(path))}; loads with --mimic independent]"
                out = out2
        if out["loaded"]:
            counts["loaded"] += 1
            n = len(out["findings"])
            print(f"loaded    {rel}" + (f" ({n} lint finding{'s' if n != 1 else ''})" if n else "") + note)
            if must_fail:
                failures.append(f"{rel}: an adversarial fixture loaded")
            continue
        counts["rejected"] += 1
        reason = out["error"].replace(path, os.path.basename(path))
        try:
            pin.buildModelFromUrdf(path)
            urdfdom = "accepts"
        except Exception:  # noqa: BLE001
            urdfdom = "rejects"
        print(f"rejected  {rel}: {reason} [urdfdom {urdfdom}]")
        if urdfdom == "accepts" and not must_fail:
            failures.append(f"{rel}: urdyn rejects a file urdfdom accepts: {reason}")
        if not must_fail and path.startswith(ROOT) and ".venv" not in path:
            failures.append(f"{rel}: a project file that must load was rejected")
    print(f"\ncorpus: {len(corpus)} example-robot-data and pybullet_data files + {len(own)} project files; "
          f"loaded {counts['loaded']}, rejected {counts['rejected']}, panicked {counts['panicked']}")
    for f in failures:
        print(f"FAIL {f}")
    print(f"corpus: {len(corpus) + len(own) - len(failures)} passed, {len(failures)} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
