#!/usr/bin/env python3
"""Speed of the emitted closed forms: `urdyn derive --emit c` and `--emit rust` (numeric
coefficients) against urdyn's recursive algorithms (`urdyn bench`) and Pinocchio
(benches/pinocchio_bench.cpp), per call of M (CRBA), the Christoffel C and g, in one run,
alternating the four, best median of the rounds.

Per call each side computes:
  closed C / Rust  M(q) n×n (upper triangle, then the copy of the lower), C(q, q̇) n×n, g(q) n,
                   from sin/cos of each angle sum computed once per call;
  urdyn            crba: the full M; coriolis: C; gravity: g (`urdyn bench --keys`);
  Pinocchio        crba + symmetrising M; computeCoriolisMatrix; computeGeneralizedGravity.
All timed the same way: 64 seeded random states cycled, a warm-up, batches of ~10 ms, median
ns per call. C is compiled with `cc -O3`, the emitted Rust with `rustc -C opt-level=3
-C codegen-units=1` (generic x86-64 on both, as urdyn's and Pinocchio's builds).

With `--sweep`, planar chains of n = 2, 4, …, 12 uniform rods (joints about z, links along x,
written into target/closed-form-bench/) instead: where the closed form stops beating the
recursive algorithms as the model grows.

Usage: python3 benches/closed_form.py [--rounds 3] [--markdown] [--sweep]
"""
import argparse
import json
import os
import platform
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "pinocchio"))
from pinenv import DEFAULT_VENV, PYBULLET, ROOT, ensure_venv  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_pinocchio import build_pinocchio_bench, jacobian_frames  # noqa: E402

KEYS = ["crba", "coriolis", "gravity"]
FUNCS = {"crba": "mass_matrix", "coriolis": "coriolis", "gravity": "gravity"}

