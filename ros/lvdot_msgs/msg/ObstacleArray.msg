# One output tick of lvdot: header.stamp is the tick's stamp, header.frame_id the world frame.
std_msgs/Header header
Obstacle[] obstacles
