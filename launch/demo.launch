<!-- The demo (launch_free_scripts/demo.sh) with roslaunch: simulator, planner, monitor (it
     starts the paused simulation once the planner is up, prints progress and the JSON summary,
     and ends the launch at the goal), and optionally rviz and a bag.
     roslaunch rrt_replanner demo.launch [algorithm:=drrt] [rviz:=true] [bag:=FILE] ... -->
<launch>
  <arg name="world" default="$(find rrt_replanner)/worlds/report.yaml"/>
  <arg name="algorithm" default="drrt"/>
  <arg name="iterations" default="1000"/>
  <arg name="seed" default="0"/>
  <arg name="rviz" default="false"/>
  <arg name="speed" default="$(eval 1.0 if arg('rviz') else 0.0)"/>
  <arg name="time_limit" default="300"/>
  <arg name="bag" default=""/>
  <include file="$(find rrt_replanner)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="paused" value="true"/>
    <arg name="lockstep" value="true"/>
  </include>
  <include file="$(find rrt_replanner)/launch/planner.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="iterations" value="$(arg iterations)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="use_world_goal" value="true"/>
    <arg name="lockstep" value="true"/>
  </include>
  <include if="$(eval bag != '')" file="$(find rrt_replanner)/launch/record.launch">
    <arg name="bag" value="$(arg bag)"/>
  </include>
  <node if="$(eval bag != '')" pkg="rrt_replanner" type="monitor.py" name="monitor"
        required="true" output="screen" args="--time-limit $(arg time_limit) --bag"/>
  <node unless="$(eval bag != '')" pkg="rrt_replanner" type="monitor.py" name="monitor"
        required="true" output="screen" args="--time-limit $(arg time_limit)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find rrt_replanner)/rviz/rrt_replanner.rviz"/>
</launch>
