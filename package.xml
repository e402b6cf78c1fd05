<?xml version="1.0"?>
<package format="3">
  <name>rrt_replanner</name>
  <version>0.1.0</version>
  <description>
    Path planning for a Clearpath Husky among static blocks and moving obstacles: the RRT family
    (RRT, RRT*, Modified RRT*, Dynamic RRT) with FCL swept-volume motion checks, an ODE Husky
    simulator, and an experiment tool that runs the same cores without a ROS master.
  </description>
  <maintainer email="rrt_replanner@example.org">rrt_replanner maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>eigen</depend>
  <depend>fcl</depend>
  <depend>urdfdom</depend>
  <depend>urdfdom_headers</depend>
  <depend>tinyxml</depend>
  <depend>yaml-cpp</depend>
  <depend>ompl</depend>
  <depend>cairo</depend>
  <depend>libode-dev</depend>
  <depend>libstb-dev</depend>
  <depend>pkg-config</depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>roscpp</depend>
  <depend>rosbag_storage</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>actionlib_msgs</depend>
  <!-- What the launch files start and the installed Python programs import. -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- launch_free_scripts/slurm_sweep.sh, and the single-node cluster of its test. -->
  <exec_depend>slurm-client</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roswtf</test_depend>
  <test_depend>slurmctld</test_depend>
  <test_depend>slurmd</test_depend>
  <test_depend>munge</test_depend>
</package>
