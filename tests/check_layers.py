#!/usr/bin/env python3
"""Fails if a file of generator/ includes a header of a higher layer.

Layers, low to high: util < model, api < spec, urdf, symbolic < analysis, ik < report, codegen < plot < cli.
The arm model is what the front ends (spec: DH) lower into and the symbolic core reads, so
neither front end nor core includes the other. Plots state singular sets in the report's words.
Files of one level may not include each other's headers.
    check_layers.py GENERATOR_DIR
"""
import pathlib
import re
import sys

LEVEL = {"util": 0, "model": 1, "api": 1, "spec": 2, "urdf": 2, "symbolic": 2, "analysis": 3, "ik": 3,
         "report": 4, "codegen": 4, "plot": 5, "cli": 6}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"/]+)/[^"]+"', re.M)


def violations(root):
    for path in sorted(root.rglob("*")):
        if path.suffix not in (".hpp", ".cpp", ".h") or not path.is_file():
            continue
        own = path.relative_to(root).parts[0]
        if own not in LEVEL:
            continue
        for m in INCLUDE.finditer(path.read_text(encoding="utf-8")):
            dep = m.group(1)
            if dep not in LEVEL or dep == own:
                continue
            if LEVEL[dep] >= LEVEL[own]:
                yield f"{path.relative_to(root)}: includes {m.group(0).strip()} ({dep} is not below {own})"


def main():
    root = pathlib.Path(sys.argv[1])
    found = list(violations(root))
    for v in found:
        print(v)
    if not any(root.joinpath(d).is_dir() for d in LEVEL):
        print(f"no layer directories under {root}")
        return 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
