# FutureX K = 2, DAgger round 2, world stage with the augmented copy (world_augment): S and G also learn on the
# shifted/rotated copy of every training frame (half the samples), so that thinking keeps π's recovery to the lane
# (futurex2_k2_on_ltf2_dagger2, trained on clean frames only, undid it: results/diagnosis/futurex_all_oncoming_lane.md).
# f and π are ltf2_dagger2's, frozen; W, E_traj, S, G start from futurex2_k2_on_ltf2_dagger2. The same frames.
name: futurex2_k2_aug_on_ltf2_dagger2
kind: futurex
stage: world
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_ltf, datasets/dagger1_futurex, datasets/dagger2_ltf, datasets/dagger2_futurex]
extra_share: 0.5
init_weights: policies/futurex/weights/futurex2_k2_on_ltf2_dagger2.pt
perception_weights: policies/futurex/weights/ltf2_dagger2.pt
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
world_augment: true
augment_share: 0.5
