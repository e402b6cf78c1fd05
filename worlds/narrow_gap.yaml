# A wall across the arena with one gap of 1.0 m, 0.315 m wider than the Husky (0.685 m): a robot
# must turn to face the gap and drive straight through it; with the default safety margin of
# 0.1 m per side the clearance left is 0.115 m. A third Husky patrols the far side, crossing the
# gap's exit. Tests the checker's exactness and, later, the planners' narrow-passage behaviour.
format: 1
name: narrow_gap
arena: {size: [20.0, 12.0], wall_thickness: 0.5, wall_height: 1.0}
robot:
  urdf: husky.urdf
  start: [-7.0, 0.0, 0.0]
  goal: [7.0, 0.0, 0.0]
blocks:
  - {name: gap_wall_south, center: [0.0, -3.25], size: [0.4, 5.5], height: 1.0}
  - {name: gap_wall_north, center: [0.0, 3.25], size: [0.4, 5.5], height: 1.0}
  - {name: pillar, center: [4.5, 2.5], size: [1.0, 1.0], height: 1.0, yaw: 0.785398}
moving_obstacles:
  - name: husky_patrol
    urdf: husky.urdf
    path: [[3.0, -4.5], [3.0, 4.5]]
    mode: patrol
    speed: 0.6
    drive: kinematic
