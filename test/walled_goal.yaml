# A goal in a room whose only door, 0.75 m wide, is wider than the Husky (0.67 m) but narrower
# than the Husky with its safety margin: no plan gets in, and none proves the goal unreachable
# (a disk as wide as the robot passes). move_base_patience.test: the goal aborts on patience.
format: 1
name: walled_goal
arena: {size: [14.0, 10.0], wall_thickness: 0.5, wall_height: 1.0}
robot:
  urdf: husky.urdf
  start: [-4.5, 0.0, 0.0]
  goal: [4.2, 0.0, 0.0]
blocks:
  - {name: back, center: [5.5, 0.0], size: [0.4, 3.0], height: 1.0}
  - {name: left, center: [4.0, 1.3], size: [3.0, 0.4], height: 1.0}
  - {name: right, center: [4.0, -1.3], size: [3.0, 0.4], height: 1.0}
  - {name: door_left, center: [2.7, 0.7375], size: [0.4, 0.725], height: 1.0}
  - {name: door_right, center: [2.7, -0.7375], size: [0.4, 0.725], height: 1.0}
