#!/usr/bin/env bash
# Regenerate results/ci_reference.csv (the CI driving-score regression's reference) when a change
# to the harness, the suites or the weights is *intended* to change driving. Sixteen seeds: .ci/run pairs its
# seeds 0-5 with these rows (harness/report/compare.py), and benchmarks/gate_power.py resamples gates from all 16.
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/ci_reference_run
rm -rf "$out"
.venv/bin/futurex-sumo run --routes ci --policy futurex --mode auto --seeds $(seq -s, 0 15) --workers 2 --planner-timeout 30 --out "$out" --quiet
cp "$out/routes.csv" results/ci_reference.csv
echo "wrote results/ci_reference.csv"
