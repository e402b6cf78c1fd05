<!-- Recording (launch_free_scripts/record.sh): roslaunch rrt_replanner record.launch bag:=FILE -->
<launch>
  <arg name="bag"/>
  <node pkg="rosbag" type="record" name="record"
        args="-O $(arg bag) /clock /tf /tf_static /odom /ground_truth/odom /scan /cmd_vel /plan /planner/status /planner/obstacles /world/markers /collisions /planner/config /move_base_simple/goal /lockstep/period /lockstep/cmd_vel"/>
</launch>
