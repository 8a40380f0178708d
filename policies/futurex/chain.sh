#!/usr/bin/env bash
# The FutureX training chain (issue 13): expert data, behaviour cloning, two DAgger rounds, for FutureX (K = 2)
# and the ltf baseline side by side; after each FutureX training (the joint stage) its world stage
# (policies/futurex/world_stage.py: f and π frozen, W, S, G on the deployed encoder's own latents, ~25 min).
# Hours of CPU: run it in the background and let it run across sessions,
#
#   nohup bash policies/futurex/chain.sh > logs/chain.log 2>&1 &
#
# It is resumable: a finished step leaves results/training/chain/<step>.done (committed with its products, so a
# fresh clone continues where the last machine stopped) and is skipped; a training step interrupted
# mid-way continues after its last finished epoch (`futurex-sumo train --resume`, bit-identical to an unbroken
# run on the same machine); a collection writes into <dir>.partial and is renamed only when complete; an
# interrupted one continues with the episodes it has not written yet (each episode's .npz is written
# atomically; commit <dir>.partial at a session's end and a fresh clone continues it too). Every round's episodes stay under datasets/ (committed, with a SHA256SUMS
# manifest; the rendered training caches beside them are not), so later work on a fresh machine needs no
# re-collection. Weights land in policies/futurex/weights/<name>.pt, curves and losses in results/training/.
#
# CHAIN_STEPS=expert,bc (comma-separated) runs only those steps; the default runs them all in order.
set -euo pipefail
cd "$(dirname "$0")/../.."
fx=.venv/bin/futurex-sumo
cfg=policies/futurex/configs
weights=policies/futurex/weights
done_dir=results/training/chain  # committed: which steps are finished
mkdir -p logs/chain "$done_dir" datasets

wanted() { [ -z "${CHAIN_STEPS:-}" ] || [[ ",${CHAIN_STEPS}," == *",$1,"* ]]; }

step() {  # step NAME COMMAND...: run COMMAND once, then mark NAME done
  local name=$1
  shift
  if [ -e "$done_dir/$name.done" ]; then echo "chain: $name done already"; return 0; fi
  if ! wanted "$name"; then echo "chain: $name not in CHAIN_STEPS, stopping here"; exit 0; fi
  echo "chain: $name started $(date -u +%FT%TZ)"
  "$@"
  date -u +%FT%TZ > "$done_dir/$name.done"
  echo "chain: $name finished $(date -u +%FT%TZ)"
}

collect_to() {  # collect_to DIR ARGS...: collect into DIR.partial, write its manifest, then rename to DIR
  local out=$1
  shift
  # a finished collection (renamed, with its MANIFEST) is kept: its sibling learner's may still be running
  if [ -e "$out/MANIFEST" ]; then echo "chain: $out complete already"; return 0; fi
  mkdir -p "$out.partial"
  echo "started: $(date -u +%FT%TZ) at commit $(git rev-parse HEAD)" >> "$out.partial/STARTS"
  "$fx" collect --out "$out.partial" --quiet "$@"
  (cd "$out.partial" && find . -name '*.npz' ! -name 'dataset_*' -print0 | sort -z | xargs -0 sha256sum > SHA256SUMS)
  { echo "command: futurex-sumo collect --out $out $*"; echo "commit: $(git rev-parse HEAD)"; cat "$out.partial/STARTS"; } \
    > "$out.partial/MANIFEST"
  rm "$out.partial/STARTS"
  rm -rf "$out"
  mv "$out.partial" "$out"
}

train_all() {  # train_all CONFIG...: train the configs side by side (one thread each), each resumable;
  #               a config whose weights are already shipped (committed) is not trained again
  local pids=() c
  for c in "$@"; do
    if [ -e "$weights/$(basename "$c" .yaml).pt" ]; then echo "chain: $weights/$(basename "$c" .yaml).pt exists, not retrained"; continue; fi
    "$fx" train --config "$c" --resume > "logs/chain/$(basename "$c" .yaml).log" 2>&1 &
    pids+=($!)
  done
  for p in "${pids[@]+"${pids[@]}"}"; do wait "$p"; done
}

# 1. expert episodes: the autopilot on every bundled train_*.yaml suite, seeds 0-2
step expert collect_to datasets/expert --workers 2 --seeds 0,1,2

# 2. behaviour cloning, then FutureX's world stage (f and π frozen; W, S, G on the deployed encoder's latents).
#    futurex2_k2 is the joint stage (SPEC §10's training with the session-7 deviations); its π drives far worse than
#    ltf2's (town01_like, 18 pairs: Instant - ltf2 ΔDS -29.2 [-39.5, -17.2]), so from here on FutureX is the world
#    stage on top of ltf's f and π (futurex2_k2_on_ltf2: its Instant is ltf's, Thinking - Instant is thinking alone)
step bc train_all "$cfg/futurex2_k2.yaml" "$cfg/ltf2.yaml"
step bc_world train_all "$cfg/futurex2_k2_world.yaml"
step bc_on_ltf2 train_all "$cfg/futurex2_k2_on_ltf2.yaml"

# 3. DAgger round 1: each learner drives its own rollouts, the autopilot takes over and labels
dagger_round() {  # dagger_round ROUND SEEDS FUTUREX_WEIGHTS LTF_WEIGHTS
  collect_to "datasets/dagger${1}_futurex" --workers 1 --seeds "$2" --learner futurex --learner-mode thinking \
    --learner-arg "weights=$3" &
  local a=$!
  collect_to "datasets/dagger${1}_ltf" --workers 1 --seeds "$2" --learner ltf --learner-arg "weights=$4" &
  local b=$!
  wait "$a"
  wait "$b"
}
# (round 1's FutureX learner is the joint stage futurex2_k2: its collection started before the world stage existed).
# Every round trains the shared f and π (ltf2_daggerN, on both learners' frames), then FutureX's world stage on them.
step dagger1_collect dagger_round 1 100,101 "$weights/futurex2_k2.pt" "$weights/ltf2.pt"
step dagger1_train train_all "$cfg/ltf2_dagger1.yaml"
step dagger1_world train_all "$cfg/futurex2_k2_on_ltf2_dagger1.yaml"

# 4. DAgger round 2, on the round-1 weights; training aggregates every round's frames
step dagger2_collect dagger_round 2 102,103 "$weights/futurex2_k2_on_ltf2_dagger1.pt" "$weights/ltf2_dagger1.pt"
step dagger2_train train_all "$cfg/ltf2_dagger2.yaml"
step dagger2_world train_all "$cfg/futurex2_k2_on_ltf2_dagger2.yaml"

echo "chain: complete $(date -u +%FT%TZ)"
