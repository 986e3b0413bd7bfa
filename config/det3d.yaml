# Tracking another detector's 3D boxes:
#   lvdot run --det3d boxes.jsonl --config config/det3d.yaml
# A learned detector misses people in bursts and reports clutter and duplicates. Measured on
# the noisy det3d.jsonl of `lvdot sim` (office, corridor, crowd, moving_robot; seeds 1, 2;
# 20 s each; `lvdot eval --all-obstacles`, IoU 0.3): MOTA 0.895 with 7 identity switches
# over 40 true tracks, against 0.815 / 157 with the defaults and 0.677 / 198 for the AB3DMOT
# baseline (`--tracker ab3dmot`); held-out seeds 11, 12: 0.895 / 3. Tables and commands in
# docs/benchmarks.md.
tracker:
  max_coast_seconds: 2.0  # keep a lost person's track through a burst of misses
  confirm_hits: 3         # report a track once seen three times: one-frame clutter never shows
  birth_clearance: 0.6    # m: a duplicate box next to a track is not a new person
  merge_distance: 0.3     # m: two tracks this close follow one person; the duplicate goes
  nms_distance: 0.45      # m: the weaker of two boxes this close is the same person twice
  reid_seconds: 3.0       # a lost track waits 3 s more for its person to reappear
association:
  box_gate: 0.8           # m, planar centre gate of a box against the prediction
  box_gate_per_second: 0.8
  box_gate_from_last_seen: true  # an unseen person may have stopped: gate the whole way
kalman:                   # boxes jitter more than clusters: smoother, near constant velocity
  r_pos: 0.03
  q_acc: 0.002
  r_acc: 5.0
