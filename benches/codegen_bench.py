#!/usr/bin/env python3
"""Generated code per robot, side by side: urdyn's generated C against code-generated Pinocchio
(CppADCodeGen) and against urdyn's generic path, in one run, alternating.

For each robot:
1. `urdyn codegen ROBOT --lang c` writes the six functions (rnea, crba, aba, minv,
   rnea_derivatives, aba_derivatives); gcc compiles them into a shared library with FLAGS
   (default `-O3`) and `-fPIC -shared`.
2. benches/pinocchio_codegen_bench.cpp builds Pinocchio's `CodeGenRNEA`, `CodeGenCRBA`,
   `CodeGenABA`, `CodeGenMinv`, `CodeGenRNEADerivatives`, `CodeGenABADerivatives`
   (`pinocchio/codegen/cppadcg-algo.hpp` of the pip package `pin`, with CppADCodeGen and CppAD
   from the pip packages `cmeel-cppadcodegen` and `cmeel-cppad`, pinned below and unpacked into
   target/cppadcg/, not into the test venv), whose libraries CppADCodeGen compiles with the
   same gcc and the same FLAGS (it adds -fPIC; Pinocchio's default would be -Ofast), loads
   urdyn's library, checks that both sides give the same outputs on 64 states (1e-9 relative)
   and times them alternating (best median of `--rounds` rounds of 10 batches).
3. `urdyn bench` times urdyn's generic path for the same keys, alternating with step 2.

Reported per call: Pinocchio's `evalFunction` (copies in and out, as a user of the class
calls it), Pinocchio's generated function alone (`ForwardZero` on flat arrays), urdyn's
generated function, urdyn's generic path; ratios; the operations of urdyn's generated function
(from the header it writes) and the fraction of the machine's scalar peak that reaches.
With `--callgrind`, instructions per call of both generated sides
(`valgrind --tool=callgrind --toggle-collect=measured_calls`, `--calls` calls).

What each side computes: the same outputs, except that Pinocchio's RNEA derivatives also write
dtau/dqdd (M's upper triangle) and CRBA/M⁻¹ write the upper triangle only, urdyn's both
triangles; `rnea_derivatives_with_m` is urdyn's rnea_derivatives followed by its crba (the
same outputs as Pinocchio's call).

Usage: python3 benches/codegen_bench.py [--robots ur5,panda,solo12] [--flags=-O3] [--rounds 3]
       [--callgrind] [--calls 2000] [--urdyn BIN] [--peak-gflops G] [--markdown]
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "pinocchio"))
from pinenv import DEFAULT_VENV, ROOT, cmeel_prefix, ensure_venv  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_pinocchio as cp  # noqa: E402

CPPAD = ["cmeel-cppad==20250000.2", "cmeel-cppadcodegen==2.4.3"]
KEYS = ["rnea", "crba", "aba", "minv", "rnea_derivatives", "rnea_derivatives_with_m", "aba_derivatives"]
# urdyn bench's key for each (the generic path).
GENERIC = {"rnea": "rnea", "crba": "crba", "aba": "aba", "minv": "minv", "rnea_derivatives": "rnea_derivatives",
           "rnea_derivatives_with_m": "rnea_derivatives_full", "aba_derivatives": "aba_derivatives"}
ALGORITHMS = "rnea,crba,aba,minv,rnea_derivatives,aba_derivatives"


def cppadcg_prefix():
    """CppAD and CppADCodeGen (header-only but for libcppad_lib), unpacked once."""
    target = os.path.join(ROOT, "target", "cppadcg")
    prefix = os.path.join(target, "cmeel.prefix")
    if not os.path.exists(os.path.join(prefix, "include", "cppad", "cg.hpp")):
        subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", target] + CPPAD)
    return prefix


def build_harness():
    src = os.path.join(ROOT, "benches", "pinocchio_codegen_bench.cpp")
    out = os.path.join(ROOT, "target", "pinocchio_codegen_bench")
    if os.path.exists(out) and os.path.getmtime(out) > os.path.getmtime(src):
        return out
    p, c = cmeel_prefix(), cppadcg_prefix()
    defs = ["-DBOOST_MPL_LIMIT_LIST_SIZE=30", "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30", "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
            "-DBOOST_FUSION_INVOKE_MAX_ARITY=12", "-DPINOCCHIO_WITH_URDFDOM", "-DPINOCCHIO_WITH_CPPADCG_SUPPORT",
            "-DPINOCCHIO_WITH_CPPAD_SUPPORT", "-DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3",
            "-DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0", "-DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0"]
    print("compiling benches/pinocchio_codegen_bench.cpp (g++ -O3 -DNDEBUG) ...", file=sys.stderr)
    subprocess.check_call([shutil.which("g++") or "g++", "-O3", "-DNDEBUG", "-std=c++17", "-Wno-deprecated-declarations", *defs, f"-I{c}/include", f"-I{p}/include",
                           "-I/usr/include/eigen3", src, "-o", out, f"-L{p}/lib", f"-L{c}/lib", "-lpinocchio_default",
                           "-lpinocchio_parsers", "-lurdfdom_model", "-lcppad_lib", "-ldl", f"-Wl,-rpath,{p}/lib", f"-Wl,-rpath,{c}/lib"])
    return out


def operations(header, prefix):
    """{function: (flops, sin/cos pairs)} from the header urdyn codegen wrote."""
    ops = {}
    text = open(header).read()
    for m in re.finditer(r"Cost: (\d+) floating-point operations.*?(\d+) sin/cos.*?\*/\s*int " + prefix + r"_(\w+)\(", text, re.S):
        ops[m.group(3)] = (int(m.group(1)), int(m.group(2)))
    return ops


def generate(urdyn, name, path, flags):
    """urdyn's generated library for `path` compiled with `flags`: (so, prefix, seconds to
    generate, seconds to compile, operations)."""
    out = os.path.join(ROOT, "target", "codegen-bench", name)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    prefix = re.sub(r"\W", "_", name)
    t0 = time.time()
    subprocess.check_call([urdyn, "codegen", path, "--lang", "c", "--out", out, "--name", prefix, "--algorithms", ALGORITHMS,
                           "--mimic", "independent"], stdout=subprocess.DEVNULL)
    t1 = time.time()
    so = os.path.join(out, f"lib{prefix}{re.sub(r'[^A-Za-z0-9]', '_', flags)}.so")
    subprocess.check_call(["gcc", *flags.split(), "-fPIC", "-shared", "-o", so, os.path.join(out, f"{prefix}.c"), "-lm"])
    t2 = time.time()
    return so, prefix, t1 - t0, t2 - t1, operations(os.path.join(out, f"{prefix}.h"), prefix)


def collected(cmd):
    out = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", "--toggle-collect=measured_calls"] + cmd,
                         capture_output=True, text=True, check=True)
    m = re.search(r"Collected : (\d+)", out.stderr)
    if not m:
        sys.exit(f"no instruction count from callgrind for {' '.join(cmd)}:\n{out.stderr}")
    return int(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--robots", default="ur5,panda,solo12")
    ap.add_argument("--flags", default="-O3", help="gcc flags of both generated sides")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--callgrind", action="store_true")
    ap.add_argument("--calls", type=int, default=2000)
    ap.add_argument("--urdyn", help="the urdyn binary (default: cargo build --profile dist)")
    ap.add_argument("--peak-gflops", type=float, default=None,
                    help="scalar double peak of one core (default: 4 flops/cycle × the clock of /proc/cpuinfo)")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    ensure_venv(DEFAULT_VENV)
    harness = build_harness()
    urdyn = args.urdyn
    if not urdyn:
        subprocess.check_call(["cargo", "build", "--profile", "dist", "-q", "-p", "urdyn-cli"], cwd=ROOT)
        urdyn = os.path.join(ROOT, "target", "dist", "urdyn")
    peak = args.peak_gflops
    if peak is None:
        mhz = [float(line.split(":")[1]) for line in open("/proc/cpuinfo") if line.startswith("cpu MHz")]
        peak = 4 * (mhz[0] if mhz else 2000.0) / 1000.0
    cpu = next((line.split(":")[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")), "unknown CPU")
    print(f"{cpu}; generated code: gcc {args.flags}; scalar peak taken as {peak:.1f} GFLOP/s per core", file=sys.stderr)
    rows = []
    for name in args.robots.split(","):
        path = cp.robot_path(name)
        so, prefix, gen_s, cc_s, ops = generate(urdyn, name, path, args.flags)
        work = os.path.join(ROOT, "target", "codegen-bench", f"pinocchio-{name}{re.sub(r'[^A-Za-z0-9]', '_', args.flags)}")
        os.makedirs(work, exist_ok=True)
        best_h, best_g = {}, {}
        for r in range(args.rounds):
            h = json.loads(subprocess.check_output([harness, path, so, prefix, work, args.flags, ",".join(KEYS), "1", "10"]))
            g = json.loads(subprocess.check_output([urdyn, "bench", path, "--json", "--mimic", "independent", "--batches", "10",
                                                    "--keys", ",".join(sorted(set(GENERIC.values())))]))
            for k in KEYS:
                res = h["results"][k]
                prev = best_h.get(k)
                best_h[k] = res if prev is None else {f: min(prev[f], res[f]) if f.endswith("_ns") else prev[f] for f in prev}
                best_g[k] = min(best_g.get(k, float("inf")), g["results"][GENERIC[k]]["median_ns"])
            if r == 0:
                # Pinocchio's libraries are compiled by the first run only (then reused from
                # `work`): its times are kept there for later runs.
                setup = {k: h["results"][k]["generate_compile_s"] for k in KEYS}
                times = os.path.join(work, "generate_compile_s.json")
                if any(v > 1.0 for v in setup.values()) or not os.path.exists(times):
                    with open(times, "w") as fh:
                        json.dump(setup, fh)
                with open(times) as fh:
                    setup = json.load(fh)
        counts = {}
        if args.callgrind:
            for k in KEYS:
                for side in ("pinocchio", "urdyn"):
                    counts[(k, side)] = collected([harness, path, so, prefix, work, args.flags, k, "--calls", str(args.calls), side]) / args.calls
        rows.append((name, h["nv"], best_h, best_g, counts, ops, setup, gen_s, cc_s))
        print(json.dumps({"robot": name, "nv": h["nv"], "flags": args.flags, "cpu": cpu, "generated": best_h, "generic_ns": best_g,
                          "instructions": {f"{k}/{s}": v for (k, s), v in counts.items()}, "urdyn_operations": ops,
                          "pinocchio_generate_compile_s": setup, "urdyn_generate_s": gen_s, "urdyn_compile_s": cc_s}))
    if args.markdown:
        print(f"\n{cpu}; both generated sides gcc `{args.flags} -fPIC`; ns per call, best median of {args.rounds} rounds.\n")
        print("| robot | key | Pinocchio CG evalFunction | Pinocchio CG generated fn | urdyn generated | urdyn generic | "
              "urdyn / CG eval | urdyn / CG fn | generated / generic | urdyn flops | % scalar peak |"
              + (" instr. CG / urdyn |" if args.callgrind else ""))
        print("|---|---|---|---|---|---|---|---|---|---|---|" + ("---|" if args.callgrind else ""))
        for name, nv, h, g, counts, ops, _, _, _ in rows:
            for k in KEYS:
                r = h[k]
                flops = ops["rnea_derivatives"][0] + ops["crba"][0] if k == "rnea_derivatives_with_m" else ops.get(k, (0, 0))[0]
                frac = flops / (r["urdyn_ns"] * peak) * 100 if flops else 0
                line = (f"| {name} | {k} | {r['pinocchio_eval_ns']:.0f} | {r['pinocchio_generated_ns']:.0f} | {r['urdyn_ns']:.0f} | {g[k]:.0f} | "
                        f"{r['urdyn_ns'] / r['pinocchio_eval_ns']:.2f} | {r['urdyn_ns'] / r['pinocchio_generated_ns']:.2f} | "
                        f"{r['urdyn_ns'] / g[k]:.2f} | {flops} | {frac:.0f} |")
                if args.callgrind:
                    line += f" {counts[(k, 'pinocchio')]:.0f} / {counts[(k, 'urdyn')]:.0f} |"
                print(line)
        print("\n| robot | urdyn generate (6 fns) | urdyn gcc | Pinocchio generate + gcc per function |")
        print("|---|---|---|---|")
        for name, _, _, _, _, _, setup, gen_s, cc_s in rows:
            per = ", ".join(f"{k} {v:.1f} s" for k, v in setup.items() if v > 0)
            print(f"| {name} | {gen_s:.2f} s | {cc_s:.1f} s | {per} |")


if __name__ == "__main__":
    main()
