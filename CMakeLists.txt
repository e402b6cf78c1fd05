cmake_minimum_required(VERSION 3.10)
project(rrt_replanner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ROS is for the nodes only: the cores (world/, collision/, planning/, navigation/, sim/) include no
# ROS header.
set(RRT_REPLANNER_ROS_COMPONENTS
  actionlib actionlib_msgs geometry_msgs message_generation move_base_msgs nav_msgs
  rosbag_storage roscpp rosgraph_msgs sensor_msgs std_msgs std_srvs tf2 tf2_geometry_msgs
  tf2_msgs tf2_ros visualization_msgs)
find_package(catkin REQUIRED COMPONENTS ${RRT_REPLANNER_ROS_COMPONENTS})

add_message_files(FILES Clearance.msg Collision.msg LockstepPeriod.msg ObstacleStates.msg
  PlannerConfig.msg PlanningStatus.msg)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

# Debian 12 and Ubuntu 20.04 both ship CMake configs for these.
find_package(Eigen3 REQUIRED)
find_package(fcl REQUIRED)          # FCL >= 0.6 (0.7.0 on Debian 12)
find_package(urdfdom REQUIRED)
# TinyXML, which urdfdom parses with: the URDF reader checks urdfdom's result against the document.
find_library(TINYXML_LIBRARY tinyxml)
if(NOT TINYXML_LIBRARY)
  message(FATAL_ERROR "TinyXML not found (Debian: libtinyxml-dev)")
endif()
find_package(yaml-cpp REQUIRED)
find_package(ompl REQUIRED)         # the peer experiment measures against (OMPL 1.5)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED cairo)  # experiment's pictures
pkg_check_modules(STB REQUIRED stb)      # map_server's images (PGM, PNG)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_world ${PROJECT_NAME}_collision ${PROJECT_NAME}_planning
    ${PROJECT_NAME}_navigation ${PROJECT_NAME}_sim
  CATKIN_DEPENDS actionlib actionlib_msgs geometry_msgs message_runtime move_base_msgs nav_msgs
    roscpp rosgraph_msgs sensor_msgs std_msgs std_srvs visualization_msgs
)

# Warnings apply to our targets only; third-party headers come in as SYSTEM.
set(RRT_REPLANNER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})

# --- world/: model, YAML loader, trajectories, footprint from the URDF -------------------------
add_library(${PROJECT_NAME}_world
  src/world/field_reader.cpp
  src/world/footprint.cpp
  src/world/geometry.cpp
  src/world/input_resolution.cpp
  src/world/map_file.cpp
  src/world/occupancy_grid.cpp
  src/world/one_line.cpp
  src/world/package_share.cpp
  src/world/path_trajectory.cpp
  src/world/urdf_footprint.cpp
  src/world/urdf_robot.cpp
  src/world/world.cpp
  src/world/world_loader.cpp
  src/world/world_map.cpp
)
target_compile_options(${PROJECT_NAME}_world PRIVATE ${RRT_REPLANNER_WARNINGS})
# The programs find the package's data (world files' relative URDF names, the benchmark's default
# world) in the share directory beside the world library's lib/ folder (package_share.h), the
# same way in the devel and in an install space: the devel space gets links to the sources' data.
file(RELATIVE_PATH RRT_REPLANNER_LIB_TO_SHARE
  ${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_LIB_DESTINATION}
  ${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION})
target_compile_definitions(${PROJECT_NAME}_world PRIVATE
  RRT_REPLANNER_LIB_TO_SHARE="${RRT_REPLANNER_LIB_TO_SHARE}")
file(MAKE_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION})
foreach(data_folder urdf worlds)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${data_folder}
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/${data_folder} SYMBOLIC)
endforeach()
target_include_directories(${PROJECT_NAME}_world SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_world ${urdfdom_LIBRARIES} ${TINYXML_LIBRARY} yaml-cpp
  ${STB_LIBRARIES} ${CMAKE_DL_LIBS})

# --- collision/: the motion checker (FCL broadphase, exact swept narrowphase) ------------------
add_library(${PROJECT_NAME}_collision
  src/collision/convex_2d.cpp
  src/collision/edge_motion.cpp
  src/collision/edges_from_pose.cpp
  src/collision/fcl_hull.cpp
  src/collision/motion_checker.cpp
  src/collision/static_scene.cpp
  src/collision/swept_contact.cpp
  src/collision/world_checker.cpp
)
target_compile_options(${PROJECT_NAME}_collision PRIVATE ${RRT_REPLANNER_WARNINGS})
target_link_libraries(${PROJECT_NAME}_collision ${PROJECT_NAME}_world fcl)

