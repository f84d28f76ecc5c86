#!/usr/bin/env python3
"""Forward + backward of inverse dynamics on a batch of panda states: ``urdyn.torch.rnea``
against adam-robotics' PyTorch back-end and its JAX back-end (jit-compiled; compile time
reported apart), and ``urdyn.jax.rnea`` under jit, in one run, alternating.

What each side computes per batch: τ = M(q) q̈ + h(q, q̇) for N states of the fixed-base arm
(panda's 7 joints, the fingers fixed in the URDF text both sides load)
(urdyn: ``rnea``; adam, which has no inverse dynamics with accelerations: ``mass_matrix`` and
``bias_force`` with the base fixed at the identity and at rest, τ = M_jj q̈ + h_j), then the
gradient of Σ τ with respect to q, q̇ and q̈. The two sides' τ are compared before timing.

    pip install ./crates/urdyn-py torch jax "adam-robotics[pytorch,jax]==0.5.0" example-robot-data
    python benches/autodiff_bench.py [--states 4096] [--rounds 3]
"""
import argparse
import os
import re
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "python"))
from perturbed_panda import panda_urdf  # noqa: E402

import urdyn  # noqa: E402


def best(f, rounds, inner=1):
    t = []
    for _ in range(rounds):
        s = time.perf_counter()
        for _ in range(inner):
            f()
        t.append((time.perf_counter() - s) / inner)
    return min(t)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--states", type=int, default=4096)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--no-adam-jax", action="store_true",
                    help="leave out adam's JAX back-end (with array-api-compat 1.11.2-1.16.0 and jax 0.10.2 "
                         "it fails inside vmap: 'SingleDeviceSharding' object has no attribute 'spec')")
    args = ap.parse_args()
    import jax
    jax.config.update("jax_enable_x64", True)
    import jax.numpy as jnp
    import torch
    import adam.jax
    import adam.pytorch

    import urdyn.jax as uj
    import urdyn.torch as ut

    # The 7-joint arm, the fingers fixed (adam's PyTorch back-end fails on prismatic joints),
    # the same URDF text on both sides.
    urdf = re.sub(r'(<joint name="panda_finger_joint\d" )type="prismatic"', r'\1type="fixed"', open(panda_urdf()).read())
    m = urdyn.Model.from_urdf_string(urdf)
    assert m.nv == 7, m.joint_names
    n, nv = args.states, m.nv
    rng = np.random.default_rng(0)
    Q = np.stack([m.random_configuration(k) for k in range(n)])
    QD, QDD = rng.uniform(-1, 1, (n, nv)), rng.uniform(-1, 1, (n, nv))
    g6 = np.concatenate([m.gravity, np.zeros(3)])

    # urdyn.torch
    tq, tqd, tqdd = (torch.tensor(x, requires_grad=True) for x in (Q, QD, QDD))

    def urdyn_torch():
        for t in (tq, tqd, tqdd):
            t.grad = None
        ut.rnea(m, tq, tqd, tqdd).sum().backward()

    # adam, PyTorch back-end (batched)
    kd = adam.pytorch.KinDynComputationsBatch(urdf, m.joint_names, dtype=torch.float64, gravity=torch.tensor(g6))
    H = torch.eye(4, dtype=torch.float64).expand(n, 4, 4)
    zero6 = torch.zeros(n, 6, dtype=torch.float64)
    aq, aqd, aqdd = (torch.tensor(x, requires_grad=True) for x in (Q, QD, QDD))

    def adam_tau_torch(q, qd, qdd):
        M = kd.mass_matrix(H, q)[:, 6:, 6:]
        h = kd.bias_force(H, q, zero6, qd)[:, 6:]
        return torch.einsum("nij,nj->ni", M, qdd) + h

    def adam_torch():
        for t in (aq, aqd, aqdd):
            t.grad = None
        adam_tau_torch(aq, aqd, aqdd).sum().backward()

    # adam, JAX back-end (jit of vmap of value and gradient)
    kj = adam.jax.KinDynComputations(urdf, m.joint_names, gravity=jnp.asarray(g6))
    I4, z6 = jnp.eye(4), jnp.zeros(6)

    def adam_tau_one(q, qd, qdd):
        return kj.mass_matrix(I4, q)[6:, 6:] @ qdd + kj.bias_force(I4, q, z6, qd)[6:]

    adam_jax_fn = jax.jit(jax.vmap(jax.grad(lambda q, qd, qdd: adam_tau_one(q, qd, qdd).sum(), argnums=(0, 1, 2))))
    urdyn_jax_fn = jax.jit(jax.grad(lambda q, qd, qdd: uj.rnea(m, q, qd, qdd).sum(), argnums=(0, 1, 2)))
    jq, jqd, jqdd = (jnp.asarray(x) for x in (Q, QD, QDD))

    # The same τ on both sides.
    tau_u = m.rnea_batch(Q, QD, QDD)
    tau_a = adam_tau_torch(aq, aqd, aqdd).detach().numpy()
    sides = [("adam torch", tau_a)]
    if not args.no_adam_jax:
        sides.append(("adam jax", np.asarray(jax.vmap(adam_tau_one)(jq, jqd, jqdd))))
    for name, tau in sides:
        err = np.abs(tau - tau_u).max() / (1 + np.abs(tau_u).max())
        print(f"{name}: τ differs from urdyn's by {err:.1e} (relative)")
        assert err < 1e-9, name

    adam_compile = float("nan")
    if not args.no_adam_jax:
        s = time.perf_counter()
        jax.block_until_ready(adam_jax_fn(jq, jqd, jqdd))
        adam_compile = time.perf_counter() - s
    s = time.perf_counter()
    jax.block_until_ready(urdyn_jax_fn(jq, jqd, jqdd))
    urdyn_jit = time.perf_counter() - s

    rows = {"urdyn.torch": [], "adam torch": [], "adam jax (jit)": [], "urdyn.jax (jit)": []}
    if args.no_adam_jax:
        del rows["adam jax (jit)"]
    for _ in range(args.rounds):  # alternating
        rows["urdyn.torch"].append(best(urdyn_torch, 1, 3))
        rows["adam torch"].append(best(adam_torch, 1, 1))
        if not args.no_adam_jax:
            rows["adam jax (jit)"].append(best(lambda: jax.block_until_ready(adam_jax_fn(jq, jqd, jqdd)), 1, 3))
        rows["urdyn.jax (jit)"].append(best(lambda: jax.block_until_ready(urdyn_jax_fn(jq, jqd, jqdd)), 1, 3))
    cpu = next((line.split(":")[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), "?")
    print(f"\n{cpu}, {os.cpu_count()} CPUs; panda, {n} states, forward + backward of Σ τ, best of {args.rounds} rounds")
    print(f"adam jax: first call (trace + compile) {adam_compile:.1f} s; urdyn.jax first call {urdyn_jit:.2f} s")
    base = min(rows["urdyn.torch"])
    for k, v in rows.items():
        print(f"{k:>16}: {1e3 * min(v):10.2f} ms per batch  ({min(v) / base:7.1f} × urdyn.torch)")


if __name__ == "__main__":
    main()
