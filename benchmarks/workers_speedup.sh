#!/usr/bin/env bash
# Local-parallelism speed-up (issue: --workers 2 >= 1.6x --workers 1 on 2 cores): the same work,
# FutureX Thinking on the CI suite, seeds 0-1 (6 route runs), with 1 and then 2 workers, timed in
# one invocation so both figures come from the same machine state. Prints the wall times and
# the ratio, and checks that both runs produced identical metric columns.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/bench/workers}
seeds=${SEEDS:-0,1}
rm -rf "$out"
mkdir -p "$out"
for w in 1 2; do
  t0=$(date +%s.%N)
  .venv/bin/futurex-sumo run --routes ci --policy futurex --mode thinking --seeds "$seeds" \
    --workers "$w" --out "$out/w$w" --quiet
  t1=$(date +%s.%N)
  echo "$w $(echo "$t1 - $t0" | bc)" >> "$out/wall.txt"
done
.venv/bin/python - "$out" <<'PY'
import sys
from pathlib import Path

import pandas as pd

out = Path(sys.argv[1])
wall = dict(line.split() for line in (out / "wall.txt").read_text().splitlines())
w1, w2 = float(wall["1"]), float(wall["2"])
cols = ["route_id", "seed", "DS", "RC", "IS", "collisions_vehicle", "red_light"]
a = pd.read_csv(out / "w1/routes.csv")[cols].sort_values(["route_id", "seed"]).reset_index(drop=True)
b = pd.read_csv(out / "w2/routes.csv")[cols].sort_values(["route_id", "seed"]).reset_index(drop=True)
print(f"workers 1: {w1:.1f} s   workers 2: {w2:.1f} s   speed-up {w1 / w2:.2f}x   "
      f"identical metrics: {a.equals(b)}")
PY
