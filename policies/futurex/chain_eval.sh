#!/usr/bin/env bash
# Closed-loop evaluation of the training chain's final weights (issue 13), run after policies/futurex/chain.sh:
#
#   nohup bash policies/futurex/chain_eval.sh > logs/chain_eval.log 2>&1 &
#
# It waits until the chain has finished (results/training/chain/dagger2_world.done), then runs the paper's Table 3 cells on
# the final round's weights (checkpoints were chosen on the fixed validation set, so only the final round goes
# into closed loop): LTF, FutureX All (thinking) and Auto (FutureX's Instant is LTF's plans exactly: the world
# stage sits on ltf's frozen f and π), both evaluation towns, seeds 0-2, into
# results/paper_table2/ (benchmarks/paper_table.py: each cell resumable, table.md, summary.csv, routes.csv).
# Then the latency sweep (issue 15) on the same weights, into results/latency2/ (benchmarks/latency_sweep.py: the
# CI suite, seeds 0-3, every cell resumable). CHAIN_EVAL_SEEDS overrides the paper table's seeds (e.g. 0,1,2,3,4
# to tighten the paired intervals).
set -euo pipefail
cd "$(dirname "$0")/../.."
while [ ! -e results/training/chain/dagger2_world.done ]; do sleep 60; done
echo "chain_eval: started $(date -u +%FT%TZ)"
.venv/bin/python benchmarks/paper_table.py --towns town01_like,town05_like --seeds "${CHAIN_EVAL_SEEDS:-0,1,2}" \
  --workers 2 --out results/paper_table2 \
  --cells "ltf:instant:2:ltf2_dagger2,futurex:thinking:2:futurex2_k2_on_ltf2_dagger2,futurex:auto:2:futurex2_k2_on_ltf2_dagger2"
w=policies/futurex/weights
.venv/bin/python benchmarks/latency_sweep.py --routes ci --seeds 0,1,2,3 --workers 2 --out results/latency2 \
  --futurex-weights "$w/futurex2_k2_on_ltf2_dagger2.pt" --ltf-weights "$w/ltf2_dagger2.pt"
echo "chain_eval: finished $(date -u +%FT%TZ)"
