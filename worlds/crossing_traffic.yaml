# The report's blocks with five Huskies patrolling lanes across the route along y = -10 at
# 0.5-0.9 m/s: a stress world the planner was not tuned on.
format: 1
name: crossing_traffic
arena: {size: [30.0, 30.0], wall_thickness: 0.5, wall_height: 1.0}  # interior, centred on origin
robot:
  urdf: husky.urdf
  start: [-13.0, -10.0, 0.0]   # x, y, yaw (m, m, rad)
  goal: [13.0, -10.0, 0.0]
blocks:                       # static boxes, all 1 m high
  - {name: block_1, center: [-6.0, 10.0], size: [2.0, 6.0], height: 1.0}
  - {name: block_2, center: [4.0, 12.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_3, center: [-4.0, -4.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_4, center: [5.0, 5.0], size: [2.0, 4.0], height: 1.0}
  - {name: block_5, center: [-10.0, 0.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_6, center: [10.0, -8.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_7, center: [-3.0, 7.0], size: [2.0, 2.0], height: 1.0}
moving_obstacles:
  - {name: c1, urdf: husky.urdf, path: [[-8.0, -14.0], [-8.0, -6.0]], mode: patrol, speed: 0.5, drive: kinematic}
  - {name: c2, urdf: husky.urdf, path: [[-3.0, -5.0], [-3.0, -14.0]], mode: patrol, speed: 0.9, drive: kinematic}
  - {name: c3, urdf: husky.urdf, path: [[2.0, -14.0], [2.0, -6.0]], mode: patrol, speed: 0.7, drive: kinematic}
  - {name: c4, urdf: husky.urdf, path: [[7.0, -6.0], [7.0, -14.0]], mode: patrol, speed: 0.8, drive: kinematic}
  - {name: c5, urdf: husky.urdf, path: [[11.0, -13.0], [11.0, -7.0]], mode: patrol, speed: 0.6, drive: kinematic}
