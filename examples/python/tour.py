"""The README tour in Python: load a robot, M/C/g, the equation of motion, a closed form vs the
recursive algorithms on a planar arm, a batch, and (with matplotlib) a plot.

    pip install ./crates/urdyn-py
    python examples/python/tour.py [--no-plot]
"""

import argparse
import os
import time

import numpy as np

import urdyn

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    m = urdyn.Model.from_urdf(os.path.join(ROOT, "robots", "planar_3r.urdf"))
    print(m, "joints:", m.joint_names)
    q, qd, qdd = np.array([0.3, -0.5, 0.8]), np.array([0.1, 0.2, -0.3]), np.zeros(3)
    M, C, g = m.mass_matrix(q), m.coriolis_matrix(q, qd), m.gravity_torques(q)
    tau = m.rnea(q, qd, qdd)
    print("M =\n", M, "\ng =", g)
    print("M qdd + C qd + g - tau =", np.abs(M @ qdd + C @ qd + g - tau).max())
    print("forward_dynamics(rnea(qdd)) - qdd =", np.abs(m.forward_dynamics(q, qd, tau) - qdd).max())

    print("\nclosed form vs recursive (planar_3r):")
    print(urdyn.derive(m, symbolic=True).text.splitlines()[0])
    print(urdyn.compare(m, states=20)["table"])

    n = 100_000
    Q = np.stack([m.random_configuration(k) for k in range(64)])[np.arange(n) % 64]
    QD = np.random.default_rng(0).normal(size=(n, m.nv))
    start = time.perf_counter()
    T = m.rnea_batch(Q, QD, np.zeros((n, m.nv)))
    print(f"rnea_batch of {n} states: {time.perf_counter() - start:.3f} s, shape {T.shape}")

    if not args.no_plot:
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed: no plot")
            return
        angles = np.linspace(-np.pi, np.pi, 200)
        gs = np.array([m.gravity_torques([a, 0.0, 0.0]) for a in angles])
        plt.plot(angles, gs)
        plt.xlabel("q1 (rad)")
        plt.ylabel("g(q) (N·m)")
        plt.legend(m.joint_names)
        out = os.path.join(os.getcwd(), "gravity_torques.png")
        plt.savefig(out)
        print("plot:", out)


if __name__ == "__main__":
    main()
