# FutureX K = 2, DAgger round 2, world stage (policies/futurex/world_stage.py; see futurex2_k2_world.yaml): f and π
# of futurex2_k2_dagger2 frozen, W, E_traj, S and G trained on the frozen encoder's own latents, on the same frames
# as that round's joint stage (the expert's and every DAgger round's so far, half of each epoch from the rounds).
name: futurex2_k2_dagger2_world
kind: futurex
stage: world
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_futurex, datasets/dagger2_futurex]
extra_share: 0.5
init_weights: policies/futurex/weights/futurex2_k2_dagger2.pt
model: {segments: 2, stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 20
samples_per_epoch: 12000
max_minutes: 30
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
