<!-- lvdot_node on live topics (or under rosbag play). lvdot is no catkin package: the build
     makes BUILD/ros_pkg/lvdot a package holding lvdot_node, so put it on the package path:
       ROS_PACKAGE_PATH=BUILD/ros_pkg:$ROS_PACKAGE_PATH roslaunch ros/launch/lvdot.launch \
         config:=/path/config.yaml mode:=fused [det2d:=/path/det2d.jsonl] [rviz:=true] -->
<launch>
  <arg name="config" default="" doc="YAML configuration read over the defaults ('' = defaults)"/>
  <arg name="mode" default="fused" doc="fused | lidar | camera"/>
  <arg name="det2d" default="" doc="det2d.jsonl of an outside 2D detector to replay ('' = none)"/>
  <arg name="rviz" default="false" doc="also start RViz with ros/rviz/lvdot.rviz"/>

  <node name="lvdot_node" pkg="lvdot" type="lvdot_node" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="det2d" value="$(arg det2d)"/>
  </node>

  <node if="$(arg rviz)" name="lvdot_rviz" pkg="rviz" type="rviz"
        args="-d $(dirname)/../rviz/lvdot.rviz"/>
</launch>
