<?xml version="1.0"?>
<package format="2">
  <name>lvdot_msgs</name>
  <version>0.1.0</version>
  <description>Messages and service of the lvdot ROS1 node (tracked dynamic obstacles).</description>
  <maintainer email="lvdot@example.com">lvdot</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
