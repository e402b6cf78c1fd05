# The report's static world from (-12, -12), facing the goal: the start its straight-line cost
# of 'around 34' implies.
format: 1
name: report_static_diagonal
arena: {size: [30.0, 30.0], wall_thickness: 0.5, wall_height: 1.0}  # interior, centred on origin
robot:
  urdf: husky.urdf            # relative to the package's urdf/ folder, or an absolute path
  start: [-12.0, -12.0, 0.785398]   # x, y, yaw (m, m, rad)
  goal: [12.0, 12.0, 0.0]
blocks:                       # static boxes, all 1 m high
  - {name: block_1, center: [-6.0, 10.0], size: [2.0, 6.0], height: 1.0}
  - {name: block_2, center: [4.0, 12.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_3, center: [-4.0, -4.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_4, center: [5.0, 5.0], size: [2.0, 4.0], height: 1.0}
  - {name: block_5, center: [-10.0, 0.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_6, center: [10.0, -8.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_7, center: [-3.0, 7.0], size: [2.0, 2.0], height: 1.0}
