<!-- Just the simulator: sim_node and robot_state_publisher (launch_free_scripts/sim.sh without
     roslaunch). roslaunch rrt_replanner sim.launch [world:=FILE] [seed:=S] [speed:=FACTOR] -->
<launch>
  <arg name="world" default="$(find rrt_replanner)/worlds/report.yaml"/>
  <arg name="urdf" default="$(find rrt_replanner)/urdf/husky.urdf" doc="the world's robot URDF"/>
  <arg name="seed" default="0"/>
  <arg name="speed" default="1.0" doc="sim time per wall second; 0 = as fast as possible"/>
  <arg name="paused" default="false"/>
  <arg name="lockstep" default="false" doc="wait for lockstep/cmd_vel every 0.05 s of sim time (planner.launch lockstep:=true)"/>
  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(arg urdf)"/>
  <node pkg="rrt_replanner" type="sim_node" name="sim" required="true" output="screen">
    <param name="world" value="$(arg world)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg speed)"/>
    <param name="paused" value="$(arg paused)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
