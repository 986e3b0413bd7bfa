# Tracking another detector's 3D boxes (lvdot run --det3d boxes.jsonl --config config/det3d.yaml).
# A learned detector misses people in bursts, reports clutter and duplicates; on the noisy
# det3d.jsonl that `lvdot sim` writes (4 presets x seeds 1, 2, 20 s each) these settings
# gave MOTA 0.853 at 3D IoU 0.3 (every obstacle scored, `lvdot eval --all-obstacles`) with
# 42 identity switches over 40 true tracks, against 0.787 and 130 with the defaults.
tracker:
  max_coast_seconds: 2.0  # keep a lost person's track through a burst of misses
  confirm_hits: 3         # report a track once seen three times: one-frame clutter never shows
  birth_clearance: 0.8    # m: a duplicate box next to a track is not a new person
association:
  box_gate: 0.8           # m, planar centre gate of a box against the prediction
  box_gate_per_second: 0.8
