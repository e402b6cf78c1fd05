# A serpentine of five corridors 5 m wide, separated by walls 2 m thick and joined at alternate
# ends by gaps of 2 m, little more than the Husky's diagonal with the safety margin (1.5 m): the
# robot snakes from the first corridor's left end to the last one's, a route of about 106 m
# where the straight line is 28 m. Long routes through narrow bends are where a planner that
# extends one nearest node one step at a time runs out of samples: most samples fall in corridors
# already explored, few reach the next bend.
format: 1
name: serpentine
arena: {size: [26.0, 33.0], wall_thickness: 0.5, wall_height: 1.0}
robot:
  urdf: husky.urdf
  start: [-10.5, -14.0, 0.0]
  goal: [-10.5, 14.0, 0.0]
blocks:
  - {name: bend_1, center: [-1.0, -10.5], size: [24.0, 2.0], height: 1.0}  # gap on the right
  - {name: bend_2, center: [1.0, -3.5], size: [24.0, 2.0], height: 1.0}    # gap on the left
  - {name: bend_3, center: [-1.0, 3.5], size: [24.0, 2.0], height: 1.0}    # gap on the right
  - {name: bend_4, center: [1.0, 10.5], size: [24.0, 2.0], height: 1.0}    # gap on the left
