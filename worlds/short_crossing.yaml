# A short world for tests and quick looks: 9 m from start to goal past one block, while a Husky
# drives a loop across the way. An episode takes about 15 s of sim time.
format: 1
name: short_crossing
arena: {size: [14.0, 10.0], wall_thickness: 0.5, wall_height: 1.0}
robot:
  urdf: husky.urdf
  start: [-4.5, -1.0, 0.0]
  goal: [4.5, -1.0, 0.0]
blocks:
  - {name: block_1, center: [-1.5, -1.0], size: [1.0, 2.0], height: 1.0}
moving_obstacles:
  - name: husky_obs_1
    urdf: husky.urdf
    path: [[1.0, 3.5], [1.0, -3.5], [3.0, -3.5], [3.0, 3.5]]
    mode: loop
    speed: 0.6
    drive: kinematic
