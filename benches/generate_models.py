#!/usr/bin/env python3
"""Writes URDFs of generated kinematic trees for the size sweep of benches/README.md.

    python3 benches/generate_models.py chain 50 OUT.urdf [--seed 1]
    python3 benches/generate_models.py tree 63 OUT.urdf

`chain N`: N revolute joints in series. `tree N`: N revolute joints in a binary tree (joint k
hangs from joint (k - 1) // 2, breadth-first, so the depth is ⌊log₂ N⌋ + 1). Every joint has a
generic unit axis (not a principal axis), a generic origin (offset and rpy), and every link a
generic mass, centre of mass and full inertia tensor (positive definite, triangle inequality
held), drawn from a seeded generator so the same arguments always give the same file. No
Python dependency beyond the standard library.
"""
import argparse
import math
import random


def inertia(rng):
    """A physically valid inertia tensor: R diag(a, b, c) Rᵀ with a, b, c obeying the triangle
    inequality, as the six URDF numbers."""
    while True:
        a, b, c = (rng.uniform(0.01, 0.1) for _ in range(3))
        if a + b > c and b + c > a and a + c > b:
            break
    r = rotation(rng.uniform(-math.pi, math.pi), rng.uniform(-1.5, 1.5), rng.uniform(-math.pi, math.pi))
    d = (a, b, c)
    m = [[sum(r[i][k] * d[k] * r[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    return m[0][0], m[0][1], m[0][2], m[1][1], m[1][2], m[2][2]


def rotation(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


def unit(rng):
    while True:
        v = [rng.gauss(0, 1) for _ in range(3)]
        n = math.sqrt(sum(x * x for x in v))
        if n > 0.1:
            return [x / n for x in v]


def generate(shape, n, seed=1):
    if shape not in ("chain", "tree") or n < 1:
        raise ValueError("shape must be chain or tree and n at least 1")
    rng = random.Random(seed)
    f = lambda x: f"{x:.9g}"  # noqa: E731
    out = [f'<?xml version="1.0"?>\n<robot name="{shape}_{n}">', '  <link name="base"/>']
    for k in range(1, n + 1):
        ixx, ixy, ixz, iyy, iyz, izz = inertia(rng)
        com = [rng.uniform(-0.1, 0.1) for _ in range(3)]
        out.append(
            f'  <link name="l{k}"><inertial><origin xyz="{f(com[0])} {f(com[1])} {f(com[2])}"/>'
            f'<mass value="{f(rng.uniform(0.5, 2.0))}"/><inertia ixx="{f(ixx)}" ixy="{f(ixy)}" ixz="{f(ixz)}" '
            f'iyy="{f(iyy)}" iyz="{f(iyz)}" izz="{f(izz)}"/></inertial></link>'
        )
        parent = "base" if k == 1 else (f"l{k - 1}" if shape == "chain" else f"l{k // 2}")
        xyz = [rng.uniform(-0.2, 0.2) for _ in range(3)]
        rpy = [rng.uniform(-math.pi, math.pi) for _ in range(3)]
        axis = unit(rng)
        out.append(
            f'  <joint name="j{k}" type="revolute"><parent link="{parent}"/><child link="l{k}"/>'
            f'<origin xyz="{" ".join(map(f, xyz))}" rpy="{" ".join(map(f, rpy))}"/>'
            f'<axis xyz="{" ".join(map(f, axis))}"/><limit lower="-3.14" upper="3.14" effort="100" velocity="10"/></joint>'
        )
    out.append("</robot>\n")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("shape", choices=["chain", "tree"])
    ap.add_argument("n", type=int, help="number of revolute joints (≥ 1)")
    ap.add_argument("out", help="URDF file to write")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    with open(args.out, "w") as fh:
        fh.write(generate(args.shape, args.n, args.seed))


if __name__ == "__main__":
    main()
