# The report's dynamic world with two controllable Huskies swapping corners along the diagonal
# from (-12, 12) to (12, -12): their straight routes cross at the centre, where the report's
# husky_obs_1 and husky_obs_2 pass too, so the two meet head-on among the traffic and each must
# see the other with its laser and give way. Each runs its own planner in its namespace.
format: 1
name: two_robots
arena: {size: [30.0, 30.0], wall_thickness: 0.5, wall_height: 1.0}  # interior, centred on origin
robots:
  - name: husky_1
    namespace: husky_1          # its topics (husky_1/cmd_vel, ...) and frames (husky_1/base_link)
    urdf: husky.urdf
    start: [-12.0, 12.0, -0.785398]   # x, y, yaw (m, m, rad): facing its goal
    goal: [12.0, -12.0, 0.0]
  - name: husky_2
    namespace: husky_2
    urdf: husky.urdf
    start: [12.0, -12.0, 2.356194]
    goal: [-12.0, 12.0, 0.0]
blocks:                       # static boxes, all 1 m high
  - {name: block_1, center: [-6.0, 10.0], size: [2.0, 6.0], height: 1.0}
  - {name: block_2, center: [4.0, 12.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_3, center: [-4.0, -4.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_4, center: [5.0, 5.0], size: [2.0, 4.0], height: 1.0}
  - {name: block_5, center: [-10.0, 0.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_6, center: [10.0, -8.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_7, center: [-3.0, 7.0], size: [2.0, 2.0], height: 1.0}
moving_obstacles:             # the report's two other Huskies
  - name: husky_obs_1
    urdf: husky.urdf
    path: [[0.0, 0.0], [0.0, 12.0], [0.0, -12.0]]
    mode: loop
    speed: 0.8
    drive: kinematic
  - name: husky_obs_2
    urdf: husky.urdf
    path: [[12.0, 0.0], [-7.0, 0.0]]
    mode: patrol
    speed: 0.5
    drive: kinematic
