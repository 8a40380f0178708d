# FutureX K = 2, second generation, world stage (issue 13, item 2; policies/futurex/world_stage.py): f and π of
# the behaviour-cloned futurex2_k2 frozen; W, E_traj, S and G trained on the frozen encoder's own latents, so the
# world model predicts the latents a thinking call meets in closed loop (the joint stage's EMA targets lag the
# online encoder: its rollout was worse than copying z⁰, benchmarks/imagination_error.py). S reads the rollout on
# π's plan detached, so W is trained by L_lat alone; L_lat on the rollout along the expert's plan (w_gt).
name: futurex2_k2_world
kind: futurex
stage: world
data_root: datasets/expert
init_weights: policies/futurex/weights/futurex2_k2.pt
model: {segments: 2, stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 20
samples_per_epoch: 12000
max_minutes: 20
batch_size: 64
lr: 0.0003
threads: 1
seed: 0
refine_all_weight: 1.0
alpha: 0.1
lambda_lat: 1.0
latent_loss: nmse
latent_plan: w_gt
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
