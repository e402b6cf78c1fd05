# A static maze of four long walls (24 m of the arena's 30 m width, 0.5 m thick), their 6 m gaps
# alternating right and left: the robot must snake up through five corridors from (-12, -12) to
# (12, 12). The optimum path is about four times the straight line; tests that planners explore
# and that RRT* converges on a path with several turns.
format: 1
name: maze
arena: {size: [30.0, 30.0], wall_thickness: 0.5, wall_height: 1.0}
robot:
  urdf: husky.urdf
  start: [-12.0, -12.0, 0.0]
  goal: [12.0, 12.0, 0.0]
blocks:
  - {name: maze_1, center: [-3.0, -7.5], size: [24.0, 0.5], height: 1.0}  # gap on the right
  - {name: maze_2, center: [3.0, -2.5], size: [24.0, 0.5], height: 1.0}   # gap on the left
  - {name: maze_3, center: [-3.0, 2.5], size: [24.0, 0.5], height: 1.0}   # gap on the right
  - {name: maze_4, center: [3.0, 7.5], size: [24.0, 0.5], height: 1.0}    # gap on the left
