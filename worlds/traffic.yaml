# The report's static world with heavier traffic: five Huskies up to 0.9 m/s, loops and patrols
# across the straight and the diagonal routes (issue 5's stress world).
format: 1
name: traffic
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
  - {name: husky_obs_1, urdf: husky.urdf, path: [[0.0, 0.0], [0.0, 12.0], [0.0, -12.0]], mode: loop, speed: 0.8, drive: kinematic}
  - {name: husky_obs_2, urdf: husky.urdf, path: [[12.0, 0.0], [-7.0, 0.0]], mode: patrol, speed: 0.5, drive: kinematic}
  - {name: husky_obs_3, urdf: husky.urdf, path: [[-13.0, 13.5], [13.0, 13.5]], mode: patrol, speed: 0.9, drive: kinematic}
  - {name: husky_obs_4, urdf: husky.urdf, path: [[8.0, 13.0], [8.0, -13.0]], mode: patrol, speed: 0.7, drive: kinematic}
  - {name: husky_obs_5, urdf: husky.urdf, path: [[-9.0, 5.0], [9.0, 9.5], [9.0, -3.0], [-9.0, -3.0]], mode: loop, speed: 0.9, drive: kinematic}
