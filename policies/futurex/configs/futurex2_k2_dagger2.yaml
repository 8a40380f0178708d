# futurex2_k2, DAgger round 2 (policies/futurex/chain.sh): futurex2_k2_dagger1 drives, the autopilot takes over and labels;
# fine-tuned on the expert data plus every round's DAgger frames so far (half of each epoch), same losses.
name: futurex2_k2_dagger2
kind: futurex
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_futurex, datasets/dagger2_futurex]
extra_share: 0.5
init_weights: policies/futurex/weights/futurex2_k2_dagger1.pt
model: {segments: 2, stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 6
samples_per_epoch: 12000
max_minutes: 60
batch_size: 64
lr: 0.0001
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
