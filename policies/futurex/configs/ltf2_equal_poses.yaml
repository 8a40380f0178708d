# Issue 13 ablation: ltf2's recipe (second-generation encoder and expert data) with the FIRST generation's equal
# pose weights (SPEC §10's L_traj). Against ltf2 it isolates the near-pose weights' share of the sharp-right
# under-steer (benchmarks/open_loop_turns.py, sharp-right rows).
name: ltf2_equal_poses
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
