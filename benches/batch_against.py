#!/usr/bin/env python3
"""The batch path of two urdyn builds: ns per state of `urdyn bench --batch N` for this
checkout's binary and another one, alternating in one run, at every SIMD level the CPU runs
(`URDYN_SIMD=portable|avx2|avx512`), on one thread.

For a change that must keep the batch kernels' speed (a refactoring, a build-time change):
both binaries compute the same outputs per state (the keys below), on the same seeded random
states, so the ratio (this build over the other) is the change's effect, within the noise of a
shared machine (rounds alternate A, B, A, B, …; the minimum over rounds is reported).

Usage: python3 benches/batch_against.py --against BIN [--urdyn BIN] [--robots ur5,panda,…]
       [--keys rnea,crba,aba,rnea_derivatives] [--rounds 3] [--batch 4096] [--markdown]

Without `--urdyn`, the binary is target/dist/urdyn (`cargo build --profile dist -p urdyn-cli`).
The robots come from example-robot-data in .venv-pinocchio (created as the Pinocchio scripts do).
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_pinocchio as cp  # noqa: E402
from compare_pinocchio import DEFAULT_VENV, ROOT, ensure_venv  # noqa: E402

LEVELS = ["portable", "avx2", "avx512"]


def run(binary, path, level, keys, batch):
    env = dict(os.environ, URDYN_SIMD=level)
    out = json.loads(subprocess.check_output(
        [binary, "bench", path, "--json", "--mimic", "independent", "--keys", ",".join(keys),
         "--batch", str(batch), "--threads", "1", "--batches", "5", "--batch-ms", "20"], env=env))
    return out["simd"], {k: v["min_ns"] for k, v in out["results"].items()}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--against", required=True, help="the other urdyn binary")
    ap.add_argument("--urdyn", default=os.path.join(ROOT, "target", "dist", "urdyn"))
    ap.add_argument("--robots", default=",".join(cp.ROBOTS))
    ap.add_argument("--keys", default="rnea,crba,aba,rnea_derivatives")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--batch", type=int, default=4096)
    ap.add_argument("--venv", default=DEFAULT_VENV)
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    ensure_venv(args.venv)
    keys = args.keys.split(",")
    cpu = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), "?")
    print(f"CPU: {cpu}; {args.batch} states per call, 1 thread, min over {args.rounds} alternating rounds", file=sys.stderr)
    rows = []
    for robot in args.robots.split(","):
        path = cp.robot_path(robot)
        for level in LEVELS:
            best = {"this": {}, "other": {}}
            ran = None
            for _ in range(args.rounds):
                for side, binary in (("other", args.against), ("this", args.urdyn)):
                    simd, times = run(binary, path, level, keys, args.batch)
                    ran = simd
                    for k, t in times.items():
                        best[side][k] = min(best[side].get(k, float("inf")), t)
            if ran != level:
                print(f"{robot}: this CPU has no {level} (ran {ran}); skipped", file=sys.stderr)
                continue
            for k in keys:
                a, b = best["this"][k], best["other"][k]
                rows.append((robot, level, k, b, a, a / b))
    if args.markdown:
        print("| robot | level | key | other (ns/state) | this (ns/state) | this / other |")
        print("|---|---|---|---:|---:|---:|")
        for r in rows:
            print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.1f} | {r[4]:.1f} | {r[5]:.3f} |")
    else:
        for r in rows:
            print(f"{r[0]:14} {r[1]:9} {r[2]:18} {r[3]:10.1f} {r[4]:10.1f} {r[5]:7.3f}")


if __name__ == "__main__":
    main()
