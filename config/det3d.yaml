# Tracking another detector's 3D boxes:
#   lvdot run --det3d boxes.jsonl --bag recording.bag --config config/det3d.yaml
# (--bag gives the sensor's position at each frame: the range-scaled noise and the coasting
# in plain view need it; without it they are off and the rest applies.)
# A learned detector misses people in bursts and reports clutter and duplicates. Measured on
# the noisy det3d.jsonl of `lvdot sim` (office, corridor, crowd, moving_robot; 20 s each;
# `lvdot eval --all-obstacles`, IoU 0.3), held-out seeds 91-95 / 101-105 (102 / 98 true
# tracks): MOTA 0.946 / 0.936 with 5 / 9 identity switches, against 0.678 / 0.653 with 543 /
# 551 for the AB3DMOT baseline (`--tracker ab3dmot`) and 0.998 / 0.998 with 2 / 3 on the same
# boxes without noise. Tables and commands in
# docs/benchmarks.md.
tracker:
  max_coast_seconds: 2.0  # keep a lost person's track through a burst of misses
  confirm_hits: 3         # report a track once seen three times: one-frame clutter never shows
  confirm_score: 0.6      # ... or at once when its boxes score this high (clutter scores low)
  coast_output_in_view_s: 0.6  # s: a person in plain view the detector missed is still there
  birth_clearance: 0.6    # m: a duplicate box next to a track is not a new person
  merge_distance: 0.3     # m: two tracks this close follow one person; the duplicate goes
  merge_max_unseen_s: 0.4 # s: a track unseen longer is a hidden person, not a duplicate
  nms_distance: 0.45      # m: the weaker of two boxes this close is the same person twice
  reid_seconds: 6.0       # a lost track waits 6 s more: people stay hidden behind others that long
  low_score_coast_s: 1.0  # s: in a burst of misses a person's rare boxes score low; a track
  low_score_gate: 0.5     # ... unseen this long takes them, if within 0.5 m of its prediction
association:
  box_gate: 0.8           # m, planar centre gate of a box against the prediction
  box_gate_per_second: 0.8
  box_gate_from_last_seen: true  # an unseen person may have stopped: gate the whole way
  box_unseen_weight: 0.25 # a track seen just now explains a box better than a coasting one
  box_max_height_change: 0.35  # a cart (0.9 m tall) is no person (1.5-1.9 m)
kalman:                   # boxes jitter more than clusters: smoother, near constant velocity
  r_pos: 0.03             # at range_noise_ref_m, and when the sensor's position is unknown
  r_vel: 0.9
  r_acc: 15.0
  range_noise_per_m: 0.25 # a box's centre scatters more the farther it is (sigma x 1 + 0.25 r)
  range_noise_ref_m: 3.0
  q_acc: 0.002
