<!-- Just the planner, against a running simulator (launch_free_scripts/planner.sh).
     roslaunch rrt_replanner planner.launch [algorithm:=drrt] [use_world_goal:=true]
     [ns:=NS] [frame_prefix:=PREFIX] ...
     The node is NS/planner: it takes NS/odom, NS/scan and NS/move_base_simple/goal, serves the
     NS/move_base action, sends NS/cmd_vel and NS/plan, says NS/planner/status; its frames are map, PREFIXodom and PREFIXbase_link. -->
<launch>
  <arg name="world" default="$(find rrt_replanner)/worlds/report.yaml"/>
  <arg name="algorithm" default="drrt" doc="rrt, rrt_star, modified_rrt_star, modified_informed_rrt_star, modified_bit_star, drrt, rrtx"/>
  <arg name="iterations" default="1000"/>
  <arg name="seed" default="0"/>
  <arg name="use_world_goal" default="false" doc="else wait for a goal on the move_base action or move_base_simple/goal"/>
  <arg name="lockstep" default="false" doc="answer sim_node's lockstep periods (sim.launch lockstep:=true)"/>
  <arg name="planner_patience" default="0.0" doc="s a goal's searches may find no path before it aborts; 0: for ever"/>
  <arg name="ns" default="/" doc="the robot's namespace (default the root, as husky_gazebo's robot_namespace)"/>
  <arg name="frame_prefix" default="" doc="put before the robot's frames, as sim.launch's"/>
  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg ns)">
    <node pkg="rrt_replanner" type="planner_node" name="planner" required="true" output="screen">
      <param name="world" value="$(arg world)"/>
      <param name="algorithm" value="$(arg algorithm)"/>
      <param name="iterations" value="$(arg iterations)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="use_world_goal" value="$(arg use_world_goal)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="planner_patience" value="$(arg planner_patience)"/>
      <param name="frame_prefix" value="$(arg frame_prefix)"/>
    </node>
  </group>
</launch>
