# A point of an obstacle's predicted path (docs/formats.md §4).
float64 t                     # s after the header stamp
geometry_msgs/Point center    # predicted box centre (m, world frame)
float64[4] cov                # bird's-eye (x, y) covariance, row-major 2 x 2 (m^2)
