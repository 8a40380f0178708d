# Issue 13 ablation: the second generation's world-stage recipe (policies/futurex/world_stage.py: f and π frozen,
# W, E_traj, S and G fresh, NMSE latent loss on w_gt, the augmented copy for S and G) on the FIRST generation's
# shipped ltf, ltf_dagger2. Why: open loop on unseen networks (results/diagnosis/open_loop_turns/open_loop.md)
# ltf_dagger2's w turns sharp right (pose-4 lateral error +0.49 m) where ltf2_dagger2's under-steers (+1.62) and the
# second generation's refinement on it under-steers more (+2.02). On ltf_dagger2 this FutureX's Instant is the
# shipped LTF exactly (RC 95.8 / 92.8), and Thinking − Instant = FutureX-All − LTF measures thinking alone.
# Data: the second generation's expert and DAgger frames (the first generation's data/ is not on this machine);
# the BEV (bev-v1, 14 channels) is the same.
name: futurex_k2_ws_on_ltf_dagger2
kind: futurex
stage: world
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_ltf, datasets/dagger1_futurex, datasets/dagger2_ltf, datasets/dagger2_futurex]
extra_share: 0.5
perception_weights: policies/futurex/weights/ltf_dagger2.pt
model: {segments: 2}
epochs: 30
samples_per_epoch: 12000
max_minutes: 40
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
world_augment: true
augment_share: 0.5
