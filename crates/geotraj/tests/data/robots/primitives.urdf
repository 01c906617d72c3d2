<?xml version="1.0"?>
<!-- A small arm drawn with URDF primitive visuals (boxes, cylinders, spheres), written for the
     visual tests: two revolute joints and one prismatic joint, a fixed joint between moving
     joints, a fixed tool link after the tip, a fixed sensor link off the chain, colours inline
     and by the name of a top-level material, and one mesh visual (not drawn). -->
<robot name="primitives">
  <material name="grey">
    <color rgba="0.5 0.5 0.55 1"/>
  </material>
  <material name="orange">
    <color rgba="0.9 0.5 0.1 1"/>
  </material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="50"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="2"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0.02 0.15" rpy="0.1 0.2 0.3"/>
      <geometry><box size="0.08 0.06 0.3"/></geometry>
      <material name="blue"><color rgba="0.2 0.3 0.8 1"/></material>
    </visual>
  </link>

  <joint name="j1_shoulder" type="fixed">
    <parent link="link1"/>
    <child link="shoulder"/>
    <origin xyz="0.05 0 0.3" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="shoulder">
    <visual>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="j2" type="revolute">
    <parent link="shoulder"/>
    <child link="link2"/>
    <origin xyz="0 0 0.02" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="40"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.125"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0.4 -0.2"/>
      <geometry><cylinder radius="0.03" length="0.25"/></geometry>
    </visual>
  </link>

  <joint name="j2_sensor" type="fixed">
    <parent link="link2"/>
    <child link="sensor"/>
    <origin xyz="0.04 0 0.1" rpy="0 0 1.0"/>
  </joint>
  <link name="sensor">
    <visual>
      <origin xyz="0.01 0 0" rpy="0.5 0 0"/>
      <geometry><box size="0.02 0.03 0.04"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <joint name="j3" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.25" rpy="0 0 0.5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" velocity="0.5" effort="100"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.1"/></geometry>
    </visual>
    <visual>
      <geometry><mesh filename="package://primitives/meshes/link3.stl"/></geometry>
    </visual>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="link3"/>
    <child link="tool0"/>
    <origin xyz="0 0.01 0.1" rpy="0 0 0.7"/>
  </joint>
  <link name="tool0">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
      <material name="unknown-material"/>
    </visual>
  </link>
</robot>
