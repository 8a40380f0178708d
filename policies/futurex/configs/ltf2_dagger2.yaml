# ltf2, DAgger round 2 (policies/futurex/chain.sh): the shared f and π of ltf and FutureX (FutureX is the world
# stage on top of them, futurex2_k2_on_ltf2_dagger2.yaml); expert data plus every round's DAgger frames of both learners.
name: ltf2_dagger2
kind: ltf
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_ltf, datasets/dagger1_futurex, datasets/dagger2_ltf, datasets/dagger2_futurex]
extra_share: 0.5
init_weights: policies/futurex/weights/ltf2_dagger1.pt
model: {stem_kernel: 4, stem_stride: 4, enc_widths: [32, 64]}
epochs: 6
samples_per_epoch: 12000
max_minutes: 60
batch_size: 64
lr: 0.0001
threads: 2
seed: 0
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
