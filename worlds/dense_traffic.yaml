# The report's blocks with ten Huskies on loops and patrols at 0.5-0.9 m/s, two lanes crossing
# the route near most blocks: a stress world the planner was not tuned on, and where it still
# meets Huskies (doc/benchmarks.md).
format: 1
name: dense_traffic
arena: {size: [30.0, 30.0], wall_thickness: 0.5, wall_height: 1.0}  # interior, centred on origin
robot:
  urdf: husky.urdf
  start: [-12.0, 12.0, 0.0]   # x, y, yaw (m, m, rad)
  goal: [12.0, 12.0, 0.0]
blocks:                       # static boxes, all 1 m high
  - {name: block_1, center: [-6.0, 10.0], size: [2.0, 6.0], height: 1.0}
  - {name: block_2, center: [4.0, 12.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_3, center: [-4.0, -4.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_4, center: [5.0, 5.0], size: [2.0, 4.0], height: 1.0}
  - {name: block_5, center: [-10.0, 0.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_6, center: [10.0, -8.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_7, center: [-3.0, 7.0], size: [2.0, 2.0], height: 1.0}
moving_obstacles:
  - {name: p1, urdf: husky.urdf, path: [[0.0, 0.0], [0.0, 12.0], [0.0, -12.0]], mode: loop, speed: 0.8, drive: kinematic}
  - {name: p2, urdf: husky.urdf, path: [[12.0, 0.0], [-7.0, 0.0]], mode: patrol, speed: 0.5, drive: kinematic}
  - {name: p3, urdf: husky.urdf, path: [[-13.0, 7.0], [-8.0, 7.0]], mode: patrol, speed: 0.6, drive: kinematic}
  - {name: p4, urdf: husky.urdf, path: [[8.0, 14.0], [8.0, 2.0]], mode: patrol, speed: 0.7, drive: kinematic}
  - {name: p5, urdf: husky.urdf, path: [[-1.0, 14.0], [-1.0, 9.5]], mode: patrol, speed: 0.5, drive: kinematic}
  - {name: p6, urdf: husky.urdf, path: [[1.0, 9.0], [10.0, 9.0], [10.0, 2.0], [1.0, 2.0]], mode: loop, speed: 0.9, drive: kinematic}
  - {name: p7, urdf: husky.urdf, path: [[-12.0, -8.0], [12.0, -12.0]], mode: patrol, speed: 0.9, drive: kinematic}
  - {name: p8, urdf: husky.urdf, path: [[-8.0, 13.5], [-1.5, 13.5]], mode: patrol, speed: 0.6, drive: kinematic}
  - {name: p9, urdf: husky.urdf, path: [[13.0, 10.0], [6.5, 10.0]], mode: patrol, speed: 0.7, drive: kinematic}
  - {name: p10, urdf: husky.urdf, path: [[-6.0, 4.0], [6.0, 4.0]], mode: patrol, speed: 0.8, drive: kinematic}
