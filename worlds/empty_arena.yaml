# An empty 20 x 20 m arena: the optimum is the straight line, a baseline for planners and the
# simulator (no block, no traffic).
format: 1
name: empty_arena
arena: {size: [20.0, 20.0], wall_thickness: 0.5, wall_height: 1.0}
robot:
  urdf: husky.urdf
  start: [-8.0, -8.0, 0.0]
  goal: [8.0, 8.0, 0.0]
blocks: []
