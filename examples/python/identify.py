"""Identifying panda's inertial parameters by least squares with the joint-torque regressor.

τ = Y(q, q̇, q̈) π is linear in the inertial parameters π (10 per body:
``Model.dynamic_parameters()``). A "true" panda has different link masses (each link's ten
parameters scaled by a factor in [0.8, 1.25]); its torques along an exciting trajectory are
the measurements (optionally with noise). Two estimates:

1. the link masses (one scale per link, the URDF's shapes kept): a least-squares problem with
   one column Y_b π_b per link;
2. all 10·nb parameters: least squares on the stacked regressor. Only some combinations of
   them change any torque (the base parameters); the rank says how many, and each parameter
   that is identifiable on its own (its unit vector in the row space of Y) is reported with
   its error.

    pip install ./crates/urdyn-py example-robot-data
    python examples/python/identify.py [--urdf panda.urdf] [--noise 0]

Exits 1 if a recovered identifiable mass is off by more than 1 %.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from perturbed_panda import problem  # noqa: E402

NAMES = ["m", "m·cx", "m·cy", "m·cz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdf", default=None)
    ap.add_argument("--states", type=int, default=300)
    ap.add_argument("--noise", type=float, default=0.0, help="standard deviation of torque noise, N·m")
    args = ap.parse_args()
    m, p0, true_scale, truth, q, qd, qdd = problem(args.urdf, args.states)
    bodies = len(p0) // 10
    p_true = p0 * np.repeat(true_scale, 10)
    tau = truth.rnea_batch(q, qd, qdd)
    if args.noise:
        tau = tau + np.random.default_rng(2).normal(0.0, args.noise, tau.shape)
    Y = np.concatenate([m.torque_regressor(q[k], qd[k], qdd[k]) for k in range(args.states)])  # (N·nv, 10·nb)
    t = tau.reshape(-1)

    # 1. One scale per link.
    A = np.stack([Y[:, 10 * b:10 * b + 10] @ p0[10 * b:10 * b + 10] for b in range(bodies)], axis=1)
    norms = np.linalg.norm(A, axis=0)
    identifiable = norms > 1e-9 * norms.max()
    s = np.zeros(bodies)
    s[identifiable] = np.linalg.lstsq(A[:, identifiable], t, rcond=None)[0]
    masses0 = p0[0::10]
    worst = 0.0
    print("1. link masses (one scale per link)")
    print(f"{'body':>4} {'true kg':>10} {'estimate kg':>12} {'error':>9}")
    for b in range(bodies):
        if not identifiable[b] or masses0[b] == 0:
            print(f"{b:4d} {masses0[b] * true_scale[b]:10.4f} {'—':>12}   no torque depends on it")
            continue
        err = abs(s[b] / true_scale[b] - 1)
        worst = max(worst, err)
        print(f"{b:4d} {masses0[b] * true_scale[b]:10.4f} {masses0[b] * s[b]:12.4f} {100 * err:8.4f}%")

    # 2. All parameters.
    pi, _, rank, sv = np.linalg.lstsq(Y, t, rcond=None)
    _, _, vt = np.linalg.svd(Y, full_matrices=False)
    row_space = vt[:rank]
    alone = np.linalg.norm(row_space, axis=0) > 1 - 1e-9  # e_k in the row space of Y
    print(f"\n2. all {len(p0)} parameters: rank {rank} (base parameters), torque residual "
          f"{np.abs(Y @ pi - t).max():.2e} N·m; identifiable on their own:")
    for k in np.flatnonzero(alone):
        b, j = divmod(k, 10)
        print(f"   body {b} {NAMES[j]:>5}: true {p_true[k]: .6f}, estimate {pi[k]: .6f}, error {abs(pi[k] - p_true[k]):.2e}")
    print(f"\nlargest error of an identifiable mass: {100 * worst:.4f} %")
    sys.exit(0 if worst <= 0.01 else 1)


if __name__ == "__main__":
    main()
