<!-- sacnav_planner: a trained policy (or a classical planner) as a local planner.
     Example (robot): roslaunch sacnav_ros planner.launch policy:=/path/to/policy.sacnav
     Example (no policy yet): roslaunch sacnav_ros planner.launch planner:=dwa
     Example (no map, the node plans on its scans): ... global_plan:=explored
     Every parameter is listed in docs/ROS.md; put overrides in a YAML file and pass config:=FILE. -->
<launch>
  <arg name="policy" default="" doc="policy file (policy.sacnav of a training run)"/>
  <arg name="planner" default="" doc="classical planner (dwa, apf) when no policy is given"/>
  <arg name="config" default="" doc="optional YAML with parameter overrides (docs/ROS.md)"/>
  <arg name="global_plan" default="" doc="topic | explored (empty: the config's, else topic)"/>
  <arg name="scan" default="scan"/>
  <arg name="odom" default="odom"/>
  <arg name="cmd_vel" default="cmd_vel"/>

  <node pkg="sacnav_ros" type="sacnav_planner" name="sacnav_planner" output="screen">
    <rosparam if="$(eval arg('config') != '')" command="load" file="$(arg config)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="planner" value="$(arg planner)"/>
    <param name="scan_topic" value="$(arg scan)"/>
    <param name="odom_topic" value="$(arg odom)"/>
    <param name="cmd_vel_topic" value="$(arg cmd_vel)"/>
    <param if="$(eval arg('global_plan') != '')" name="global_plan" value="$(arg global_plan)"/>
  </node>
</launch>
