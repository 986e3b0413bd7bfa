# One tracked obstacle (docs/formats.md §4): world-frame axis-aligned box of the whole object.
int32 id                      # track id, stable while the track lives
geometry_msgs/Point center    # box centre (m)
geometry_msgs/Vector3 size    # box extent along x, y, z (m)
geometry_msgs/Vector3 velocity  # m/s
bool dynamic                  # classified as moving
bool person                   # confirmed by a 2D person box
int32 age                     # frames since the track was born
PathPoint[] prediction        # where it will be: steps of prediction.step_s to horizon_s
