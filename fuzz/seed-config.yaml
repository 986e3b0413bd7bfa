# The simulated rig of the fuzz seeds (fuzz/make-corpus): the default rig with 80 x 60
# pixel cameras, so a bag of a few messages of each topic stays a few tens of KB.
rig:
  cameras:
    - name: "front"
      depth_intrinsics: [42.15, 54.11, 40.0, 30.0]
      depth_size: [80, 60]
      color_intrinsics: [76.875, 76.875, 40.0, 30.0]
      color_size: [80, 60]
