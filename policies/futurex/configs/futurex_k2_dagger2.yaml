# FutureX K = 2, second DAgger iteration (issue 4: covariate shift). The once-fine-tuned model drives:
#   futurex-sumo collect --seeds 102,103 --learner futurex --learner-mode thinking \
#       --learner-arg weights=policies/futurex/weights/futurex_k2_dagger.pt --out data/dagger_futurex2
# and is fine-tuned again on the expert data plus both DAgger rounds (the first round labelled the
# BC model's mistakes, this one the mistakes that remain after fine-tuning).
# refine_all_weight 1.0 (the first round: 0.25): open loop (benchmarks/open_loop_braking.py),
# futurex_k2_dagger's w_ref planned 10 % faster than the expert (v* 3.08 vs 2.81 m/s; stop recall
# 90 % vs w's 97 %), 3.58 vs 2.81 m/s where a leader is ahead and the expert slows. S learns mostly
# from rows with g = 1 (where refining cut the error by > 25 %), a biased set; a full-weight e_ref
# term on every row supervises S everywhere. g, L_auto and the switch are unchanged.
name: futurex_k2_dagger2
kind: futurex
data_root: data/expert
extra_data_roots: [data/dagger_futurex, data/dagger_futurex2]
extra_share: 0.5           # half of each epoch from the DAgger frames of both rounds
init_weights: policies/futurex/weights/futurex_k2_dagger.pt
model: {segments: 2}
epochs: 6                  # 72 k samples, as the first round
samples_per_epoch: 12000
max_minutes: 90
batch_size: 64
lr: 0.0001
threads: 1
seed: 0
refine_all_weight: 1.0        # β: S supervised on every row, not mainly where g = 1 (see below)
