"""Per-call time from Python of urdyn's bindings against Pinocchio's, called the same way
(numpy float64 inputs, a preallocated model/data), alternating in one run; and rnea_batch of
100 000 states (SIMD lanes and all cores, into a preallocated `out=`) against a Python loop over
pin.rnea and against pin.rneaInParallel on as many threads (its inputs column-major
(nq, N), as it takes them; the conversion is not timed).

    python benches/python_bench.py [--robot panda] [--rounds 5]   # in a venv with urdyn and pin
    python benches/python_bench.py --autodiff [--states 4096]     # urdyn.torch / urdyn.jax vs adam

Prints median ns per call (best of the rounds) and the ratios. ``--autodiff`` runs
``benches/autodiff_bench.py`` instead (forward + backward through PyTorch and JAX).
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
    if "--autodiff" in sys.argv:
        sys.argv.remove("--autodiff")
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import autodiff_bench

        return autodiff_bench.main()
    ap = argparse.ArgumentParser()
    ap.add_argument("--autodiff", action="store_true", help="run benches/autodiff_bench.py (its own options)")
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
    n = 100_000
    Q = np.stack([m.random_configuration(k) for k in range(n)])
    V, A = rng.normal(size=(2, n, m.nv))
    out = np.empty((n, m.nv))
    threads = os.cpu_count()
    pool = pin.ModelPool(pm, threads)
    Qt, Vt, At = (np.asfortranarray(x.T) for x in (Q, V, A))
    tau_pin = np.zeros((m.nv, n), order="F")
    t_batch = t_par = float("inf")
    for _ in range(args.rounds):  # alternating
        t_batch = min(t_batch, min(timeit.repeat(lambda: m.rnea_batch(Q, V, A, out=out), number=1, repeat=3)))
        t_par = min(t_par, min(timeit.repeat(lambda: pin.rneaInParallel(threads, pool, Qt, Vt, At, tau_pin),
                                             number=1, repeat=3)))
    assert np.abs(out - tau_pin.T).max() < 1e-8 * (1 + np.abs(out).max()), "rnea_batch and rneaInParallel disagree"
    t_loop = min(timeit.repeat(lambda: [pin.rnea(pm, pd, Q[k], V[k], A[k]) for k in range(n)], number=1, repeat=2))
    print(f"  rnea_batch of {n} ({threads} threads): {t_batch * 1e3:.2f} ms ({t_batch / n * 1e9:.0f} ns/state); "
          f"pin.rneaInParallel: {t_par * 1e3:.2f} ms (ratio {t_batch / t_par:.2f}); "
          f"Python loop over pin.rnea: {t_loop * 1e3:.1f} ms (speed-up {t_loop / t_batch:.1f}x)")

if __name__ == "__main__":
    main()
