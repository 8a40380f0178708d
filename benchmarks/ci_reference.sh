#!/usr/bin/env bash
# Regenerate results/ci_reference.csv (the CI driving-score regression's reference) when a change
# to the harness, the suites or the weights is *intended* to change driving. Four seeds, so the
# gate's tolerances (harness/report/compare.py) come from measured seed-to-seed spread.
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/ci_reference_run
rm -rf "$out"
.venv/bin/futurex-sumo run --routes ci --policy futurex --mode auto --seeds 0,1,2,3 --workers 2 --out "$out" --quiet
cp "$out/routes.csv" results/ci_reference.csv
echo "wrote results/ci_reference.csv"
