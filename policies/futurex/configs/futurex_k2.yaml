# FutureX, K = 2 segments (N = 4): the shipped default (`--policy futurex`)
name: futurex_k2
kind: futurex
data_root: data/expert
model: {segments: 2}
epochs: 12
samples_per_epoch: 12000   # an "epoch" here = 12k random samples (the full set is ~75k; one pass would take ~30 min)
max_minutes: 40        # [min] on this 2-core CPU; training stops after the epoch that passes it
batch_size: 64
lr: 0.0003             # Adam; SPEC §10 says 1e-4 for the paper's GPU budget, 3e-4 converges in our CPU budget
threads: 1             # two trainings (futurex, ltf) share the 2 cores
seed: 0
