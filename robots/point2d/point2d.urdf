<?xml version="1.0"?>
<!-- A point (sphere of radius 0.01 m) on two prismatic joints x, y in the z = 0 plane. -->
<robot name="point2d">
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
  <link name="point">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="y" type="prismatic">
    <parent link="base_x"/>
    <child link="point"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-20" upper="20" velocity="10" effort="200"/>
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
</robot>
