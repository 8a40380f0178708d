# FutureX K = 2 as a world stage on the ltf baseline (policies/futurex/world_stage.py, perception_weights): f and π
# are ltf2's, frozen, so this FutureX's Instant plans are ltf2's exactly and Thinking − Instant (= FutureX-All −
# LTF) measures thinking alone. W, E_traj, S, G start fresh (seeded) and train on ltf2's own latents. Why: the joint
# stage's π (futurex2_k2, trained with L_lat and S's gradients through the encoder) drives far worse than ltf2's
# on the same data and recipe (town01_like seeds 0-2, 18 pairs: Instant − ltf2 ΔDS -29.2 [-39.5, -17.2]).
name: futurex2_k2_on_ltf2
kind: futurex
stage: world
data_root: datasets/expert
perception_weights: policies/futurex/weights/ltf2.pt
model: {segments: 2, stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 30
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
