<!-- The demo (launch_free_scripts/demo.sh) with roslaunch: simulator, planner, monitor (it
     starts the paused simulation once the planner is up, prints progress and the JSON summary,
     and ends the launch at the goal), and optionally rviz and a bag.
     roslaunch rrt_replanner demo.launch [algorithm:=drrt] [rviz:=true] [bag:=FILE]
     [ns:=NS] [frame_prefix:=PREFIX] ... (the robot in namespace NS, its frames prefixed: see
     sim.launch) -->
<launch>
  <arg name="world" default="$(find rrt_replanner)/worlds/report.yaml"/>
  <arg name="algorithm" default="drrt"/>
  <arg name="iterations" default="1000"/>
  <arg name="seed" default="0"/>
  <arg name="rviz" default="false"/>
  <arg name="speed" default="$(eval 1.0 if arg('rviz') else 0.0)"/>
  <arg name="time_limit" default="300"/>
  <arg name="bag" default=""/>
  <arg name="ns" default="/" doc="the robot's namespace (default the root, as husky_gazebo's robot_namespace)"/>
  <arg name="frame_prefix" default="" doc="put before the robot's frames, e.g. husky_a/"/>
  <include file="$(find rrt_replanner)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="paused" value="true"/>
    <arg name="lockstep" value="true"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <include file="$(find rrt_replanner)/launch/planner.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="iterations" value="$(arg iterations)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="use_world_goal" value="true"/>
    <arg name="lockstep" value="true"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <include if="$(eval bag != '')" file="$(find rrt_replanner)/launch/record.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="ns" value="$(arg ns)"/>
  </include>
  <group ns="$(arg ns)">
    <node if="$(eval bag != '')" pkg="rrt_replanner" type="monitor.py" name="monitor"
          required="true" output="screen" args="--time-limit $(arg time_limit) --bag"/>
    <node unless="$(eval bag != '')" pkg="rrt_replanner" type="monitor.py" name="monitor"
          required="true" output="screen" args="--time-limit $(arg time_limit)"/>
    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
          args="-d $(find rrt_replanner)/rviz/rrt_replanner.rviz"/>
  </group>
</launch>
