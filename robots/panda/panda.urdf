<?xml version="1.0"?>
<!-- Franka Emika Panda: the published kinematics (joint origins, axes, position, velocity and effort limits of
     franka_description) with Franka's own meshes: meshes/collision (the meshes MoveIt and MotionBenchMaker check;
     Drake's proximity geometry is their convex hulls) and meshes/visual. Provenance and licence: meshes/NOTICE.md.
     The two finger joints are prismatic as on the real hand (0 to 0.04 m each); RobotSpec welds them at the
     opening chosen when the world is built (robots/panda/spec.yaml: welded_joints), so the planned joints are
     the seven arm joints. Nothing is loaded from the network. -->
<robot name="panda">
  <link name="world" />
  <link name="panda_link0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="2.9" />
      <inertia ixx="0.028999999999999998" ixy="0" ixz="0" iyy="0.028999999999999998" iyz="0" izz="0.028999999999999998" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/collision/link0.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link0.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_base_weld" type="fixed">
    <parent link="world" />
    <child link="panda_link0" />
    <origin xyz="0 0 0" rpy="0 0 0" />
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="4.97" />
      <inertia ixx="0.0497" ixy="0" ixz="0" iyy="0.0497" iyz="0" izz="0.0497" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/link1.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link1.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0" />
    <child link="panda_link1" />
    <origin xyz="0 0 0.333" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87" />
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.646" />
      <inertia ixx="0.0064600000000000005" ixy="0" ixz="0" iyy="0.0064600000000000005" iyz="0" izz="0.0064600000000000005" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/link2.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link2.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1" />
    <child link="panda_link2" />
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87" />
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="3.229" />
      <inertia ixx="0.03229" ixy="0" ixz="0" iyy="0.03229" iyz="0" izz="0.03229" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/link3.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link3.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2" />
    <child link="panda_link3" />
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87" />
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="3.588" />
      <inertia ixx="0.03588" ixy="0" ixz="0" iyy="0.03588" iyz="0" izz="0.03588" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/link4.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link4.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3" />
    <child link="panda_link4" />
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87" />
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1.226" />
      <inertia ixx="0.01226" ixy="0" ixz="0" iyy="0.01226" iyz="0" izz="0.01226" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/link5.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link5.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4" />
    <child link="panda_link5" />
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12" />
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1.667" />
      <inertia ixx="0.01667" ixy="0" ixz="0" iyy="0.01667" iyz="0" izz="0.01667" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/link6.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link6.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5" />
    <child link="panda_link6" />
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12" />
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.736" />
      <inertia ixx="0.00736" ixy="0" ixz="0" iyy="0.00736" iyz="0" izz="0.00736" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/collision/link7.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/link7.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6" />
    <child link="panda_link7" />
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12" />
  </joint>
  <link name="panda_link8">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7" />
    <child link="panda_link8" />
    <origin xyz="0 0 0.107" rpy="0 0 0" />
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.73" />
      <inertia ixx="0.0073" ixy="0" ixz="0" iyy="0.0073" iyz="0" izz="0.0073" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/hand.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/hand.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8" />
    <child link="panda_hand" />
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483" />
  </joint>
  <link name="panda_leftfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.015" />
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="0.00015" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/visual/finger.obj" />
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="meshes/collision/finger.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand" />
    <child link="panda_leftfinger" />
    <origin xyz="0 0 0.0584" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="20" />
  </joint>
  <link name="panda_rightfinger">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="0.015" />
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="0.00015" />
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159265359" />
      <geometry>
        <mesh filename="meshes/visual/finger.obj" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 3.14159265359" />
      <geometry>
        <mesh filename="meshes/collision/finger.obj" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand" />
    <child link="panda_rightfinger" />
    <origin xyz="0 0 0.0584" rpy="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit lower="0.0" upper="0.04" velocity="0.2" effort="20" />
  </joint>
  <transmission name="panda_joint1_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint1">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_joint1_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="panda_joint2_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint2">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_joint2_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="panda_joint3_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint3">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_joint3_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="panda_joint4_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint4">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_joint4_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="panda_joint5_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint5">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_joint5_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="panda_joint6_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint6">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_joint6_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="panda_joint7_tran">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="panda_joint7">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="panda_joint7_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
