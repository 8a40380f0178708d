# FutureX K = 2, second generation (issue 13): behaviour cloning on datasets/expert (the autopilot with the
# one-rule guard whose every stop is visible in the BEV, docs/expert_stops.md). Deviations from SPEC §10,
# each from docs/research/world_model_diagnosis.md's ablations (3-min fine-tunes; to be confirmed on this run's
# validation curves and in closed loop):
# - a 4x4 / 4 patchify stem (enc_widths 32, 64): batch-1 inference 37 % faster (issue 16's speed), 20 % faster training;
# - L_lat scale-free (squared error over the running target variance), lambda_lat 1, EMA target encoder,
#   and W supervised on a rollout along the expert's plan (the plan that produced the real future), while S
#   reads the rollout along pi's own plan: rollout error 0.300 / 0.533 against 0.356 / 0.619 as-is (+2 s / +4 s);
# - decoupled refinement: e_ref and the beta term score w.detach() + offsets, so pi learns from e_init only:
#   w's speed bias -0.01 m/s against -0.27 coupled (the slow, unusable Instant), alpha 0.1 because fewer rows
#   reach r > 0.25 once pi no longer chases w_ref;
# - near poses weighted 4,4,2,2,1,1,1,1: the controller reads w0, w1 (speed) and the near look-ahead.
name: futurex2_k2
kind: futurex
data_root: datasets/expert
model: {segments: 2, stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 14
samples_per_epoch: 12000
max_minutes: 75
batch_size: 64
lr: 0.0003
threads: 1
seed: 0
refine_all_weight: 1.0
alpha: 0.1
lambda_lat: 1.0
latent_loss: nmse
target_encoder: ema
latent_plan: w_gt
decouple_refine: true
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