# --- planning/: the RRT family and the optimum reference; perception/: the obstacle tracker;
# control/: the path follower -------------------------------------------------------------------
add_library(${PROJECT_NAME}_planning
  src/control/path_follower.cpp
  src/perception/obstacle_tracker.cpp
  src/planning/bidirectional_planner.cpp
  src/planning/birrt_star.cpp
  src/planning/bit_star.cpp
  src/planning/bit_star_queue.cpp
  src/planning/bit_star_samples.cpp
  src/planning/dynamic_rrt.cpp
  src/planning/modified_rrt_star.cpp
  src/planning/nearest_neighbors.cpp
  src/planning/optimum.cpp
  src/planning/path_check.cpp
  src/planning/planner.cpp
  src/planning/replanning_planner.cpp
  src/planning/rrt.cpp
  src/planning/rrt_connect.cpp
  src/planning/rrt_star.cpp
  src/planning/rrt_star_step.cpp
  src/planning/rrtx.cpp
  src/planning/rrtx_graph.cpp
  src/planning/rrtx_obstacles.cpp
  src/planning/rrtx_queue.cpp
  src/planning/rrtx_rewiring.cpp
  src/planning/sampler.cpp
  src/planning/tree.cpp
  src/planning/tree_checks.cpp
  src/planning/tree_extension.cpp
  src/planning/tree_planner.cpp
)
target_compile_options(${PROJECT_NAME}_planning PRIVATE ${RRT_REPLANNER_WARNINGS})
target_link_libraries(${PROJECT_NAME}_planning ${PROJECT_NAME}_collision ${PROJECT_NAME}_world)

# --- navigation/: the supervisor that runs planning, perception and control each cycle, and its
# recovery behaviours ---------------------------------------------------------------------------
add_library(${PROJECT_NAME}_navigation
  src/navigation/cycle_context.cpp
  src/navigation/recovery/back_off.cpp
  src/navigation/recovery/escape.cpp
  src/navigation/recovery/go_on.cpp
  src/navigation/recovery/recovery_behavior.cpp
  src/navigation/recovery/unstick.cpp
  src/navigation/status.cpp
  src/navigation/supervisor.cpp
)
target_compile_options(${PROJECT_NAME}_navigation PRIVATE ${RRT_REPLANNER_WARNINGS})
target_link_libraries(${PROJECT_NAME}_navigation ${PROJECT_NAME}_planning ${PROJECT_NAME}_collision
  ${PROJECT_NAME}_world)

# --- sim/: the ODE simulation core --------------------------------------------------------------
pkg_check_modules(ODE REQUIRED ode)
add_library(${PROJECT_NAME}_sim
  src/sim/clearance_stats.cpp
  src/sim/contact_model.cpp
  src/sim/driven_robot.cpp
  src/sim/laser.cpp
  src/sim/obstacle_driver.cpp
  src/sim/ode_handles.cpp
  src/sim/sim_clock.cpp
  src/sim/simulation.cpp
  src/sim/skid_steer.cpp
  src/sim/vehicle.cpp
  src/sim/vehicle_model.cpp
)
target_compile_options(${PROJECT_NAME}_sim PRIVATE ${RRT_REPLANNER_WARNINGS})
target_include_directories(${PROJECT_NAME}_sim SYSTEM PUBLIC ${ODE_INCLUDE_DIRS})
# sim/ may use world/ and collision/ (the ground-truth clearance's geometry), never planning/.
target_link_libraries(${PROJECT_NAME}_sim ${PROJECT_NAME}_collision ${PROJECT_NAME}_world
  ${ODE_LIBRARIES})

# --- nodes: thin translators between ROS and the cores ------------------------------------------
add_executable(sim_node src/ros/connections.cpp src/ros/lockstep_server.cpp src/ros/pose_messages.cpp
  src/ros/robot_frames.cpp src/ros/robot_topics.cpp src/ros/sim_node.cpp
  src/ros/sim_publisher.cpp)
