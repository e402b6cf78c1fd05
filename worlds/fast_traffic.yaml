# The report's static world with Huskies faster than the robot (which cruises at 1 m/s): three
# lanes across the straight and the diagonal routes, driven at 1.4-1.6 m/s. Outrunning them is
# not an option; the planner has to time its crossings.
format: 1
name: fast_traffic
arena: {size: [30.0, 30.0], wall_thickness: 0.5, wall_height: 1.0}
robot:
  urdf: husky.urdf
  start: [-12.0, 12.0, 0.0]
  goal: [12.0, 12.0, 0.0]
blocks:
  - {name: block_1, center: [-6.0, 10.0], size: [2.0, 6.0], height: 1.0}
  - {name: block_2, center: [4.0, 12.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_3, center: [-4.0, -4.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_4, center: [5.0, 5.0], size: [2.0, 4.0], height: 1.0}
  - {name: block_5, center: [-10.0, 0.0], size: [3.0, 3.0], height: 1.0}
  - {name: block_6, center: [10.0, -8.0], size: [4.0, 2.0], height: 1.0}
  - {name: block_7, center: [-3.0, 7.0], size: [2.0, 2.0], height: 1.0}
moving_obstacles:
  - {name: husky_obs_1, urdf: husky.urdf, path: [[0.0, 0.0], [0.0, 13.0], [0.0, -12.0]], mode: loop, speed: 1.5, drive: kinematic}
  - {name: husky_obs_2, urdf: husky.urdf, path: [[12.0, 0.0], [-7.0, 0.0]], mode: patrol, speed: 1.4, drive: kinematic}
  - {name: husky_obs_3, urdf: husky.urdf, path: [[7.5, 13.0], [7.5, -5.5]], mode: patrol, speed: 1.6, drive: kinematic}
