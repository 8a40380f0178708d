# Issue 13: the world-stage recipe of futurex_k2_ws_on_ltf_dagger2 (policies/futurex/world_stage.py: f and π
# frozen; W, E_traj, S and G fresh; NMSE latent loss on w_gt; the augmented copy for S and G) on ltf2_enc1_agg,
# the best π so far. Why: open loop on unseen networks (results/diagnosis/open_loop_turns/open_loop_ws.md) its w
# has the lowest L2 over all 6089 frames (1.15 m; ltf_dagger2 1.27) and turns sharp right and sharp left at
# least as well as ltf_dagger2 (near |dy| 0.67 vs 0.76 and 0.65 vs 0.89), and its validation L1 of w is 0.562
# (ltf_dagger2's 0.608 on the same split). On it, this FutureX's Instant is ltf2_enc1_agg exactly.
name: futurex_k2_ws_on_ltf2_enc1_agg
kind: futurex
stage: world
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_ltf, datasets/dagger1_futurex, datasets/dagger2_ltf, datasets/dagger2_futurex]
extra_share: 0.5
perception_weights: policies/futurex/weights/ltf2_enc1_agg.pt
model: {segments: 2}
epochs: 15
samples_per_epoch: 12000
max_minutes: 60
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