C_DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <math.h>
#include "%(h)s"
#define N %(N)s_N
#define STATES 64
static double now_ns(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec * 1e9 + t.tv_nsec; }
static double q[STATES][N], qd[STATES][N], out[N * N], sink;
static unsigned long long s = 1;
static double rnd(void) { s = s * 6364136223846793005ULL + 1442695040888963407ULL; return (double)(s >> 11) / 9007199254740992.0; }
static int cmp(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return (x > y) - (x < y); }
#define BENCH(NAME, CALL) do { \
    long k = 1; double t; \
    for (;;) { t = now_ns(); for (long i = 0; i < k; i++) { int j = i & (STATES - 1); CALL; sink += out[0]; } \
               if (now_ns() - t > batch_ms * 1e6) break; k *= 2; } \
    double med[64]; \
    for (int b = 0; b < batches; b++) { t = now_ns(); for (long i = 0; i < k; i++) { int j = i & (STATES - 1); CALL; sink += out[0]; } \
                                         med[b] = (now_ns() - t) / k; } \
    qsort(med, batches, sizeof(double), cmp); \
    printf("%%s\"%%s\": {\"median_ns\": %%.3f}", first ? "" : ", ", NAME, med[batches / 2]); first = 0; \
} while (0)
int main(int argc, char **argv) {
    int batches = argc > 1 ? atoi(argv[1]) : 20; double batch_ms = argc > 2 ? atof(argv[2]) : 10.0; int first = 1;
    if (batches > 64) batches = 64;
    for (int j = 0; j < STATES; j++) for (int i = 0; i < N; i++) { q[j][i] = 6.283185307179586 * rnd() - 3.141592653589793; qd[j][i] = 4.0 * rnd() - 2.0; }
    if (argc > 4) { /* instruction counts: KEY CALLS, no timing */
        long calls = atol(argv[4]); char k = strcmp(argv[3], "crba") == 0 ? 'm' : strcmp(argv[3], "coriolis") == 0 ? 'c' : 'g';
        for (long i = 0; i < calls; i++) { int j = i & (STATES - 1);
            if (k == 'm') %(p)s_mass_matrix(q[j], out); else if (k == 'c') %(p)s_coriolis(q[j], qd[j], out); else %(p)s_gravity(q[j], out);
            sink += out[0]; }
        printf("%%g\n", sink); return 0;
    }
    printf("{\"results\": {");
    BENCH("crba", %(p)s_mass_matrix(q[j], out));
    BENCH("coriolis", %(p)s_coriolis(q[j], qd[j], out));
    BENCH("gravity", %(p)s_gravity(q[j], out));
    printf("}, \"sink\": %%g}\n", sink);
    return 0;
}
"""

RUST_DRIVER = r"""
mod closed;
use std::hint::black_box;
use std::time::Instant;
const STATES: usize = 64;
fn bench(name: &str, first: &mut bool, batches: usize, batch_ms: f64, mut f: impl FnMut(usize) -> f64) {
    let mut k = 1usize;
    let mut sink = 0.0;
    loop {
        let t = Instant::now();
        for i in 0..k { sink += f(i & (STATES - 1)); }
        if t.elapsed().as_secs_f64() * 1e3 > batch_ms { break; }
        k *= 2;
    }
    let mut med: Vec<f64> = (0..batches).map(|_| {
        let t = Instant::now();
        for i in 0..k { sink += f(i & (STATES - 1)); }
        t.elapsed().as_secs_f64() * 1e9 / k as f64
    }).collect();
    med.sort_by(f64::total_cmp);
    black_box(sink);
    print!("{}\"{name}\": {{\"median_ns\": {:.3}}}", if *first { "" } else { ", " }, med[batches / 2]);
    *first = false;
}
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let batches: usize = a.get(1).map_or(20, |s| s.parse().unwrap());
    let batch_ms: f64 = a.get(2).map_or(10.0, |s| s.parse().unwrap());
    let mut s: u64 = 1;
    let mut rnd = || { s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); (s >> 11) as f64 / 9007199254740992.0 };
    let mut q = [[0.0; closed::N]; STATES];
    let mut qd = [[0.0; closed::N]; STATES];
    for j in 0..STATES { for i in 0..closed::N { q[j][i] = 6.283185307179586 * rnd() - 3.141592653589793; qd[j][i] = 4.0 * rnd() - 2.0; } }
    if a.len() > 4 {
        // Instruction counts: KEY CALLS, no timing.
        let calls: usize = a[4].parse().unwrap();
        let mut sink = 0.0;
        for i in 0..calls {
            let j = i & (STATES - 1);
            sink += match a[3].as_str() {
                "crba" => black_box(closed::mass_matrix(black_box(&q[j])))[0][0],
                "coriolis" => black_box(closed::coriolis(black_box(&q[j]), black_box(&qd[j])))[0][0],
                _ => black_box(closed::gravity(black_box(&q[j])))[0],
            };
        }
        println!("{sink}");
        return;
    }
    let mut first = true;
    print!("{{\"results\": {{");
    bench("crba", &mut first, batches, batch_ms, |j| black_box(closed::mass_matrix(black_box(&q[j])))[0][0]);
    bench("coriolis", &mut first, batches, batch_ms, |j| black_box(closed::coriolis(black_box(&q[j]), black_box(&qd[j])))[0][0]);
    bench("gravity", &mut first, batches, batch_ms, |j| black_box(closed::gravity(black_box(&q[j])))[0]);
    println!("}}}}");
}
"""


def planar_chain(n):
    """A planar chain of n uniform 0.5 m rods of 1 kg about z, in the (x, y)-plane; gravity
    along -y is the URDF default's in-plane part only when the plane is vertical, so the
    chain stands in the (x, z)-plane: joints about y."""
    links = ['<link name="base"/>']
    for i in range(1, n + 1):
        parent = "base" if i == 1 else f"l{i - 1}"
        x = 0.0 if i == 1 else 0.5
        links.append(f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
                     f'<origin xyz="{x} 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>')
        links.append(f'<link name="l{i}"><inertial><origin xyz="0.25 0 0"/><mass value="1"/>'
                     f'<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.020833333333333332" iyz="0" izz="0.020833333333333332"/></inertial></link>')
    links.append(f'<joint name="tool_joint" type="fixed"><parent link="l{n}"/><child link="tool"/><origin xyz="0.5 0 0"/></joint><link name="tool"/>')
    return f'<robot name="chain{n}">' + "".join(links) + "</robot>\n"


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def build(urdyn, name, path, out_dir):
    d = os.path.join(out_dir, name)
    os.makedirs(d, exist_ok=True)
    c_src = os.path.join(d, "closed.c")
    subprocess.check_call([urdyn, "derive", path, "--emit", "c", "-o", c_src])
    meta = json.loads(subprocess.check_output([urdyn, "derive", path, "--emit", "json"]))
    prefix = "".join(ch.lower() if ch.isalnum() else "_" for ch in meta["robot"])
    if not prefix or prefix[0].isdigit():
        prefix = "robot_" + prefix
    drv = os.path.join(d, "bench.c")
    with open(drv, "w") as f:
        f.write(C_DRIVER % {"h": "closed.h", "N": prefix.upper(), "p": prefix})
    c_exe = os.path.join(d, "bench_c")
    subprocess.check_call([shutil.which("cc") or "cc", "-O3", "-std=c99", "-o", c_exe, drv, c_src, "-lm"])
    subprocess.check_call([urdyn, "derive", path, "--emit", "rust", "-o", os.path.join(d, "closed.rs")])
    rs = os.path.join(d, "main.rs")
    with open(rs, "w") as f:
        f.write(RUST_DRIVER)
    rs_exe = os.path.join(d, "bench_rust")
    subprocess.check_call(["rustc", "--edition", "2021", "-C", "opt-level=3", "-C", "codegen-units=1", "-o", rs_exe, rs])
    return c_exe, rs_exe, len(meta["coordinates"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--batches", type=int, default=20)
    ap.add_argument("--venv", default=DEFAULT_VENV)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--sweep", action="store_true", help="planar chains of 2 to 12 links")
    ap.add_argument("--callgrind", type=int, metavar="CALLS", default=0,
                    help="instructions per call (valgrind --tool=callgrind, CALLS calls minus none) instead of time")
    args = ap.parse_args()
    ensure_venv(args.venv, extra=[("pybullet_data", PYBULLET)])
    import pybullet_data

    pin_bench = build_pinocchio_bench()
    subprocess.check_call(["cargo", "build", "--profile", "dist", "-q", "-p", "urdyn-cli"], cwd=ROOT)
    urdyn = os.path.join(ROOT, "target", "dist", "urdyn")
    models = [
        ("planar_2r", os.path.join(ROOT, "robots", "planar_2r.urdf")),
        ("planar_3r", os.path.join(ROOT, "robots", "planar_3r.urdf")),
        ("cartpole", os.path.join(ROOT, "tests", "fixtures", "planar", "cartpole.urdf")),
        ("pendulum5", os.path.join(pybullet_data.getDataPath(), "pendulum5.urdf")),
        ("biped5", os.path.join(ROOT, "tests", "fixtures", "planar", "biped5.urdf")),
    ]
    out_dir = os.path.join(ROOT, "target", "closed-form-bench")
    if args.sweep:
        models = []
        os.makedirs(out_dir, exist_ok=True)
        for n in (2, 4, 6, 8, 10, 12):
            path = os.path.join(out_dir, f"chain{n}.urdf")
            with open(path, "w") as f:
                f.write(planar_chain(n))
            models.append((f"chain{n}", path))
    rows = []
    for name, path in models:
        c_exe, rs_exe, n = build(urdyn, name, path, out_dir)
        frames = jacobian_frames(urdyn, path, False)
        best = {side: {} for side in ("C", "Rust", "urdyn", "Pinocchio")}
        if args.callgrind:
            import instruction_counts as ic
            calls = args.callgrind
            for k in KEYS:
                for side, make in {
                    "C": lambda c: [c_exe, "1", "1", k, str(c)],
                    "Rust": lambda c: [rs_exe, "1", "1", k, str(c)],
                    "urdyn": lambda c: [urdyn, "bench", path, "--mimic", "independent", "--keys", k, "--calls", str(c)],
                    "Pinocchio": lambda c: [pin_bench, path, "1", "1", "fixed", k, str(c), *frames],
                }.items():
                    best[side][k] = ic.per_call(make, calls, (side, path))
            rows.append((name, n, best))
            continue
        for _ in range(args.rounds):
            runs = {
                "C": [c_exe, str(args.batches), "10"],
                "Rust": [rs_exe, str(args.batches), "10"],
                "urdyn": [urdyn, "bench", path, "--json", "--mimic", "independent", "--batches", str(args.batches), "--keys", ",".join(KEYS)],
                "Pinocchio": [pin_bench, path, str(args.batches), "10", "fixed", ",".join(KEYS), "-1", *frames],
            }
            for side, cmd in runs.items():
                res = json.loads(subprocess.check_output(cmd))["results"]
                for k in KEYS:
                    best[side][k] = min(best[side].get(k, float("inf")), res[k]["median_ns"])
        rows.append((name, n, best))
    sides = ["C", "Rust", "urdyn", "Pinocchio"]
    if args.callgrind:
        print(f"instructions per call (callgrind, {args.callgrind} calls minus none; CPU-independent)\n")
    else:
        print(f"CPU: {cpu_name()}; median ns per call, best of {args.rounds} alternating rounds\n")
    if args.markdown:
        print("| model (n) | quantity | closed C | closed Rust | urdyn recursive | Pinocchio | closed C / urdyn | closed Rust / urdyn |")
        print("|---|---|---|---|---|---|---|---|")
        for name, n, b in rows:
            for k in KEYS:
                print(f"| {name} ({n}) | {FUNCS[k]} | " + " | ".join(f"{b[s][k]:.1f}" for s in sides)
                      + f" | {b['C'][k] / b['urdyn'][k]:.2f} | {b['Rust'][k] / b['urdyn'][k]:.2f} |")
    else:
        print(f"{'model':<16}{'quantity':<13}" + "".join(f"{s:>12}" for s in sides))
        for name, n, b in rows:
            for k in KEYS:
                print(f"{name + f' ({n})':<16}{FUNCS[k]:<13}" + "".join(f"{b[s][k]:>12.1f}" for s in sides))


if __name__ == "__main__":
    main()
