"""Per-call time from Python of urdyn's bindings against Pinocchio's, called the same way
(numpy float64 inputs, a preallocated model/data), alternating in one run; and rnea_batch of
10 000 states against a Python loop over pin.rnea.

    python benches/python_bench.py [--robot panda] [--rounds 5]   # in a venv with urdyn and pin

Prints median ns per call (best of the rounds) and the ratios.
"""

import argparse
import glob
import os
import sys
import timeit

import numpy as np


def robot_path(name):
    import pinocchio  # noqa: F401

    rel = {"panda": "panda_description/urdf/panda.urdf", "ur5": "ur_description/urdf/ur5_robot.urdf",
           "solo12": "solo_description/robots/solo12.urdf", "talos": "talos_data/robots/talos_full_v2.urdf"}[name]
    for site in sys.path:
        c = glob.glob(os.path.join(site, "cmeel.prefix", "share", "example-robot-data", "robots", rel))
        if c:
            return c[0]
    sys.exit("example-robot-data is not installed")


def per_call(f, number):
    return min(timeit.repeat(f, number=number, repeat=5)) / number * 1e9


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--robot", default="panda")
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    import pinocchio as pin

    import urdyn

    path = robot_path(args.robot)
    m = urdyn.Model.from_urdf(path, mimic="independent")
    pm = pin.buildModelFromUrdf(path)
    pd = pm.createData()
    assert m.nv == pm.nv and m.nq == pm.nq, "this robot needs the q maps of the tests (continuous joints)"
    rng = np.random.default_rng(1)
    q = m.random_configuration(1)
    v, a = rng.normal(size=(2, m.nv))
    tau = m.rnea(q, v, a)
    # Same order on both sides for these robots (checked): the same numbers go in.
    pairs = {
        "rnea": (lambda: m.rnea(q, v, a), lambda: pin.rnea(pm, pd, q, v, a)),
        "mass_matrix / crba": (lambda: m.mass_matrix(q), lambda: pin.crba(pm, pd, q)),
        "aba": (lambda: m.aba(q, v, tau), lambda: pin.aba(pm, pd, q, v, tau)),
    }
    best = {k: [float("inf"), float("inf")] for k in pairs}
    for _ in range(args.rounds):
        for k, (fu, fp) in pairs.items():
            best[k][0] = min(best[k][0], per_call(fu, 20000))
            best[k][1] = min(best[k][1], per_call(fp, 20000))
    print(f"{args.robot} (nv = {m.nv}), ns per call from Python, best of {args.rounds} alternating rounds:")
    print(f"  {'call':<20}{'urdyn':>10}{'pinocchio':>12}{'ratio':>8}")
    for k, (u, p) in best.items():
        print(f"  {k:<20}{u:>10.0f}{p:>12.0f}{u / p:>8.2f}")
    n = 10_000
    Q = np.stack([m.random_configuration(k) for k in range(n)])
    V, A = rng.normal(size=(2, n, m.nv))
    t_batch = min(timeit.repeat(lambda: m.rnea_batch(Q, V, A), number=3, repeat=5)) / 3
    t_loop = min(timeit.repeat(lambda: [pin.rnea(pm, pd, Q[k], V[k], A[k]) for k in range(n)], number=1, repeat=3))
    print(f"  rnea_batch of {n}: {t_batch * 1e3:.2f} ms; Python loop over pin.rnea: {t_loop * 1e3:.2f} ms; "
          f"speed-up {t_loop / t_batch:.1f}x ({os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
