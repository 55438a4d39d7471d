robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
          position: [0.9285827015003711, -0.1274960165201172, 1.38]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7016419303264263, 0.3810583018205208, 1.38]
          orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
          position: [0.5297452676129516, -0.1601473973854398, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [0.9017548340218754, 0.3841449823560602, 0.7799999999999999]
          orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
          position: [0.7064009471886286, 0.2902978959478793, 0.7799999999999999]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [0.5127318331478511, 0.1643200844602877, 0.7799999999999999]
          orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
    - id: Can7
      primitive_poses:
        - position: [0.9306552071850727, -0.167021292971821, 1.08]
          orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - position: [0.7314519906246286, -0.187456845339678, 1.08]
          orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
    - primitive_poses:
        - position: [0.5386030072163795, -0.3290755741074839, 1.08]
          orientation: [0, 0, 0.02619048914553638, 0.9996569703044729]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.019061323107804, 0.05670852986614663, 0.6999999999999998]
          orientation: [0, 0, 0.02619048914553637, 0.9996569703044728]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.019061323107804, 0.05670852986614663, 1]
          orientation: [0, 0, 0.02619048914553637, 0.9996569703044728]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.019061323107804, 0.05670852986614663, 1.3]
          orientation: [0, 0, 0.02619048914553637, 0.9996569703044728]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.019061323107804, 0.05670852986614663, 1.6]
          orientation: [0, 0, 0.02619048914553637, 0.9996569703044728]
    - primitive_poses:
        - position: [1.045242828137823, -0.4426055284121708, 0.82]
          orientation: [0, 0, 0.02619048914553637, 0.9996569703044728]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [0.9928798180777852, 0.5560225881444643, 0.82]
          orientation: [0, 0, 0.02619048914553637, 0.9996569703044728]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
allowed_collision_matrix:
  entry_names: [base_link, box_link, ee_link, forearm_link, fts_robotside, fts_toolside, robotiq_85_base_link, robotiq_85_left_finger_link, robotiq_85_left_finger_tip_link, robotiq_85_left_inner_knuckle_link, robotiq_85_left_knuckle_link, robotiq_85_right_finger_link, robotiq_85_right_finger_tip_link, robotiq_85_right_inner_knuckle_link, robotiq_85_right_knuckle_link, shoulder_link, upper_arm_link, wrist_1_link, wrist_2_link, wrist_3_link]
  entry_values:
    - [false, true, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, false, false, false, true, true, true, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, false]
    - [false, false, true, false, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, true]
    - [false, false, true, false, false, false, true, false, false, false, false, false, false, false, false, false, false, false, false, true]
    - [false, false, true, false, true, true, false, true, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, false, true, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, false, true, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, false, true, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, false, true, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, false, true, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, false, true, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, true, false, true, false, false, true, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, true, true, false, false, false, true, true, true]
    - [true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false]
    - [false, false, false, true, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false]
    - [false, false, true, true, false, false, true, true, true, true, true, true, true, true, true, false, false, false, true, true]
    - [false, false, true, false, false, false, true, true, true, true, true, true, true, true, true, false, false, true, false, true]
    - [false, false, true, false, true, true, true, true, true, true, true, true, true, true, true, false, false, true, true, false]