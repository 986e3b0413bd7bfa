# Tracking another detector's 3D boxes:
#   lvdot run --det3d boxes.jsonl --config config/det3d.yaml
# A learned detector misses people in bursts and reports clutter and duplicates. Measured on
# the noisy det3d.jsonl of `lvdot sim` (office, corridor, crowd, moving_robot; seeds 1, 2;
# 20 s each; `lvdot eval --all-obstacles`, IoU 0.3): MOTA 0.872 with 29 identity switches
# over 40 true tracks, against 0.787 / 130 with the defaults and 0.665 / 199 for the AB3DMOT
# baseline (`--tracker ab3dmot`). Table and commands in docs/benchmarks.md.
tracker:
  max_coast_seconds: 2.0  # keep a lost person's track through a burst of misses
  confirm_hits: 3         # report a track once seen three times: one-frame clutter never shows
  birth_clearance: 0.6    # m: a duplicate box next to a track is not a new person
association:
  box_gate: 0.8           # m, planar centre gate of a box against the prediction
  box_gate_per_second: 0.8
kalman:                   # boxes jitter more than clusters: smoother, near constant velocity
  r_pos: 0.03
  q_acc: 0.002
  r_acc: 5.0
