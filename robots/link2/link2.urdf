<?xml version="1.0"?>
<!-- 2 links of 2.5 m x 0.1 m in a chain on a mobile base (x, y) in the z = 0 plane; link angles in (-0.75 pi, 0.75 pi). -->
<robot name="link2">
  <link name="world"/>
  <link name="base_x">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/>
    <child link="base_x"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-20.0" upper="20.0" velocity="10.0" effort="200.0"/>
  </joint>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="y" type="prismatic">
    <parent link="base_x"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-20" upper="20" velocity="10" effort="200"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.3"/>
    </inertial>
    <visual>
      <origin xyz="1.25 0 0" rpy="0 0 0"/>
      <geometry><box size="2.5 0.1 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="1.25 0 0" rpy="0 0 0"/>
      <geometry><box size="2.5 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="theta1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.356194490192345" upper="2.356194490192345" velocity="3.0" effort="200"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.3"/>
    </inertial>
    <visual>
      <origin xyz="1.25 0 0" rpy="0 0 0"/>
      <geometry><box size="2.5 0.1 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="1.25 0 0" rpy="0 0 0"/>
      <geometry><box size="2.5 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="theta2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="2.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.356194490192345" upper="2.356194490192345" velocity="3.0" effort="200"/>
  </joint>
  <transmission name="x_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="x"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="x_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="y_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="y"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="y_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="theta1_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="theta1_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="theta2_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="theta2"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="theta2_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
