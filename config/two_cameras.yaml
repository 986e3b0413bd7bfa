# A robot with two D435i: one looking forward, one looking back. Use it with any command
# that takes --config (demo, sweep, sim, run, the node's ~config).
# Poses are row-major 4x4 of the camera's optical frame (x right, y down, z forward) in
# the body frame (x forward, y left, z up).
rig:
  cameras:
    - name: front
      depth_topic: /front/depth/image_rect_raw
      depth_info_topic: /front/depth/camera_info
      color_topic: /front/color/image_raw
      color_info_topic: /front/color/camera_info
      body_from_depth: [0, 0, 1, 0.1,  -1, 0, 0, 0,  0, -1, 0, 0,  0, 0, 0, 1]
      body_from_color: [0, 0, 1, 0.1,  -1, 0, 0, 0,  0, -1, 0, 0,  0, 0, 0, 1]
    - name: rear
      depth_topic: /rear/depth/image_rect_raw
      depth_info_topic: /rear/depth/camera_info
      color_topic: /rear/color/image_raw
      color_info_topic: /rear/color/camera_info
      body_from_depth: [0, 0, -1, -0.1,  1, 0, 0, 0,  0, -1, 0, 0,  0, 0, 0, 1]
      body_from_color: [0, 0, -1, -0.1,  1, 0, 0, 0,  0, -1, 0, 0,  0, 0, 0, 1]
