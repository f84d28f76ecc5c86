"""The identification problem both `learn_masses_torch.py` and `identify.py` solve: panda from
example-robot-data, a "true" panda whose links are heavier or lighter (each link's ten
inertial parameters scaled by a factor in [0.8, 1.25], as for a denser part of the same
shape), and an exciting trajectory with the true robot's torques as the measurements."""

import glob
import os
import sys

import numpy as np

import urdyn


def panda_urdf():
    for site in sys.path:
        hits = glob.glob(os.path.join(site, "cmeel.prefix", "share", "example-robot-data", "robots", "panda_description", "urdf", "panda.urdf"))
        if hits:
            return hits[0]
    sys.exit("example-robot-data is not installed (pip install example-robot-data), or pass --urdf")


def trajectory(m, n, seed=0):
    """q, q̇, q̈ of a sum of three sinusoids per joint, sampled at n instants over 10 s
    (analytic derivatives)."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 10.0, n)[:, None]
    amp, freq, phase = rng.uniform(0.3, 1.0, (3, m.nv)), rng.uniform(0.2, 1.2, (3, m.nv)), rng.uniform(0, 2 * np.pi, (3, m.nv))
    w = 2 * np.pi * freq
    q = m.neutral() + sum(amp[k] * np.sin(w[k] * t + phase[k]) for k in range(3))
    qd = sum(amp[k] * w[k] * np.cos(w[k] * t + phase[k]) for k in range(3))
    qdd = sum(-amp[k] * w[k] ** 2 * np.sin(w[k] * t + phase[k]) for k in range(3))
    return q, qd, qdd


def problem(urdf, states):
    """(model, URDF parameters, true scale per body, true model, q, q̇, q̈)."""
    m = urdyn.Model.from_urdf(urdf or panda_urdf(), mimic="independent")
    p0 = m.dynamic_parameters()
    true_scale = np.random.default_rng(1).uniform(0.8, 1.25, len(p0) // 10)
    truth = m.with_dynamic_parameters(p0 * np.repeat(true_scale, 10))
    return (m, p0, true_scale, truth) + trajectory(m, states)
