#!/usr/bin/env bash
# The scaling table of bench/RESULTS.md: `kinegen analyze` CPU time (user + sys, median of 5
# runs; a run stopped with exit 3 is not repeated) and peak RSS, on seeded random arms of 3 to 12
# joints (bench/write_scaling_arms.py, two seeds of each kind) and on every robot in robots/, for
# each build given.
# Usage: bench/analysis_scaling.sh [--max-seconds S] [--work DIR] LABEL=KINEGEN...
# A build's measurements are kept in DIR/LABEL.tsv and reused when the file exists (so that a
# long baseline is measured once); the table goes to stdout.
set -euo pipefail
max=60 work=/tmp/kinegen-scaling
while [[ $# -gt 0 && $1 == --* ]]; do
  case $1 in
    --max-seconds) max=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
src=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work/arms"
arms=()
for f in "$src"/robots/*.yaml; do arms+=("$f"); done
gen() { "$src/bench/write_scaling_arms.py" "$work/arms" "$@"; }
for n in 3 4 5 6 7 8 10 12; do
  while read -r f; do arms+=("$f"); done < <(gen right "$n" 1 2; gen offset "$n" 1 2)
  if ((n <= 8)); then while read -r f; do arms+=("$f"); done < <(gen odd "$n" 1 2); fi
  if ((n <= 6)); then while read -r f; do arms+=("$f"); done < <(gen symbolic "$n" 1 2); fi
done
measure() {  # KINEGEN SPEC -> "cpu_seconds rss_kb exit"
  /usr/bin/time -f "%U %S %M %x" -o "$work/time.out" "$1" analyze "$2" --quiet \
    --max-seconds "$max" > /dev/null 2>&1 || true
  # The last line: a failing command's has "Command exited with non-zero status N" before it.
  read -r u s m x < <(tail -n 1 "$work/time.out")
  echo "$(echo "$u + $s" | bc) $m $x"
}
labels=()
for arg in "$@"; do
  label=${arg%%=*} bin=${arg#*=}
  labels+=("$label")
  tsv="$work/$label.tsv"
  [[ -s $tsv ]] && continue
  : > "$tsv.part"
  for spec in "${arms[@]}"; do
    read -r cpu rss rc < <(measure "$bin" "$spec")
    runs=1
    if [[ $rc == 0 ]]; then
      runs=5
      cpus=("$cpu")
      for ((k = 1; k < runs; ++k)); do
        read -r c r _ < <(measure "$bin" "$spec")
        cpus+=("$c")
        ((r > rss)) && rss=$r
      done
      cpu=$(printf '%s\n' "${cpus[@]}" | sort -g | sed -n "$(((runs + 1) / 2))p")
    fi
    printf '%s\t%s\t%s\t%s\t%s\n' "$(basename "$spec" .yaml)" "$cpu" "$rss" "$rc" "$runs" >> "$tsv.part"
  done
  mv "$tsv.part" "$tsv"
done
python3 - "$work" "$src" "$max" "${labels[@]}" <<'PY'
import os
import re
import sys
work, src, limit, labels = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
data, order = {}, []
for l in labels:
    for line in open(f"{work}/{l}.tsv"):
        name, cpu, rss, rc, runs = line.rstrip("\n").split("\t")
        if name not in order:
            order.append(name)
        data[(l, name)] = (float(cpu), int(rss), int(rc), int(runs))
head = "| arm | joints |" + "".join(f" {l} CPU s | {l} peak RSS MB |" for l in labels)
if len(labels) == 2:
    head += " speed-up |"
print(head)
print("|" + "---|" * (head.count("|") - 1))
for name in order:
    spec = next(p for p in (f"{work}/arms/{name}.yaml", f"{src}/robots/{name}.yaml")
                if os.path.exists(p))
    n = len(re.findall(r"type: (?:revolute|prismatic)", open(spec).read()))
    row, cells = f"| {name} | {n} |", []
    for l in labels:
        cpu, rss, rc, runs = data.get((l, name), (0, 0, -1, 0))
        if rc == 0:
            t = f"{cpu:.2f}" + ("" if runs >= 5 else f" ({runs} run{'s' if runs > 1 else ''})")
        elif rc == 3:
            t = f"exit 3 after {cpu:.1f}"
        else:
            t = f"exit {rc}"
        row += f" {t} | {rss / 1024:.0f} |" if rss else f" {t} | ? |"
        cells.append((cpu, rc))
    if len(labels) == 2:
        (a, ra), (b, rb) = cells
        if ra == 0 and rb == 0 and b > 0:
            row += f" {a / b:.1f}x |"
        elif ra == 3 and rb == 0:
            row += f" {labels[0]} stopped |"
        else:
            row += " |"
    print(row)
PY
