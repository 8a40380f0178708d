# FutureX K = 2, DAgger round 1: the world stage (policies/futurex/world_stage.py) on ltf2_dagger1's frozen f and π,
# W, E_traj, S, G starting from futurex2_k2_on_ltf2 (its latents are those of the encoder ltf2_dagger1 was fine-tuned from).
# The same frames as ltf2_dagger1: the expert's and every DAgger round's so far, half of each epoch from the rounds.
name: futurex2_k2_on_ltf2_dagger1
kind: futurex
stage: world
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_ltf, datasets/dagger1_futurex]
extra_share: 0.5
init_weights: policies/futurex/weights/futurex2_k2_on_ltf2.pt
perception_weights: policies/futurex/weights/ltf2_dagger1.pt
model: {segments: 2, stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 30
samples_per_epoch: 12000
max_minutes: 30
batch_size: 64
lr: 0.0003
threads: 2
seed: 0
refine_all_weight: 1.0
alpha: 0.1
lambda_lat: 1.0
latent_loss: nmse
latent_plan: w_gt
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
