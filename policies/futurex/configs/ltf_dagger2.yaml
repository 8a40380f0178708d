# The ltf baseline, second DAgger iteration, the same recipe as futurex_k2_dagger2.yaml:
#   futurex-sumo collect --seeds 102,103 --learner ltf \
#       --learner-arg weights=policies/futurex/weights/ltf_dagger.pt --out data/dagger_ltf2
name: ltf_dagger2
kind: ltf
data_root: data/expert
extra_data_roots: [data/dagger_ltf, data/dagger_ltf2]
extra_share: 0.5
init_weights: policies/futurex/weights/ltf_dagger.pt
model: {}
epochs: 6
samples_per_epoch: 12000
max_minutes: 90
batch_size: 64
lr: 0.0001
threads: 1
seed: 0
