#!/usr/bin/env python3
"""Seeded random arms for bench/analysis_scaling.sh: write_scaling_arms.py DIR STYLE N SEED...

STYLE: right (twists 0 or 90deg, some a_i or d_i zero), odd (twists from 30deg, 60deg, 0.7 rad,
90deg, 0), offset (every a_i and d_i non-zero, 90deg twists), symbolic (every length and every
twist a parameter). All joints revolute; standard DH. Lengths are named parameters."""
import random
import sys


def arm(style, n, seed):
    rng = random.Random(f"{style}-{n}-{seed}")
    params, joints = [], []
    for i in range(1, n + 1):
        row = {}
        for key in ("a", "d"):
            zero = style in ("right", "odd") and rng.random() < 0.4
            if zero:
                row[key] = "0"
            else:
                name = f"{key}{i}"
                params.append((name, f"{rng.uniform(0.05, 0.5):.3f}"))
                row[key] = name
        if style == "right":
            row["alpha"] = rng.choice(["90deg", "-90deg", "0"])
        elif style == "odd":
            row["alpha"] = rng.choice(["30deg", "60deg", "0.7", "90deg", "0"])
        elif style == "offset":
            row["alpha"] = "90deg"
        else:
            name = f"tw{i}"
            params.append((name, f"{rng.uniform(0.3, 1.4):.3f}"))
            row["alpha"] = name
        joints.append(row)
    name = f"{style}{n}_{seed}"
    out = [f"name: {name}", "convention: standard"]
    if params:
        out.append("parameters:")
        out += [f"  {k}: {v}" for k, v in params]
    out.append("joints:")
    for r in joints:
        out.append(f"  - {{type: revolute, a: {r['a']}, alpha: {r['alpha']}, d: {r['d']}, theta: 0}}")
    return name, "\n".join(out) + "\n"


def main():
    d, style, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    for seed in sys.argv[4:]:
        name, text = arm(style, n, int(seed))
        with open(f"{d}/{name}.yaml", "w") as f:
            f.write(text)
        print(f"{d}/{name}.yaml")


main()
