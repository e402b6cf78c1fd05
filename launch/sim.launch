<!-- Just the simulator: sim_node and robot_state_publisher (launch_free_scripts/sim.sh without
     roslaunch). roslaunch rrt_replanner sim.launch [world:=FILE] [seed:=S] [speed:=FACTOR]
     [ns:=NS] [frame_prefix:=PREFIX]
     In namespace NS the robot's topics are NS/odom, NS/scan, ... and with frame_prefix the
     robot's frames are PREFIXodom, PREFIXbase_link, PREFIXlaser and its URDF's other links
     (robot_description gets the prefixed links); map, /clock and /tf are shared. -->
<launch>
  <arg name="world" default="$(find rrt_replanner)/worlds/report.yaml"/>
  <arg name="urdf" default="$(find rrt_replanner)/urdf/husky.urdf" doc="the world's robot URDF"/>
  <arg name="seed" default="0"/>
  <arg name="speed" default="1.0" doc="sim time per wall second; 0 = as fast as possible"/>
  <arg name="paused" default="false"/>
  <arg name="lockstep" default="false" doc="wait for lockstep/cmd_vel every 0.05 s of sim time (planner.launch lockstep:=true)"/>
  <arg name="ns" default="/" doc="the robot's namespace (default the root, as husky_gazebo's robot_namespace)"/>
  <arg name="frame_prefix" default="" doc="put before the robot's frames, e.g. husky_a/"/>
  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg ns)">
    <param if="$(eval frame_prefix == '')" name="robot_description" textfile="$(arg urdf)"/>
    <param unless="$(eval frame_prefix == '')" name="robot_description"
           command="$(find rrt_replanner)/launch_free_scripts/prefix_urdf.py $(arg urdf) $(arg frame_prefix)"/>
    <node pkg="rrt_replanner" type="sim_node" name="sim" required="true" output="screen">
      <param name="world" value="$(arg world)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="real_time_factor" value="$(arg speed)"/>
      <param name="paused" value="$(arg paused)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="frame_prefix" value="$(arg frame_prefix)"/>
    </node>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  </group>
</launch>
