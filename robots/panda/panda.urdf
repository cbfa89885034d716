<?xml version="1.0"?>
<!-- Franka Emika Panda: the published kinematics (joint origins, axes, position, velocity and effort limits of
     franka_description) with primitive collision geometry (capsules, spheres, boxes) fitted to the links after
     the sphere decomposition of cuRobo's Franka configuration. The fingers are fixed fully open (0.04 m each,
     an 8 cm gap between the pads). Nothing is loaded from the network. -->
<robot name="panda">
  <link name="world"/>
  <link name="panda_link0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.028999999999999998" ixy="0" ixz="0" iyy="0.028999999999999998" iyz="0" izz="0.028999999999999998"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.08"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.08 0 0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.08 0 0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <joint name="panda_base_weld" type="fixed">
    <parent link="world"/>
    <child link="panda_link0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4.97"/>
      <inertia ixx="0.0497" ixy="0" ixz="0" iyy="0.0497" iyz="0" izz="0.0497"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 -0.1000" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.1400"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 -0.1000" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0550 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0500"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0550 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0500"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.646"/>
      <inertia ixx="0.0064600000000000005" ixy="0" ixz="0" iyy="0.0064600000000000005" iyz="0" izz="0.0064600000000000005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0550" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0500"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0550" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1450 0.0000" rpy="1.570796 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0500"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1450 0.0000" rpy="1.570796 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0500"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.229"/>
      <inertia ixx="0.03229" ixy="0" ixz="0" iyy="0.03229" iyz="0" izz="0.03229"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 -0.0800" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0400"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 -0.0800" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0800 0.0400 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.055" length="0.0400"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0800 0.0400 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.055" length="0.0400"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.588"/>
      <inertia ixx="0.03588" ixy="0" ixz="0" iyy="0.03588" iyz="0" izz="0.03588"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0400" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.055" length="0.0400"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0400" rpy="-0.000000 0.000000 0"/>
      <geometry><capsule radius="0.055" length="0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0800 0.0775 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0350"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0800 0.0775 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.06" length="0.0350"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.226"/>
      <inertia ixx="0.01226" ixy="0" ixz="0" iyy="0.01226" iyz="0" izz="0.01226"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0700 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.055" length="0.0300"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0700 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.055" length="0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0250 -0.2000" rpy="-0.896055 0.000000 0"/>
      <geometry><capsule radius="0.05" length="0.0640"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0250 -0.2000" rpy="-0.896055 0.000000 0"/>
      <geometry><capsule radius="0.05" length="0.0640"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0150 0.0875 -0.0950" rpy="-0.165149 0.000000 0"/>
      <geometry><capsule radius="0.03" length="0.0912"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0150 0.0875 -0.0950" rpy="-0.165149 0.000000 0"/>
      <geometry><capsule radius="0.03" length="0.0912"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0150 0.0875 -0.0950" rpy="-0.165149 0.000000 0"/>
      <geometry><capsule radius="0.03" length="0.0912"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0150 0.0875 -0.0950" rpy="-0.165149 0.000000 0"/>
      <geometry><capsule radius="0.03" length="0.0912"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.667"/>
      <inertia ixx="0.01667" ixy="0" ixz="0" iyy="0.01667" iyz="0" izz="0.01667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0800 0.0125 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.05" length="0.0450"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0800 0.0125 0.0000" rpy="-1.570796 0.000000 0"/>
      <geometry><capsule radius="0.05" length="0.0450"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.736"/>
      <inertia ixx="0.00736" ixy="0" ixz="0" iyy="0.00736" iyz="0" izz="0.00736"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0300 0.0300 0.0800" rpy="0.785398 1.570796 0"/>
      <geometry><capsule radius="0.025" length="0.0283"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0300 0.0300 0.0800" rpy="0.785398 1.570796 0"/>
      <geometry><capsule radius="0.025" length="0.0283"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0500 0.0500 0.0850" rpy="0.785398 1.570796 0"/>
      <geometry><capsule radius="0.02" length="0.0283"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0500 0.0500 0.0850" rpy="0.785398 1.570796 0"/>
      <geometry><capsule radius="0.02" length="0.0283"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link8">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.0073" ixy="0" ixz="0" iyy="0.0073" iyz="0" izz="0.0073"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.204 0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.204 0.06"/></geometry>
    </collision>
  </link>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="0.00015"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.027" rpy="0 0 0"/>
      <geometry><box size="0.021 0.02 0.054"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.01 0.027" rpy="0 0 0"/>
      <geometry><box size="0.021 0.02 0.054"/></geometry>
    </collision>
  </link>
  <joint name="panda_finger_joint1" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="0.00015"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.01 0.027" rpy="0 0 0"/>
      <geometry><box size="0.021 0.02 0.054"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.01 0.027" rpy="0 0 0"/>
      <geometry><box size="0.021 0.02 0.054"/></geometry>
    </collision>
  </link>
  <joint name="panda_finger_joint2" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 -0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <transmission name="panda_joint1_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="panda_joint1_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="panda_joint2_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint2"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="panda_joint2_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="panda_joint3_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint3"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="panda_joint3_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="panda_joint4_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint4"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="panda_joint4_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="panda_joint5_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint5"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="panda_joint5_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="panda_joint6_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint6"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="panda_joint6_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="panda_joint7_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint7"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="panda_joint7_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
