# FutureX, K = 4 segments (N = 2): the K ablation (`--policy futurex --policy-arg k=4`)
name: futurex_k4
kind: futurex
data_root: data/expert
model: {segments: 4}
epochs: 12
samples_per_epoch: 12000   # an "epoch" here = 12k random samples (the full set is ~75k; one pass would take ~30 min)
max_minutes: 40        # [min] on this 2-core CPU; training stops after the epoch that passes it
batch_size: 64
lr: 0.0003             # Adam; SPEC §10 says 1e-4 for the paper's GPU budget, 3e-4 converges in our CPU budget
threads: 1             # two trainings (futurex, ltf) share the 2 cores
seed: 0
# β: dense refinement term + β·mean(e_ref) over all rows. With SPEC §10's loss alone the summarizer
# only learns from rows where it already helps (g = 1); within a CPU budget ~1000x below the paper's
# (50 epochs on 16 GPUs) it never gets there (val e_ref stayed 2.7x e_init). 0 restores SPEC §10.
refine_all_weight: 0.25
