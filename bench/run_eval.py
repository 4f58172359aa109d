#!/usr/bin/python3
"""Evaluation-speed tables for bench/RESULTS.md.

Runs kinegen_kinematics_bench with repetitions (random interleaving), takes the median CPU time
of every benchmark, and prints the markdown tables: per-call times, ratios (generated vs KDL, vs
the numeric reference, vs the sin/cos floor, batch vs scalar) and the targets of issue 5.

    /usr/bin/python3 bench/run_eval.py --bench build-bench/bench/kinegen_kinematics_bench \
        --reps 9 --min-time 0.1 --json build-bench/eval.json > build-bench/eval.md

CPU time, not wall time: these machines are shared (2 cores, often many jobs), so wall time
includes waiting for a core; per-thread CPU time does not. Both are kept in the JSON.
"""
import argparse
import json
import os
import platform
import subprocess
import sys

ROBOTS = ["seed_rrrrrp", "puma560", "ur5", "iiwa7"]
BATCHES = ["eigen_array_double_x4", "eigen_array_float_x8", "mvec_avx2_double_x4", "mvec_avx512_double_x8"]


def run(bench, reps, min_time, bench_filter):
    cmd = [bench, f"--benchmark_repetitions={reps}", "--benchmark_report_aggregates_only=true",
           "--benchmark_enable_random_interleaving=true", f"--benchmark_min_time={min_time}",
           "--benchmark_format=json"]
    if bench_filter:
        cmd.append(f"--benchmark_filter={bench_filter}")
    print("running: " + " ".join(cmd), file=sys.stderr)
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, text=True).stdout
    return cmd, json.loads(out)


def medians(data):
    m = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        unit = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
        m[b["run_name"]] = {"cpu": b["cpu_time"] * unit, "real": b["real_time"] * unit,
                            "lanes": b.get("lanes", 1.0)}
    return m


def fmt(x, digits=0):
    if x is None:
        return "–"
    if x >= 100 or digits == 0 and x >= 10:
        return f"{x:,.0f}"
    return f"{x:.1f}"


def ratio(a, b):
    return None if a is None or b is None or b == 0 else a / b


