# FutureX K = 2, third DAgger iteration: the round-2 weights (the defaults) drive
#   futurex-sumo collect --seeds 104,105 --workers 2 --learner futurex --learner-mode thinking \
#       --learner-arg weights=policies/futurex/weights/futurex_k2_dagger2.pt --out data/dagger_futurex3
# and are fine-tuned on the expert data plus this round's frames. Rounds 1 and 2 are not in the mix
# (their frames were not kept on this machine; the round-2 weights already learnt from them).
name: futurex_k2_dagger3
kind: futurex
data_root: data/expert
extra_data_roots: [data/dagger_futurex3]
extra_share: 0.5           # half of each epoch from this round's DAgger frames
init_weights: policies/futurex/weights/futurex_k2_dagger2.pt
model: {segments: 2}
epochs: 6                  # 72 k samples, as rounds 1 and 2
samples_per_epoch: 12000
max_minutes: 90
batch_size: 64
lr: 0.0001
threads: 2                 # trained alone on the 2 cores
seed: 0
refine_all_weight: 1.0     # as round 2 (futurex_k2_dagger2.yaml explains why)
