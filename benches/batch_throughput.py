#!/usr/bin/env python3
"""Batch throughput: ns per state of urdyn's batch path (SIMD lanes, `urdyn bench --batch N`)
against urdyn's scalar loop and Pinocchio's C++ loop (`benches/pinocchio_bench.cpp`, the same
keys), one thread each, alternating in one run; then the batch path on two threads against
Pinocchio's `rneaInParallel` / `abaInParallel` on two threads (its Python binding, one call per
batch of N states: the binding's overhead is a few µs per call, below 0.1 % here).

    python3 benches/batch_throughput.py [--robots ur5,panda,solo12,talos_full_v2] [--rounds 3]
                                        [--batch 4096] [--parallel 16384] [--markdown]

Both sides compute the same outputs per state: rnea τ, crba the full symmetric M, aba q̈,
rnea_derivatives ∂τ/∂q and ∂τ/∂q̇ (urdyn's `rnea_derivatives` key; Pinocchio's
`computeRNEADerivatives` also fills M, which its key includes). Models are imported with
`--mimic independent` (Pinocchio's coordinates). The minimum over the rounds is reported.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_pinocchio as cp  # noqa: E402
from compare_pinocchio import DEFAULT_VENV, ROOT, ensure_venv  # noqa: E402

KEYS = ["rnea", "crba", "aba", "rnea_derivatives"]


def urdyn_times(urdyn, path, extra):
    out = json.loads(subprocess.check_output([urdyn, "bench", path, "--json", "--mimic", "independent", "--keys", ",".join(KEYS),
                                              "--batches", "5", "--batch-ms", "20", *extra]))
    return {k: v["min_ns"] for k, v in out["results"].items()}, out


def pinocchio_times(binary, path):
    out = json.loads(subprocess.check_output([binary, path, "5", "20", "fixed", ",".join(KEYS)]))
    return {k: v["min_ns"] for k, v in out["results"].items()}


PARALLEL = r"""
import json, sys, time
import numpy as np
import pinocchio as pin
path, n, threads, rounds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
m = pin.buildModelFromUrdf(path)
pool = pin.ModelPool(m, threads)
rng = np.random.default_rng(1)
q = np.asfortranarray(np.stack([pin.randomConfiguration(m, -np.ones(m.nq), np.ones(m.nq)) for _ in range(n)], axis=1))
v = np.asfortranarray(rng.uniform(-1, 1, (m.nv, n)))
a = np.asfortranarray(rng.uniform(-1, 1, (m.nv, n)))
tau = np.zeros((m.nv, n), order="F")
out = {}
for key, f in (("rnea", lambda: pin.rneaInParallel(threads, pool, q, v, a, tau)),
               ("aba", lambda: pin.abaInParallel(threads, pool, q, v, a, tau))):
    f()
    best = float("inf")
    for _ in range(rounds):
        t = time.perf_counter(); f(); best = min(best, time.perf_counter() - t)
    out[key] = best / n * 1e9
print(json.dumps(out))
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--robots", default=",".join(cp.ROBOTS))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--batch", type=int, default=4096)
    ap.add_argument("--parallel", type=int, default=16384)
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    ensure_venv(DEFAULT_VENV)
    subprocess.check_call(["cargo", "build", "--profile", "dist", "-q", "-p", "urdyn-cli"], cwd=ROOT)
    urdyn = os.path.join(ROOT, "target", "dist", "urdyn")
    pin = cp.build_pinocchio_bench()
    py = os.path.join(DEFAULT_VENV, "bin", "python")
    cpu = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), "?")
    rows, par_rows = [], []
    for name in args.robots.split(","):
        path = cp.robot_path(name)
        best = {side: {k: float("inf") for k in KEYS} for side in ("batch", "scalar", "pin")}
        par = {side: {k: float("inf") for k in ("rnea", "aba")} for side in ("u1", "u2", "pin2")}
        lanes = simd = None
        for _ in range(args.rounds):
            t, meta = urdyn_times(urdyn, path, ["--batch", str(args.batch), "--threads", "1"])
            lanes, simd = meta["lanes"], meta["simd"]
            for k in KEYS:
                best["batch"][k] = min(best["batch"][k], t[k])
            t, _ = urdyn_times(urdyn, path, [])
            for k in KEYS:
                best["scalar"][k] = min(best["scalar"][k], t[k])
            t = pinocchio_times(pin, path)
            for k in KEYS:
                best["pin"][k] = min(best["pin"][k], t[k])
            for side, threads in (("u1", "1"), ("u2", "2")):
                t, _ = urdyn_times(urdyn, path, ["--batch", str(args.parallel), "--threads", threads])
                for k in ("rnea", "aba"):
                    par[side][k] = min(par[side][k], t[k])
            t = json.loads(subprocess.check_output([py, "-c", PARALLEL, path, str(args.parallel), "2", "3"]))
            for k in ("rnea", "aba"):
                par["pin2"][k] = min(par["pin2"][k], t[k])
        rows.append((name, best))
        par_rows.append((name, par))
    print(f"CPU: {cpu}; urdyn batch: {lanes} lanes ({simd}), N = {args.batch}; min of {args.rounds} alternating rounds; ns per state")
    if args.markdown:
        print("\n| robot | key | batch | scalar loop | Pinocchio loop | batch / scalar | Pinocchio / batch |")
        print("|---|---|---|---|---|---|---|")
    for name, best in rows:
        for k in KEYS:
            b, s, p = best["batch"][k], best["scalar"][k], best["pin"][k]
            if args.markdown:
                print(f"| {name} | {k} | {b:.0f} | {s:.0f} | {p:.0f} | {b / s:.2f} | {p / b:.2f}× |")
            else:
                print(f"{name:>14} {k:<18} batch {b:8.0f}  scalar {s:8.0f}  pinocchio {p:8.0f}  Pinocchio/batch {p / b:5.2f}x")
    print(f"\nTwo threads, N = {args.parallel}: urdyn batch vs Pinocchio's rneaInParallel / abaInParallel (2 threads), ns per state")
    if args.markdown:
        print("\n| robot | key | urdyn 1 thread | urdyn 2 threads | scaling | Pinocchio 2 threads | Pinocchio / urdyn |")
        print("|---|---|---|---|---|---|---|")
    for name, par in par_rows:
        for k in ("rnea", "aba"):
            u1, u2, p2 = par["u1"][k], par["u2"][k], par["pin2"][k]
            if args.markdown:
                print(f"| {name} | {k} | {u1:.0f} | {u2:.0f} | {u1 / u2:.2f}× | {p2:.0f} | {p2 / u2:.2f}× |")
            else:
                print(f"{name:>14} {k:<6} urdyn 1t {u1:7.0f}  2t {u2:7.0f} (x{u1 / u2:.2f})  pinocchio 2t {p2:7.0f}  ratio {p2 / u2:.2f}")


if __name__ == "__main__":
    main()
