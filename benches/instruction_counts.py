#!/usr/bin/env python3
"""Instructions per call of urdyn and of Pinocchio (C++), counted by valgrind's callgrind.

Timings on a shared machine move by ±20 %; instruction counts of the same binary on the same
input do not, so a change can be judged without noise. Each side runs its bench harness twice
under `valgrind --tool=callgrind` — once with `--calls N` and once with `--calls 0` for a key
(`urdyn bench --keys K --calls N`, `pinocchio_bench … K N`) — and the difference over N is the
count per call (model loading, state generation and the harness cancel out). The binaries are
the ones `benches/compare_pinocchio.py` times (urdyn's `dist` profile, Pinocchio -O3).

The two runs of one side are separate processes, and the one without calls (loading the model,
the random states) varies by about ±30 000 instructions from run to run (hash seeds): ±150 per
call at the default `--calls 200`, which is 5–10 % of a key of 2 000 instructions. For keys
under ~5 000 instructions per call (fk, jacobian, com on small robots) use `--calls 5000`.

Instruction counts are not time (a vectorised or cache-friendly loop can do more instructions
in less time); benches/README.md reports both.

Usage: python3 benches/instruction_counts.py [--robots ur5,panda,solo12,talos_full_v2|sizes]
       [--keys core|derivatives|KEY,...] [--floating-base] [--calls 200] [--markdown]
       [--against REV] [--urdyn BIN]

`--against REV` compares urdyn with urdyn at the git revision REV instead of Pinocchio (built
in a worktree under target/against/, `dist` profile; or REV is the path of such a binary): the
ratio is this checkout's count over REV's, so a refactoring can be shown to keep the counts.
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "pinocchio"))
from pinenv import DEFAULT_VENV, ROOT, ensure_venv  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_pinocchio as cp  # noqa: E402


def collected(cmd):
    """Total instructions of one run of `cmd` under callgrind."""
    out = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + cmd,
        capture_output=True, text=True, check=True,
    )
    m = re.search(r"Collected : (\d+)", out.stderr)
    if not m:
        sys.exit(f"no instruction count from callgrind for {' '.join(cmd)}:\n{out.stderr}")
    return int(m.group(1))


_baseline = {}


def per_call(make_cmd, calls, base_key):
    """(count with `calls` calls − count with none) / calls; the run without calls does not
    depend on the key, so it is made once per (side, robot)."""
    if base_key not in _baseline:
        _baseline[base_key] = collected(make_cmd(0))
    return (collected(make_cmd(calls)) - _baseline[base_key]) / calls


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--robots", default=",".join(cp.ROBOTS))
    ap.add_argument("--keys", default="core")
    ap.add_argument("--floating-base", action="store_true")
    ap.add_argument("--calls", type=int, default=200)
    ap.add_argument("--venv", default=DEFAULT_VENV)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--against", metavar="REV", help="compare with urdyn at this git revision")
    ap.add_argument("--urdyn", metavar="BIN", help="this urdyn binary instead of building target/dist/urdyn")
    args = ap.parse_args()
    keys = {"core": cp.CORE_KEYS, "derivatives": cp.DERIVATIVE_KEYS}.get(args.keys) or args.keys.split(",")
    ensure_venv(args.venv)
    if args.urdyn:
        urdyn = os.path.abspath(args.urdyn)
    else:
        subprocess.check_call(["cargo", "build", "--profile", "dist", "-q", "-p", "urdyn-cli"], cwd=ROOT)
        urdyn = os.path.join(ROOT, "target", "dist", "urdyn")
    other = against(args.against) if args.against else None
    pin_bench = None if other else cp.build_pinocchio_bench()
    base = "floating" if args.floating_base else "fixed"
    rows = []
    for name in (cp.SIZES if args.robots == "sizes" else args.robots).split(","):
        path = cp.robot_path(name)
        frames = cp.jacobian_frames(urdyn, path, args.floating_base)
        u, p = {}, {}
        for k in keys:
            u[k] = per_call(lambda n: [urdyn, "bench", path, "--mimic", "independent", "--keys", k, "--calls", str(n)]
                            + (["--floating-base"] if args.floating_base else []), args.calls, ("urdyn", path))
            if other:
                p[k] = per_call(lambda n: [other, "bench", path, "--mimic", "independent", "--keys", k, "--calls", str(n)]
                                + (["--floating-base"] if args.floating_base else []), args.calls, ("other", path))
            else:
                p[k] = per_call(lambda n: [pin_bench, path, "1", "1", base, k, str(n), *frames], args.calls, ("pin", path))
        rows.append((name, u, p))
    if args.markdown:
        print("| robot | " + " | ".join(keys) + " |")
        print("|---|" + "---|" * len(keys))
        for name, u, p in rows:
            print(f"| {name} | " + " | ".join(f"{u[k] / p[k]:.2f} ({u[k]:.0f}/{p[k]:.0f})" for k in keys) + " |")
        ref = f"urdyn at {args.against}" if other else "Pinocchio"
        print(f"\nratio = urdyn / {ref} instructions per call (urdyn / {ref} in brackets)")
    else:
        ref = "REV instr" if other else "pin instr"
        print(f"{'robot':<16}{'algorithm':<18}{'urdyn instr':>13}{ref:>13}{'ratio':>8}")
        for name, u, p in rows:
            for k in keys:
                print(f"{name:<16}{k:<18}{u[k]:>13.0f}{p[k]:>13.0f}{u[k] / p[k]:>8.2f}")


def against(rev):
    """The `dist` CLI of urdyn at git revision `rev`, built in a worktree (kept for reuse);
    `rev` may also be the path of an urdyn binary already built."""
    if os.path.isfile(rev):
        return os.path.abspath(rev)
    sha = subprocess.check_output(["git", "rev-parse", "--short", rev], cwd=ROOT, text=True).strip()
    tree = os.path.join(ROOT, "target", "against", sha)
    if not os.path.isdir(tree):
        subprocess.check_call(["git", "worktree", "add", "--detach", "-f", tree, sha], cwd=ROOT)
    subprocess.check_call(["cargo", "build", "--profile", "dist", "-q", "-p", "urdyn-cli"], cwd=tree,
                          env={**os.environ, "CARGO_TARGET_DIR": os.path.join(tree, "target")})
    return os.path.join(tree, "target", "dist", "urdyn")


if __name__ == "__main__":
    main()