def fr(x):
    return "–" if x is None else (f"{x:.1f}×" if x >= 10 else f"{x:.2f}×")


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", default="build-bench/bench/kinegen_kinematics_bench")
    ap.add_argument("--reps", type=int, default=9)
    ap.add_argument("--min-time", type=float, default=0.1)
    ap.add_argument("--filter", default="")
    ap.add_argument("--json", help="also write the raw benchmark JSON here")
    ap.add_argument("--from-json", help="make the tables from an earlier --json file instead of running")
    args = ap.parse_args()

    if args.from_json:
        data = json.load(open(args.from_json))
        cmd = data.get("kinegen_command", [])
    else:
        cmd, data = run(args.bench, args.reps, args.min_time, args.filter)
        data["kinegen_command"] = cmd
        if args.json:
            with open(args.json, "w") as f:
                json.dump(data, f, indent=1)
    m = medians(data)
    ctx = data["context"]

    def t(name):
        v = m.get(name)
        return None if v is None else v["cpu"]

    def per_config(name):
        v = m.get(name)
        return None if v is None else v["cpu"] / v["lanes"]

    P = print
    P("Command: `" + " ".join(os.path.relpath(c) if i == 0 else c for i, c in enumerate(cmd)) + "`  ")
    P(f"Machine: {ctx.get('num_cpus')} CPUs ({cpu_model()}), {ctx.get('host_name')}, "
      f"load average at start {ctx.get('load_avg')}  ")
    P(f"Compiler: GCC {ctx.get('compiler')}, flags `{ctx.get('cxx_flags')}` (batch TUs add `-mavx2 -mfma` / "
      f"`-mavx512f`); {ctx.get('configurations')} configurations cycled; libbenchmark built as "
      f"{ctx.get('library_build_type')}.  ")
    P("Figures: median CPU time per call over the repetitions, ns.\n")

    P("### Per call, scalar double (median CPU ns)\n")
    P("| robot | quantity | generated | KDL | numeric reference | plain Eigen DH | KDL / gen | ref / gen |")
    P("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    rows = [("forward", "forward", "forward", "forward", "forward"),
            ("jacobian", "jacobian", "jacobian", "jacobian", None),
            ("FK+J (fused `forward_and_jacobian`)", "forward_and_jacobian", "forward+jacobian", "forward+jacobian",
             "forward+jacobian"),
            ("FK+J (two calls `forward`; `jacobian`)", "forward+jacobian", None, None, None),
            ("det J", "det_jacobian", "det_jacobian", "det_jacobian", None),
            ("singular_factors", "singular_factors", None, None, None)]
    for r in ROBOTS:
        for label, g, k, ref, e in rows:
            gv = t(f"{r}/generated/{g}")
            if gv is None:
                continue
            kv = t(f"{r}/kdl/{k}") if k else None
            rv = t(f"{r}/reference/{ref}") if ref else None
            ev = t(f"{r}/eigen_dh/{e}") if e else None
            P(f"| {r} | {label} | {fmt(gv)} | {fmt(kv)} | {fmt(rv)} | {fmt(ev)} | {fr(ratio(kv, gv))} | "
              f"{fr(ratio(rv, gv))} |")
    P("")

    P("### The floor: dof sin/cos pairs alone (median CPU ns)\n")
    P("| robot | dof | sincos (fused, as the generated code gets it) | sin + cos (two calls) | "
      "gen FK+J / sincos floor | gen FK+J / sin+cos | gen det / gen FK+J |")
    P("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    dofs = {"seed_rrrrrp": 6, "puma560": 6, "ur5": 6, "iiwa7": 7}
    for r in ROBOTS:
        f1, f2 = t(f"{r}/floor/sincos"), t(f"{r}/floor/sin+cos")
        fkj, det = t(f"{r}/generated/forward_and_jacobian"), t(f"{r}/generated/det_jacobian")
        P(f"| {r} | {dofs[r]} | {fmt(f1)} | {fmt(f2)} | {fr(ratio(fkj, f1))} | {fr(ratio(fkj, f2))} | "
          f"{fr(ratio(det, fkj))} |")
    P("")

    P("### Batch: the generated functions on a batch scalar, per configuration (median CPU ns)\n")
    P("| robot | batch type | lanes | FK+J | forward | det J | batch sin/cos floor | FK+J vs scalar sincos floor | "
      "scalar FK+J / batch FK+J |")
    P("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in ROBOTS:
        floor = t(f"{r}/floor/sincos")
        scalar = t(f"{r}/generated/forward_and_jacobian")
        for b in BATCHES:
            base = f"{r}/batch/{b}/"
            if base + "forward_and_jacobian" not in m:
                continue
            fkj = per_config(base + "forward_and_jacobian")
            P(f"| {r} | {b} | {m[base + 'forward_and_jacobian']['lanes']:.0f} | {fmt(fkj)} | "
              f"{fmt(per_config(base + 'forward'))} | {fmt(per_config(base + 'det_jacobian'))} | "
              f"{fmt(per_config(base + 'sincos_floor'))} | {fr(ratio(fkj, floor))} | {fr(ratio(scalar, fkj))} |")
    P("")

    P("### Targets (issue 5, 6-DOF arms)\n")
    P("| robot | gen FK+J / sincos floor (≤ 1.5×) | KDL FK+J / gen FK+J (≥ 10×) | gen det < gen FK+J | "
      "best double batch FK+J per config < scalar sincos floor |")
    P("| --- | --- | --- | --- | --- |")
    for r in ["puma560", "ur5", "seed_rrrrrp"]:
        floor, fkj = t(f"{r}/floor/sincos"), t(f"{r}/generated/forward_and_jacobian")
        kdl, det = t(f"{r}/kdl/forward+jacobian"), t(f"{r}/generated/det_jacobian")
        batch = [per_config(f"{r}/batch/{b}/forward_and_jacobian") for b in BATCHES if "double" in b]
        batch = [x for x in batch if x is not None]
        best = min(batch) if batch else None

        def yn(ok):
            return "**met**" if ok else "**missed**"
        P(f"| {r} | {fr(ratio(fkj, floor))} {yn(ratio(fkj, floor) <= 1.5)} | {fr(ratio(kdl, fkj))} "
          f"{yn(ratio(kdl, fkj) >= 10)} | {fmt(det)} vs {fmt(fkj)} ns {yn(det < fkj)} | "
          f"{fmt(best)} vs {fmt(floor)} ns {yn(best is not None and best < floor)} |")


if __name__ == "__main__":
    main()
