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
import glob
import os
import sys

import numpy as np
import torch

import urdyn
import urdyn.torch as ut


def panda_urdf():
    for site in sys.path:
        hits = glob.glob(os.path.join(site, "cmeel.prefix", "share", "example-robot-data", "robots", "panda_description", "urdf", "panda.urdf"))
        if hits:
            return hits[0]
    sys.exit("example-robot-data is not installed (pip install example-robot-data), or pass --urdf")


def trajectory(m, n, seed=0):
    """q, q̇, q̈ of a sum of sinusoids per joint, sampled at n instants (analytic derivatives)."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 10.0, n)[:, None]
    amp, freq, phase = rng.uniform(0.3, 1.0, (3, m.nv)), rng.uniform(0.2, 1.2, (3, m.nv)), rng.uniform(0, 2 * np.pi, (3, m.nv))
    q0 = m.neutral()
    q = q0 + sum(amp[k] * np.sin(2 * np.pi * freq[k] * t + phase[k]) for k in range(3))
    qd = sum(amp[k] * 2 * np.pi * freq[k] * np.cos(2 * np.pi * freq[k] * t + phase[k]) for k in range(3))
    qdd = sum(-amp[k] * (2 * np.pi * freq[k]) ** 2 * np.sin(2 * np.pi * freq[k] * t + phase[k]) for k in range(3))
    return q, qd, qdd


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdf", default=None)
    ap.add_argument("--states", type=int, default=300)
    ap.add_argument("--steps", type=int, default=400)
    args = ap.parse_args()
    m = urdyn.Model.from_urdf(args.urdf or panda_urdf(), mimic="independent")
    p0 = m.dynamic_parameters()
    bodies = len(p0) // 10
    rng = np.random.default_rng(1)
    true_scale = rng.uniform(0.8, 1.25, bodies)
    p_true = p0 * np.repeat(true_scale, 10)
    truth = m.with_dynamic_parameters(p_true)

    q, qd, qdd = trajectory(m, args.states)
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
