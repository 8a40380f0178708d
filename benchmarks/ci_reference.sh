#!/usr/bin/env bash
# Regenerate results/ci_reference.csv (the CI driving-score regression's reference) when a change
# to the harness, the suites or the weights is *intended* to change driving. 32 seeds: .ci/run pairs its seeds 0-7
# with these rows for DS and tests infraction rates against all of them (harness/report/compare.py: four times the
# gate's km is what lets it see a red-light runner, README "Benchmarks and the CI regression"); the same rows are
# benchmarks/gate_power.py's reference pool. About 35 min on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
out=results/ci_reference_run
rm -rf "$out"
.venv/bin/futurex-sumo run --routes ci --policy futurex --mode auto --seeds $(seq -s, 0 31) --workers 2 --planner-timeout 30 --out "$out" --quiet
cp "$out/routes.csv" results/ci_reference.csv
echo "wrote results/ci_reference.csv"