target_compile_options(sim_node PRIVATE ${RRT_REPLANNER_WARNINGS})
add_dependencies(sim_node ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(sim_node ${PROJECT_NAME}_sim ${PROJECT_NAME}_world ${catkin_LIBRARIES})

# The supervisor fed with ROS messages: planner_node's and `experiment replay`'s translator.
add_library(${PROJECT_NAME}_ros src/ros/goal_lifecycle.cpp src/ros/map_source.cpp
  src/ros/planner_messages.cpp src/ros/planner_settings.cpp src/ros/pose_messages.cpp
  src/ros/robot_frames.cpp src/ros/ros_replanner.cpp)
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${RRT_REPLANNER_WARNINGS})
add_dependencies(${PROJECT_NAME}_ros ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_navigation ${PROJECT_NAME}_planning
  ${PROJECT_NAME}_collision ${PROJECT_NAME}_world ${catkin_LIBRARIES})

add_executable(planner_node src/ros/connections.cpp src/ros/move_base_server.cpp
  src/ros/planner_node.cpp)
target_compile_options(planner_node PRIVATE ${RRT_REPLANNER_WARNINGS})
target_link_libraries(planner_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

# --- experiment: the same cores without a ROS master -------------------------------------------
add_executable(experiment
  src/experiment/anytime.cpp
  src/experiment/anytime_plot.cpp
  src/experiment/anytime_trace.cpp
  src/experiment/arguments.cpp
  src/experiment/batch_grid.cpp
  src/experiment/batch_json.cpp
  src/experiment/batch_merge.cpp
  src/experiment/batch_pool.cpp
  src/experiment/check_command.cpp
  src/experiment/episode_command.cpp
  src/experiment/episode_options.cpp
  src/experiment/episode_runner.cpp
  src/experiment/episode_table.cpp
  src/experiment/json_writer.cpp
  src/experiment/main.cpp
  src/experiment/map_command.cpp
  src/experiment/ompl_bridge.cpp
  src/experiment/ompl_planners.cpp
  src/experiment/ompl_problem.cpp
  src/experiment/picture.cpp
  src/experiment/picture_surface.cpp
  src/experiment/plan_command.cpp
  src/experiment/recorded_config.cpp
  src/experiment/replay_command.cpp
  src/experiment/replay_cycles.cpp
  src/experiment/replay_goals.cpp
  src/experiment/replay_recording.cpp
  src/experiment/sim_bench_command.cpp
  src/experiment/static_planning.cpp
  src/experiment/statistics.cpp
  src/experiment/statistics_json.cpp
  src/experiment/sweep.cpp
  src/experiment/sweep_command.cpp
  src/experiment/table1_budget.cpp
  src/experiment/table1_command.cpp
)
target_compile_options(experiment PRIVATE ${RRT_REPLANNER_WARNINGS})
target_include_directories(experiment SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${CAIRO_INCLUDE_DIRS})
# replay: planner_node's translator on a bag (rosbag_storage reads it; no node, no master).
add_dependencies(experiment ${PROJECT_NAME}_generate_messages_cpp)
target_link_libraries(experiment ${PROJECT_NAME}_ros ${PROJECT_NAME}_navigation
  ${PROJECT_NAME}_planning ${PROJECT_NAME}_collision ${PROJECT_NAME}_sim ${PROJECT_NAME}_world
  ${OMPL_LIBRARIES} ${CAIRO_LIBRARIES} ${catkin_LIBRARIES})

# Benchmark of the swept checks (not a test: it measures, the tests assert).
add_executable(check_benchmark test/check_benchmark.cpp test/oracle.cpp)
target_compile_options(check_benchmark PRIVATE ${RRT_REPLANNER_WARNINGS})
target_link_libraries(check_benchmark ${PROJECT_NAME}_collision ${PROJECT_NAME}_world)

# --- install space: everything the nodes, experiment and the launch files use, so that an install
# (catkin_make install, colcon build) runs without the sources.
install(TARGETS check_benchmark experiment planner_node ${PROJECT_NAME}_collision
    ${PROJECT_NAME}_navigation ${PROJECT_NAME}_planning ${PROJECT_NAME}_ros ${PROJECT_NAME}_sim
    ${PROJECT_NAME}_world sim_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# The folders' contents ("urdf/."): setup.sh's workspace links the checkout's folders, and CMake
# installs a link as a link.
foreach(data_folder launch rviz urdf worlds)
  install(DIRECTORY ${data_folder}/. DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${data_folder})
endforeach()
# The Python programs: the monitor demo.launch starts, the soak's driver node, and the tools that
# sum up bags and runs.
catkin_install_python(PROGRAMS launch_free_scripts/monitor.py launch_free_scripts/plot_bag.py
  launch_free_scripts/ros_vs_episode_summary.py launch_free_scripts/soak_driver.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# sim.launch runs prefix_urdf.py by path, $(find rrt_replanner)/launch_free_scripts/: the source
# folder in the devel space, and so this one in an install space (catkin_lint would have every
# program in lib/).
#catkin_lint: ignore_once wrong_bin_install_destination
install(PROGRAMS launch_free_scripts/prefix_urdf.py
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch_free_scripts)
# The shell scripts of launch_free_scripts/ are not: they drive the checkout's own workspace
# (setup.sh builds it, the others source it through env.sh). From an install space, roslaunch
# does their jobs (demo.launch, sim.launch, planner.launch, record.launch). catkin_lint cannot tell
# them from programs, and its check runs on the whole package, after this file: the pragma holds
# for all of it.
#catkin_lint: ignore uninstalled_script
# Last: catkin_package() has installed package.xml, a link in setup.sh's workspace, as a link; it
# becomes a copy.
install(CODE "set(share_destination ${CATKIN_PACKAGE_SHARE_DESTINATION})")
install(SCRIPT cmake/copy_linked_share.cmake)

# --- tests -------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_world
    test/fuzz/generic_edits.cpp
    test/fuzz/input_watchdog.cpp
    test/fuzz/text_mutator.cpp
    test/fuzz/xml_edits.cpp
    test/fuzz/yaml_edits.cpp
    test/test_footprint.cpp
    test/test_geometry.cpp
    test/test_input_resolution.cpp
    test/test_loader_fuzz.cpp
    test/test_loader_regressions.cpp
    test/test_map_file.cpp
    test/test_occupancy_grid.cpp
    test/test_package_share.cpp
    test/test_trajectory.cpp
    test/test_world_loader.cpp
  )
  target_compile_options(test_world PRIVATE ${RRT_REPLANNER_WARNINGS})
  target_include_directories(test_world PRIVATE test)
  target_compile_definitions(test_world PRIVATE
    RRT_REPLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(test_world SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
  target_link_libraries(test_world ${PROJECT_NAME}_world ${STB_LIBRARIES} ${GTEST_MAIN_LIBRARIES})

  catkin_add_gtest(test_collision
    test/oracle.cpp
    test/test_convex_2d.cpp
    test/test_edges_from_pose.cpp
    test/test_motion_checker.cpp
    test/test_report_failure_cases.cpp
  )
  target_compile_options(test_collision PRIVATE ${RRT_REPLANNER_WARNINGS})
  target_compile_definitions(test_collision PRIVATE
    RRT_REPLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_collision ${PROJECT_NAME}_collision ${PROJECT_NAME}_world
    ${GTEST_MAIN_LIBRARIES})

  catkin_add_gtest(test_planning
    test/oracle.cpp
    test/test_map_planning.cpp
    test/test_nearest_neighbors.cpp
    test/test_optimum.cpp
    test/test_dynamic_rrt.cpp
    test/test_bit_star.cpp
    test/test_narrow_passages.cpp
    test/test_planners.cpp
    test/test_rrt_star_step.cpp
    test/test_rrt_star_step_reference.cpp
    test/rrtx_graph_checks.cpp
    test/test_rrtx.cpp
    test/test_rrtx_graph.cpp
    test/test_rrtx_queue.cpp
  )
  target_compile_options(test_planning PRIVATE ${RRT_REPLANNER_WARNINGS})
  target_include_directories(test_planning PRIVATE test)
  target_compile_definitions(test_planning PRIVATE
    RRT_REPLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_planning ${PROJECT_NAME}_planning ${PROJECT_NAME}_collision
    ${PROJECT_NAME}_world ${GTEST_MAIN_LIBRARIES})

  catkin_add_gtest(test_simulation test/test_sim_clock.cpp test/test_sim_parts.cpp
    test/test_simulation.cpp test/test_simulation_robots.cpp)
  target_compile_options(test_simulation PRIVATE ${RRT_REPLANNER_WARNINGS})
  target_compile_definitions(test_simulation PRIVATE
    RRT_REPLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_simulation ${PROJECT_NAME}_sim ${PROJECT_NAME}_world
    ${GTEST_MAIN_LIBRARIES})

  # rostests: sim_node under a master.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_sim_node_topics test/sim_node.test test/test_sim_node_topics.cpp)
  target_link_libraries(test_sim_node_topics ${catkin_LIBRARIES})
  add_dependencies(test_sim_node_topics sim_node ${PROJECT_NAME}_generate_messages_cpp)
  add_rostest(test/sim_node_rates.test DEPENDENCIES sim_node)
  # rostests: planner_node and sim_node in the closed loop, in a robot's namespace, goals, rates,
  # roswtf on the loop, the map from the map topic, the demo script (one robot and two),
  # `experiment replay` on a demo's bag, and the move_base action.
  foreach(test_file planner_closed_loop_drrt planner_closed_loop_modified_rrt_star
      planner_closed_loop_rrtx planner_namespace planner_goals planner_map_topic
      planner_node_rates roswtf_clean demo_script demo_two_robots rviz_loads replay_bag
      move_base_action move_base_patience husky_remap)
    add_rostest(test/${test_file}.test DEPENDENCIES sim_node planner_node experiment
      ${PROJECT_NAME}_generate_messages_py)
  endforeach()

  # One target per layer above the checker: perception (the tracker), control (the follower),
  # navigation (the supervisor that runs planning, perception and control each cycle, and its
  # recovery behaviours).
  set(layer_tests_perception test/test_obstacle_tracker.cpp)
  set(layer_tests_control test/test_path_follower.cpp)
  set(layer_tests_navigation test/test_cycle_context.cpp test/test_recovery.cpp
    test/test_supervisor.cpp)
  foreach(layer perception control navigation)
    catkin_add_gtest(test_${layer} ${layer_tests_${layer}})
    target_compile_options(test_${layer} PRIVATE ${RRT_REPLANNER_WARNINGS})
    target_compile_definitions(test_${layer} PRIVATE
      RRT_REPLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(test_${layer} ${PROJECT_NAME}_navigation ${PROJECT_NAME}_planning
      ${PROJECT_NAME}_sim ${PROJECT_NAME}_collision ${PROJECT_NAME}_world ${GTEST_MAIN_LIBRARIES})
  endforeach()

  # Python unit test, no master: requirements.list names a package for every import, include,
  # program and node of the sources.
  set(requirements_test ${PROJECT_SOURCE_DIR}/test/requirements_table.py)
  set(requirements_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-requirements_table.xml)
  catkin_run_tests_target(pyunit requirements_table pyunit-requirements_table.xml
    COMMAND "${PYTHON_EXECUTABLE} ${requirements_test} --gtest_output=xml:${requirements_xml}")

  # Python unit test, no master: the zero-latency episodes of test/golden_episodes.jsonl.
  set(golden_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-golden_episodes.xml)
  catkin_run_tests_target(pyunit golden_episodes pyunit-golden_episodes.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/golden_episodes.py --experiment $<TARGET_FILE:experiment> --gtest_output=xml:${golden_xml}"
    DEPENDENCIES experiment)

  # Python unit test, no master: launch_free_scripts/slurm_sweep.sh on a private single-node
  # Slurm cluster gives the rows of one process.
  set(slurm_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-slurm_sweep.xml)
  catkin_run_tests_target(pyunit slurm_sweep pyunit-slurm_sweep.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/slurm_sweep.py --experiment $<TARGET_FILE:experiment> --gtest_output=xml:${slurm_xml}"
    DEPENDENCIES experiment)

  # The experiment executable's command line; test_experiment_batches: --jobs, --shard and merge
  # of table2 and sweep, workers that die.
  set(cli_tests_experiment test/test_experiment_cli.cpp test/test_table1_anytime.cpp)
  set(cli_tests_experiment_batches test/test_experiment_batches.cpp)
  foreach(cli experiment experiment_batches)
    catkin_add_gtest(test_${cli} ${cli_tests_${cli}})
    target_compile_definitions(test_${cli} PRIVATE
      RRT_REPLANNER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      EXPERIMENT_EXECUTABLE="$<TARGET_FILE:experiment>")
    target_link_libraries(test_${cli} ${GTEST_MAIN_LIBRARIES})
    add_dependencies(test_${cli} experiment)
  endforeach()
endif()
