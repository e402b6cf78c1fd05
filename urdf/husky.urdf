<?xml version="1.0"?>
<!--
  Clearpath Husky A200, written for rrt_replanner from the platform's public description
  (doc/design.md, "The Husky URDF"): chassis box, four wheels on continuous joints, a 2D laser
  in the front bumper.
  Primitive collision shapes only: the planning footprint is computed from them
  (rrt_replanner::footprintFromUrdf) and the ODE simulator builds its geoms from them.

  Centre of mass: the published inertial puts it at y = -0.085 m, which makes a simulated Husky
  drift and turn poorly; on a left-right symmetric platform that offset is most likely an axis
  mix-up. We put the COM on the centre line, at the published x (-0.00065 m) and at
  z = 0.062 m, a little above the wheel axles, as the body's mass sits low in the chassis.
-->
<robot name="husky">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.00065 0 0.062" rpy="0 0 0"/>
      <mass value="46.034"/>
      <!-- Solid box 0.9874 x 0.5709 x 0.2475 m of 46.034 kg: I = m (b^2 + c^2) / 12. -->
      <inertia ixx="1.4853" ixy="0" ixz="0" iyy="3.9750" iyz="0" izz="4.9904"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.061875" rpy="0 0 0"/>
      <geometry><box size="0.9874 0.5709 0.2475"/></geometry>
      <material name="husky_yellow"><color rgba="0.98 0.78 0.05 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.061875" rpy="0 0 0"/>
      <geometry><box size="0.9874 0.5709 0.2475"/></geometry>
    </collision>
  </link>

  <!-- REP 120: base_footprint on the ground below base_link (wheel radius minus axle height). -->
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_footprint"/>
    <origin xyz="0 0 -0.13228" rpy="0 0 0"/>
  </joint>

  <link name="front_left_wheel_link">
    <inertial>
      <mass value="2.637"/>
      <!-- Solid cylinder r = 0.1651, w = 0.1143 about its axle (y after the rotation below). -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.02084" ixy="0" ixz="0" iyy="0.03594" iyz="0" izz="0.02084"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
      <material name="wheel_black"><color rgba="0.15 0.15 0.15 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
    </collision>
  </link>
  <joint name="front_left_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel_link"/>
    <origin xyz="0.256 0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="front_right_wheel_link">
    <inertial>
      <mass value="2.637"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.02084" ixy="0" ixz="0" iyy="0.03594" iyz="0" izz="0.02084"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
      <material name="wheel_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
    </collision>
  </link>
  <joint name="front_right_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="front_right_wheel_link"/>
    <origin xyz="0.256 -0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="rear_left_wheel_link">
    <inertial>
      <mass value="2.637"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.02084" ixy="0" ixz="0" iyy="0.03594" iyz="0" izz="0.02084"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
      <material name="wheel_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
    </collision>
  </link>
  <joint name="rear_left_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel_link"/>
    <origin xyz="-0.256 0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="rear_right_wheel_link">
    <inertial>
      <mass value="2.637"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.02084" ixy="0" ixz="0" iyy="0.03594" iyz="0" izz="0.02084"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
      <material name="wheel_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1651" length="0.1143"/></geometry>
    </collision>
  </link>
  <joint name="rear_right_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel_link"/>
    <origin xyz="-0.256 -0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- A planar laser in a slot of the front bumper, inside the chassis outline, 0.23 m above the
       ground: low enough that its plane cuts other Huskies' chassis (their top is at 0.32 m),
       which a laser on the top plate would look over. No collision element: it sits inside the
       chassis box, which already bounds it. -->
  <link name="laser">
    <inertial>
      <mass value="0.2"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
      <material name="laser_grey"><color rgba="0.3 0.3 0.35 1.0"/></material>
    </visual>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.44 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
