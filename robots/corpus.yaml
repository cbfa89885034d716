# Real robot descriptions the project is tried on, as their users have them: the URDFs and meshes of the
# example-robot-data package (installed with the test extra), each with the options a user gives on the command
# line (--srdf where the package ships one, --base-frame for a model whose base floats, --joints for the planning group of a robot with more joints
# than an arm, --auto-collision-filters for one that ships no SRDF). `quick: true` entries run in the default test suite; the rest behind the `corpus` marker.
# `python scripts/robot_corpus.py` measures every entry for the results page. `known_issue` says why an entry does not
# yet pass the whole check (its test is an expected failure until that is fixed).
package: example-robot-data
folder: cmeel.prefix/share/example-robot-data/robots
robots:
  - {name: ur5, vendor: Universal Robots, model: ur_description/urdf/ur5_robot.urdf, srdf: ur_description/srdf/ur5.srdf, quick: true}
  - {name: kinova_j2s6s200, vendor: Kinova, model: kinova_description/robots/kinova.urdf, srdf: kinova_description/srdf/kinova.srdf, base_frame: base}
  - {name: ur10, vendor: Universal Robots, model: ur_description/urdf/ur10_robot.urdf, srdf: ur_description/srdf/ur5.srdf}
  - {name: panda, vendor: Franka Emika, model: panda_description/urdf/panda.urdf, srdf: panda_description/srdf/panda.srdf, base_frame: panda_link0}
  - {name: xarm7, vendor: UFactory, model: xarm_description/urdf/xarm7.urdf, srdf: xarm_description/srdf/xarm7.srdf,
     known_issue: joint damping and friction the controller does not compensate (0.13 rad tracking error)}
  - {name: z1, vendor: Unitree, model: z1_description/urdf/z1.urdf, srdf: z1_description/srdf/z1.srdf,
     known_issue: joint damping and friction the controller does not compensate (about 0.05 rad tracking error)}
  - {name: so101, vendor: TheRobotStudio, model: so_arm_description/urdf/so101.urdf, base_frame: base_link,
     known_issue: 20 g links are not stable at the simulation's 1 ms time step}
  - {name: talos_left_arm, vendor: PAL Robotics, model: talos_data/robots/talos_left_arm.urdf, srdf: talos_data/srdf/talos.srdf,
     base_frame: arm_left_1_link, known_issue: the URDF's effort limits cannot hold the arm against gravity}
  - {name: baxter_left_arm, vendor: Rethink Robotics, model: baxter_description/urdf/baxter.urdf,
     srdf: baxter_description/srdf/baxter_manipulation.srdf, base_frame: base,
     joints: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2]}
  - {name: tiago_arm, vendor: PAL Robotics, model: tiago_description/robots/tiago.urdf, base_frame: base_footprint,
     joints: [torso_lift_joint, arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint, arm_7_joint],
     auto_collision_filters: true, known_issue: the URDF's effort limits cannot hold the arm against gravity}
  - {name: pr2_right_arm, vendor: Willow Garage, model: pr2_description/urdf/pr2.urdf,
     srdf: pr2_description/srdf/pr2_manipulation.srdf, base_frame: base_footprint,
     joints: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint,
              r_wrist_flex_joint, r_wrist_roll_joint],
     known_issue: the arm is spring-counterbalanced and the model has no springs (15x the effort limits)}
