<!-- The simulator and the planner together, for a desk test with rviz, rostopic and rosbag.
     Example: roslaunch sacnav_ros demo.launch scenario:=$PWD/scenarios/paper/lab.yaml planner:=dwa
     then send a goal: rostopic pub -1 /move_base_simple/goal geometry_msgs/PoseStamped
       '{header: {frame_id: map}, pose: {position: {x: 2.4, y: 1.8}, orientation: {w: 1}}}'
     The generalist policy needs its sensor layout (docs/ROS.md, "The generalist planner on ROS"):
       roslaunch sacnav_ros demo.launch scenario:=$PWD/scenarios/test/clutter-901030.yaml
         policy:=$PWD/models/generalist.sacnav config:=$PWD/ros/config/generalist.yaml -->
<launch>
  <arg name="scenario" doc="scenario YAML file"/>
  <arg name="policy" default=""/>
  <arg name="planner" default=""/>
  <arg name="config" default="" doc="optional YAML with planner parameter overrides, e.g. config/generalist.yaml"/>
  <arg name="global_plan" default="" doc="topic | explored (empty: the config's, else topic)"/>
  <arg name="time_scale" default="1.0"/>
  <arg name="record" default="false" doc="record the run to sacnav_demo.bag in ROS_HOME"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/sacnav.rviz (needs the rviz package)"/>

  <include file="$(dirname)/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="time_scale" value="$(arg time_scale)"/>
  </include>
  <include file="$(dirname)/planner.launch">
    <arg name="policy" value="$(arg policy)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="global_plan" value="$(arg global_plan)"/>
  </include>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="-O sacnav_demo.bag /odom /scan /cmd_vel /sacnav/status /sacnav/path /sacnav/explored_plan /sacnav_sim/collision /tf /tf_static"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/sacnav.rviz"/>
</launch>
