# FutureX K = 2 fine-tuned with DAgger data (issue 4: covariate shift). One DAgger iteration:
#   futurex-sumo collect --seeds 100,101 --learner futurex --learner-mode thinking --out data/dagger_futurex
# The shipped futurex_k2 drives; every 2-5 s the autopilot takes over for 6 s from wherever the
# learner left the ego, and only those autopilot stretches give labels (harness/run/dagger.py).
name: futurex_k2_dagger
kind: futurex
data_root: data/expert
extra_data_roots: [data/dagger_futurex]
extra_share: 0.5           # half of each epoch from the DAgger frames (they are ~15 % of all frames)
init_weights: policies/futurex/weights/futurex_k2.pt
model: {segments: 2}
epochs: 6                  # 72 k samples: a fixed sample budget (≈ 20 min alone), so sharing the cores changes nothing
samples_per_epoch: 12000
max_minutes: 90
batch_size: 64
lr: 0.0001                 # fine-tuning: a third of the from-scratch rate
threads: 1
seed: 0
refine_all_weight: 0.25
