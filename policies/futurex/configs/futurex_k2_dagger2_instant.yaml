# Issue 13, "Instant: RC >= 90, a usable mode". The default weights' pi is the draft the summarizer refines
# (beta = 1.0 trained it through w_ref), and as a plan of its own it is too slow: Instant RC 32.3 / 25.1 on
# town01_like / town05_like (10 seeds). This stage (policies/futurex/instant_stage.py) freezes every module of
# futurex_k2_dagger2 (so Thinking and Auto plan to the bit as before) and trains a second head pi_I, initialised
# from pi, on L_traj of its own plan alone, for mode "instant". Data: the collected episodes committed under
# datasets/ (the one-rule guard's expert and both DAgger rounds of both learners; the default's own first-
# generation data is not on disk), the clean frames and their shifted/rotated copy half and half.
name: futurex_k2_dagger2_instant
kind: futurex
stage: instant
data_root: datasets/expert
extra_data_roots: [datasets/dagger1_ltf, datasets/dagger1_futurex, datasets/dagger2_ltf, datasets/dagger2_futurex]
extra_share: 0.5
init_weights: policies/futurex/weights/futurex_k2_dagger2.pt
model: {segments: 2}
epochs: 15
samples_per_epoch: 12000
max_minutes: 30
batch_size: 64
lr: 0.0003
threads: 1
seed: 0
pose_weights: [4, 4, 2, 2, 1, 1, 1, 1]
augment_share: 0.5
