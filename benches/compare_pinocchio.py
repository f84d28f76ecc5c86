#!/usr/bin/env python3
"""Side-by-side speed: urdyn against Pinocchio (C++), ratio per algorithm and robot.

Both sides are timed the same way in one run, alternating: 64 seeded random states, a
warm-up, batches of ~10 ms, median ns per call (`urdyn bench --json` and
benches/pinocchio_bench.cpp). Pinocchio is compiled here with g++ -O3 -DNDEBUG against the
headers of the pip package `pin` (header-only: no template-instantiation library, so the
compiler sees everything, as in Pinocchio's own benchmarks); Eigen and urdfdom headers come
from Debian (installed with apt-get if missing). There is no Python in either timed loop, so
no binding overhead to account for; each call on both sides includes writing its outputs
into preallocated data (Pinocchio's CRBA also symmetrises M, as urdyn returns the full M).

Usage: python3 benches/compare_pinocchio.py [--robots ur5,panda,solo12,talos_full_v2] [--rounds 3] [--markdown]
       [--floating-base] [--keys core|derivatives|KEY,KEY,...]

`--robots` takes example-robot-data names, URDF paths, and generated models `chain:N` / `tree:N`
(N revolute joints with generic axes, written by benches/generate_models.py into
target/bench-models/); `--robots sizes` is the sweep of benches/README.md (chains and binary
trees of 6, 12, 25, 50, 100 and 200 joints).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "pinocchio"))
from pinenv import DEFAULT_VENV, ROOT, cmeel_prefix, ensure_venv, robot_dir  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from generate_models import generate  # noqa: E402

ROBOTS = {
    "ur5": "ur_description/urdf/ur5_robot.urdf",
    "panda": "panda_description/urdf/panda.urdf",
    "solo12": "solo_description/robots/solo12.urdf",
    "talos_full_v2": "talos_data/robots/talos_full_v2.urdf",
}
CORE_KEYS = ["fk", "jacobian", "jacobian_alternating", "rnea", "crba", "gravity", "nle", "coriolis", "aba"]
SIZES = ",".join(f"{shape}:{n}" for shape in ("chain", "tree") for n in (6, 12, 25, 50, 100, 200))
DERIVATIVE_KEYS = ["rnea_derivatives", "rnea_derivatives_full", "aba_derivatives", "minv", "com", "jacobian_com", "ccrba"]


def jacobian_frames(urdyn, path, floating_base):
    """The two link frames urdyn's `jacobian` / `jacobian_alternating` use and the contact frames
    of `constrained_aba` (comma-separated), for the C++ side."""
    out = json.loads(subprocess.check_output([urdyn, "bench", path, "--json", "--mimic", "independent", "--keys", "fk,constrained_aba",
                                              "--batches", "1", "--batch-ms", "0.1"] + (["--floating-base"] if floating_base else [])))
    return out["frames"] + [",".join(out["contact_frames"])]


def build_pinocchio_bench():
    return build_against_pinocchio(os.path.join(ROOT, "benches", "pinocchio_bench.cpp"),
                                   os.path.join(ROOT, "target", "pinocchio_bench"))


def build_against_pinocchio(src, out):
    """Compiles the C++ program `src` against the venv's Pinocchio headers and libraries into
    `out` (g++ -O3 -DNDEBUG), unless `out` is newer than `src`."""
    if os.path.exists(out) and os.path.getmtime(out) > os.path.getmtime(src):
        return out
    if not os.path.exists("/usr/include/eigen3/Eigen") or not os.path.exists("/usr/include/urdf_model/model.h"):
        subprocess.check_call(["apt-get", "install", "-y", "-qq", "libeigen3-dev", "liburdfdom-headers-dev"])
    p = cmeel_prefix()
    defs = ["-DBOOST_MPL_LIMIT_LIST_SIZE=30", "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30", "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
            "-DBOOST_FUSION_INVOKE_MAX_ARITY=12", "-DPINOCCHIO_WITH_URDFDOM", "-DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3",
            "-DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0", "-DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0"]
    os.makedirs(os.path.dirname(out), exist_ok=True)
    print(f"compiling {os.path.relpath(src, ROOT)} (g++ -O3 -DNDEBUG) ...", file=sys.stderr)
    subprocess.check_call([shutil.which("g++") or "g++", "-O3", "-DNDEBUG", "-std=c++17", *defs, f"-I{p}/include", "-I/usr/include/eigen3",
                           src, "-o", out, f"-L{p}/lib", "-lpinocchio_default", "-lpinocchio_parsers", "-lurdfdom_model", f"-Wl,-rpath,{p}/lib"])
    return out


def robot_path(name):
    """An example-robot-data robot, a URDF path, or a generated `chain:N` / `tree:N`."""
    shape, _, n = name.partition(":")
    if shape in ("chain", "tree") and n.isdigit():
        out = os.path.join(ROOT, "target", "bench-models", f"{shape}_{n}.urdf")
        os.makedirs(os.path.dirname(out), exist_ok=True)
        with open(out, "w") as fh:
            fh.write(generate(shape, int(n)))
        return out
    return os.path.join(robot_dir(), ROBOTS.get(name, name))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--robots", default=",".join(ROBOTS))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--batches", type=int, default=20)
    ap.add_argument("--venv", default=DEFAULT_VENV)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--floating-base", action="store_true", help="free-flyer root on both sides")
    ap.add_argument("--keys", default="core", help="core, derivatives, or a comma-separated list of bench keys")
    args = ap.parse_args()
    KEYS = {"core": CORE_KEYS, "derivatives": DERIVATIVE_KEYS}.get(args.keys) or args.keys.split(",")
    ensure_venv(args.venv)
    pin_bench = build_pinocchio_bench()
    # The `dist` profile (thin LTO, one codegen unit), as the figures in benches/README.md.
    subprocess.check_call(["cargo", "build", "--profile", "dist", "-q", "-p", "urdyn-cli"], cwd=ROOT)
    urdyn = os.path.join(ROOT, "target", "dist", "urdyn")
    rows = []
    for name in (SIZES if args.robots == "sizes" else args.robots).split(","):
        path = robot_path(name)
        best_u, best_p = {}, {}
        frames = jacobian_frames(urdyn, path, args.floating_base)
        for _ in range(args.rounds):  # alternate the two, keep each one's best median
            floating = ["--floating-base"] if args.floating_base else []
            u = json.loads(subprocess.check_output([urdyn, "bench", path, "--json", "--mimic", "independent", "--batches", str(args.batches),
                                                    "--keys", ",".join(KEYS)] + floating))
            p = json.loads(subprocess.check_output([pin_bench, path, str(args.batches), "10", "floating" if args.floating_base else "fixed",
                                                    "all", "-1", *frames]))
            for k in KEYS:
                best_u[k] = min(best_u.get(k, float("inf")), u["results"][k]["median_ns"])
                # Keys of urdyn's own (rnea_derivatives_ad) have no Pinocchio counterpart.
                if k in p["results"]:
                    best_p[k] = min(best_p.get(k, float("inf")), p["results"][k]["median_ns"])
        rows.append((name, u["nv"], best_u, best_p))
    if args.markdown:
        print("| robot (nv) | " + " | ".join(KEYS) + " |")
        print("|---|" + "---|" * len(KEYS))
        for name, nv, bu, bp in rows:
            print(f"| {name} ({nv}) | " + " | ".join(f"{bu[k] / bp[k]:.2f} ({bu[k]:.0f}/{bp[k]:.0f})" if k in bp else f"— ({bu[k]:.0f}/—)"
                                                   for k in KEYS) + " |")
        print("\nratio = urdyn / Pinocchio median ns per call (urdyn ns / Pinocchio ns in brackets; — where Pinocchio has no such call)")
    else:
        print(f"{'robot':<16}{'algorithm':<18}{'urdyn ns':>10}{'pin ns':>10}{'ratio':>8}")
        for name, nv, bu, bp in rows:
            for k in KEYS:
                if k in bp:
                    print(f"{name + f' ({nv})':<16}{k:<18}{bu[k]:>10.0f}{bp[k]:>10.0f}{bu[k] / bp[k]:>8.2f}")
                else:
                    print(f"{name + f' ({nv})':<16}{k:<18}{bu[k]:>10.0f}{'—':>10}{'—':>8}")
    worst = max((bu[k] / bp[k] for _, _, bu, bp in rows for k in KEYS if k in bp), default=float("nan"))
    print(f"\nworst ratio {worst:.2f}")


if __name__ == "__main__":
    main()
