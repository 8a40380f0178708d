# Issue 13: ltf2_enc1 (ltf2's recipe with the first generation's encoder) fine-tuned on the expert data plus every
# DAgger round's frames already collected (both rounds, both learners: states of the second generation's drivers,
# labelled by the autopilot), as ltf2_dagger2 was, without collecting new rounds. Why: open loop on the unseen
# networks of benchmarks/open_loop_turns.py, ltf2_enc1 turns sharp right (pose-4 lateral error -0.98 m, near |dy|
# 0.76) where ltf2 under-steers (+2.78, 1.39) (results/diagnosis/open_loop_turns/open_loop_ablations.md); its
# validation L1 of w is 0.587 (ltf2 0.629). The candidate π for the next FutureX world stage.
name: ltf2_enc1_agg
kind: ltf
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_ltf, datasets/dagger1_futurex, datasets/dagger2_ltf, datasets/dagger2_futurex]
extra_share: 0.5
init_weights: policies/futurex/weights/ltf2_enc1.pt
model: {}
epochs: 6
samples_per_epoch: 12000
max_minutes: 60
batch_size: 64
lr: 0.0001
threads: 1
seed: 0
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
