"""Learning link masses by gradient descent through urdyn.torch.rnea.

A "true" panda differs from the URDF in its link masses (each link's ten inertial parameters
scaled by a factor in [0.8, 1.25], as for a denser or lighter part of the same shape). The
torques of the true robot along an exciting trajectory are the measurements; starting from the
URDF's parameters, Adam adjusts one log-scale per link so that ``urdyn.torch.rnea`` with the
scaled parameters reproduces them. Gradients with respect to the parameters come from the
joint-torque regressor, exactly (no finite differences).

    pip install ./crates/urdyn-py torch example-robot-data
    python examples/python/learn_masses_torch.py [--urdf panda.urdf] [--steps 400]

Prints each link's true, initial and recovered mass; exits 1 if any identifiable link's
recovered mass is off by more than 1 %.
"""

import argparse
import os
import sys

import numpy as np
import torch

import urdyn.torch as ut

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from perturbed_panda import problem  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdf", default=None)
    ap.add_argument("--states", type=int, default=300)
    ap.add_argument("--steps", type=int, default=400)
    args = ap.parse_args()
    m, p0, true_scale, truth, q, qd, qdd = problem(args.urdf, args.states)
    bodies = len(p0) // 10
    tau = torch.from_numpy(truth.rnea_batch(q, qd, qdd))
    Q, QD, QDD = (torch.from_numpy(x) for x in (q, qd, qdd))
    base = torch.from_numpy(p0)

    # Links whose scale does not change any torque on this trajectory cannot be learned from
    # it: the column of the scale-sensitivity (Y · p0 per link) tells which.
    sens = np.stack([sum(np.abs(m.torque_regressor(q[k], qd[k], qdd[k])[:, 10 * b:10 * b + 10] @ p0[10 * b:10 * b + 10]).sum()
                         for k in range(0, args.states, 10)) for b in range(bodies)])
    identifiable = sens > 1e-6 * sens.max()

    log_scale = torch.zeros(bodies, dtype=torch.float64, requires_grad=True)
    opt = torch.optim.Adam([log_scale], lr=0.05)
    for step in range(args.steps):
        opt.zero_grad()
        params = base * torch.exp(log_scale).repeat_interleave(10)
        loss = (ut.rnea(m, Q, QD, QDD, parameters=params) - tau).square().mean()
        loss.backward()
        opt.step()
        if step % 100 == 0 or step == args.steps - 1:
            print(f"step {step:4d}  loss {loss.item():.3e}")

    masses0 = p0[0::10]
    learned = masses0 * torch.exp(log_scale).detach().numpy()
    worst = 0.0
    print(f"\n{'body':>4} {'true kg':>10} {'URDF kg':>10} {'learned kg':>11} {'error':>8}")
    for b in range(bodies):
        err = abs(learned[b] / (masses0[b] * true_scale[b]) - 1) if masses0[b] > 0 else 0.0
        note = "" if identifiable[b] else "  (no torque depends on it: not identifiable)"
        print(f"{b:4d} {masses0[b] * true_scale[b]:10.4f} {masses0[b]:10.4f} {learned[b]:11.4f} {100 * err:7.3f}%{note}")
        if identifiable[b] and masses0[b] > 0:
            worst = max(worst, err)
    print(f"\nlargest error of an identifiable mass: {100 * worst:.3f} %")
    sys.exit(0 if worst <= 0.01 else 1)


if __name__ == "__main__":
    main()
