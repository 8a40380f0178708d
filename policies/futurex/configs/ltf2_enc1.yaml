# Issue 13 ablation: ltf2's recipe (second-generation expert data, near-pose weights) with the FIRST generation's
# encoder (5 x 5 / 2 stem, three stages 16 / 32 / 64: the model defaults). Against ltf2 it isolates the encoder's
# share of the sharp-right under-steer (benchmarks/open_loop_turns.py, sharp-right rows).
name: ltf2_enc1
kind: ltf
data_root: datasets/expert
model: {}
epochs: 14
samples_per_epoch: 12000
max_minutes: 75
batch_size: 64
lr: 0.0003
threads: 1
seed: 0
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
