# The ltf baseline of the second generation (issue 13): the same encoder (4x4 / 4 stem) and policy head as
# futurex2_k2, L_traj on w only, the same near-pose weights, the same expert data.
name: ltf2
kind: ltf
data_root: datasets/expert
model: {stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 14
samples_per_epoch: 12000
max_minutes: 75
batch_size: 64
lr: 0.0003
threads: 1
seed: 0
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
