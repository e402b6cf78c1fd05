<!-- Recording (launch_free_scripts/record.sh): roslaunch rrt_replanner record.launch bag:=FILE
     [ns:=NS]. The robot's topics in NS, /clock and tf global; `experiment replay` with its
     namespace option replays it. The names are given resolved: rosbag record subscribes in its
     namespace but names a topic in the bag as it was given. -->
<launch>
  <arg name="bag"/>
  <arg name="ns" default="/" doc="the robot's namespace (default the root, as husky_gazebo's robot_namespace)"/>
  <arg name="prefix" value="$(eval '/' + arg('ns').strip('/') + '/' if arg('ns').strip('/') else '/')"/>
  <arg name="topics" value="odom ground_truth/odom scan cmd_vel plan planner/status planner/obstacles world/markers collisions planner/config move_base_simple/goal move_base/goal move_base/cancel move_base/status move_base/result move_base/feedback lockstep/period lockstep/cmd_vel"/>
  <node pkg="rosbag" type="record" name="record" ns="$(arg ns)"
        args="$(eval '-O ' + arg('bag') + ' /clock /tf /tf_static ' + arg('prefix') + (' ' + arg('prefix')).join(arg('topics').split()))"/>
</launch>
