<!-- planner_node on a Clearpath Husky, by remapping only: husky_base on the robot, or
     husky_gazebo in simulation (sim:=true). The Husky's stack drives husky_velocity_controller/
     cmd_vel, publishes odometry/filtered (robot_localization's ekf, odom -> base_link) and the
     front laser on front/scan; map_server publishes the map on `map` (or the planner reads
     map_file itself); a localisation node (amcl, or a static map -> odom) publishes map -> odom.
     Goals: the move_base action on NS/move_base, or NS/move_base_simple/goal (rviz).
     roslaunch rrt_replanner husky.launch [map_file:=FILE.yaml] [sim:=true] [algorithm:=drrt] -->
<launch>
  <arg name="map_file" default="" doc="a map_server YAML the planner reads itself; empty: the map topic"/>
  <arg name="sim" default="false" doc="true under husky_gazebo: follow /clock"/>
  <arg name="algorithm" default="drrt" doc="rrt, rrt_star, modified_rrt_star, modified_informed_rrt_star, modified_bit_star, drrt, rrtx"/>
  <arg name="iterations" default="1000"/>
  <arg name="seed" default="0"/>
  <arg name="unknown_cells" default="occupied" doc="occupied or free"/>
  <arg name="urdf" default="$(find rrt_replanner)/urdf/husky.urdf" doc="the robot, for its footprint"/>
  <arg name="planner_patience" default="0.0" doc="s a goal's searches may find no path before it aborts; 0: for ever"/>
  <arg name="ns" default="/" doc="the robot's namespace"/>
  <arg name="cmd_vel" default="husky_velocity_controller/cmd_vel"/>
  <arg name="odom" default="odometry/filtered"/>
  <arg name="scan" default="front/scan"/>
  <arg name="map" default="map"/>
  <arg name="global_frame" default="map"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="robot_base_frame" default="base_link"/>
  <param name="/use_sim_time" value="$(arg sim)"/>
  <group ns="$(arg ns)">
    <node pkg="rrt_replanner" type="planner_node" name="planner" required="true" output="screen">
      <remap from="cmd_vel" to="$(arg cmd_vel)"/>
      <remap from="odom" to="$(arg odom)"/>
      <remap from="scan" to="$(arg scan)"/>
      <remap from="map" to="$(arg map)"/>
      <param name="map_source" value="$(eval 'file' if map_file else 'topic')"/>
      <param if="$(eval map_file != '')" name="map_file" value="$(arg map_file)"/>
      <param name="unknown_cells" value="$(arg unknown_cells)"/>
      <param name="urdf" value="$(arg urdf)"/>
      <param name="algorithm" value="$(arg algorithm)"/>
      <param name="iterations" value="$(arg iterations)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="planner_patience" value="$(arg planner_patience)"/>
      <param name="global_frame" value="$(arg global_frame)"/>
      <param name="odom_frame" value="$(arg odom_frame)"/>
      <param name="robot_base_frame" value="$(arg robot_base_frame)"/>
    </node>
  </group>
</launch>
