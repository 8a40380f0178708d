# The ltf baseline fine-tuned the same way as futurex_k2_dagger.yaml, on DAgger data of its own:
#   futurex-sumo collect --seeds 100,101 --learner ltf --out data/dagger_ltf
name: ltf_dagger
kind: ltf
data_root: data/expert
extra_data_roots: [data/dagger_ltf]
extra_share: 0.5
init_weights: policies/futurex/weights/ltf.pt
model: {}
epochs: 6                  # 72 k samples: a fixed sample budget (≈ 20 min alone), so sharing the cores changes nothing
samples_per_epoch: 12000
max_minutes: 90
batch_size: 64
lr: 0.0001
threads: 1
seed: 0
