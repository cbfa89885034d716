<?xml version="1.0"?>
<!-- A four-joint arm for the README's "your own robot" example: a box base, three capsule links and a box hand.
     Not one of the shipped robots; limits and sizes in SI units (m, rad, rad/s, N m). -->
<robot name="arm4">
  <link name="world"/>
  <link name="base">
    <inertial><mass value="5.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="world_base" type="fixed"><parent link="world"/><child link="base"/></joint>
  <link name="link1">
    <inertial><origin xyz="0 0 0.15"/><mass value="2.0"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.005"/></inertial>
    <visual><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><capsule radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" velocity="2.0" effort="50"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.2 0 0"/><mass value="1.5"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
    <visual><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.4"/></geometry></visual>
    <collision><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><geometry><capsule radius="0.04" length="0.32"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" velocity="2.0" effort="50"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.175 0 0"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0.175 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.035" length="0.35"/></geometry></visual>
    <collision><origin xyz="0.175 0 0" rpy="0 1.5708 0"/><geometry><capsule radius="0.035" length="0.28"/></geometry></collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="2.5" effort="30"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0.06 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0.06 0 0"/><geometry><box size="0.12 0.1 0.04"/></geometry></visual>
    <collision><origin xyz="0.06 0 0"/><geometry><box size="0.12 0.1 0.04"/></geometry></collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="hand"/><origin xyz="0.35 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="10"/>
  </joint>
</robot>
