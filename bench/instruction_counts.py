#!/usr/bin/python3
"""Instructions per call under callgrind: a machine-load-independent view of the same ratios.

    /usr/bin/python3 bench/instruction_counts.py --bin build-bench/bench/kinegen_instruction_counts

Runs the binary under `valgrind --tool=callgrind`, reads the inclusive instruction count of each
noinline wrapper (callgrind_annotate --inclusive=yes) and divides by the number of calls. Needs
valgrind (Debian package valgrind).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

ROBOTS = ["seed_rrrrrp", "puma560", "ur5", "iiwa7"]
FUNCS = ["gen_forward", "gen_jacobian", "gen_forward_and_jacobian", "gen_det", "floor_sincos",
         "kdl_forward_and_jacobian", "reference_forward_and_jacobian"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default="build-bench/bench/kinegen_instruction_counts")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "callgrind.out")
        run = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", args.bin],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, check=True)
        calls = int(re.search(r"calls per function: (\d+)", run.stdout).group(1))
        ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out],
                             stdout=subprocess.PIPE, text=True, check=True).stdout
    ir = {}
    for line in ann.splitlines():
        m = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?\S*?:?(.*)$", line)
        if not m:
            continue
        count = int(m.group(1).replace(",", ""))
        text = m.group(2)
        for r in ROBOTS:
            if f"Counted<kinegen::bench::{r}_robot>" not in text:
                continue
            for f in FUNCS:
                if re.search(r"::" + f + r"\(", text):
                    ir[(r, f)] = max(ir.get((r, f), 0), count)
    print(f"Command: `valgrind --tool=callgrind {os.path.relpath(args.bin)}`; {calls} calls per function; "
          "inclusive instructions (Ir) per call, libm and KDL included.\n")
    print("| robot | gen forward | gen jacobian | gen FK+J (fused) | gen det | sin/cos floor | KDL FK+J | "
          "reference FK+J | gen FK+J / floor | KDL / gen FK+J | ref / gen FK+J |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in ROBOTS:
        v = {f: ir.get((r, f), 0) / calls for f in FUNCS}
        fkj = v["gen_forward_and_jacobian"]

        def c(f):
            return f"{v[f]:,.0f}" if v[f] else "–"
        print(f"| {r} | " + " | ".join(c(f) for f in FUNCS) +
              f" | {fkj / v['floor_sincos']:.2f}× | {v['kdl_forward_and_jacobian'] / fkj:.1f}× | "
              f"{v['reference_forward_and_jacobian'] / fkj:.1f}× |")


if __name__ == "__main__":
    sys.exit(main())
