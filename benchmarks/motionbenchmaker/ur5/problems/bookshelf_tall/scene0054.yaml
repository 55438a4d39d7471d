robot_model_name: ur5_robotiq85
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
          position: [1.043677818790816, -0.1367237759523849, 1.38]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
          position: [0.8441136016120223, -0.1793955718467337, 1.38]
      id: Can2
    - primitive_poses:
        - position: [0.3771998488603412, 0.3916459827595692, 1.38]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.050328350096501, -0.1519903813028494, 0.7799999999999999]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
          position: [0.8240758196417658, -0.1333979070921785, 0.7799999999999999]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [0.6186497695705147, -0.1626135916946332, 0.7799999999999999]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
    - primitive_poses:
        - position: [0.8672247992252506, 0.268332375020493, 1.08]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7226277060509749, 0.09948097769945413, 1.08]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.606175341394846, -0.1339779589643785, 1.08]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
    - primitive_poses:
        - orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
          position: [0.9755291721679082, 0.2701050169519635, 0.6999999999999998]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
          position: [0.9755291721679082, 0.2701050169519635, 1]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.9755291721679082, 0.2701050169519635, 1.3]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
    - primitive_poses:
        - orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
          position: [0.9755291721679082, 0.2701050169519635, 1.6]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [1.175217346769712, -0.1882885180419318, 0.82]
          orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.2039766285781404, 0.9789757581237113]
          position: [0.7758409975661047, 0.7284985519458589, 0.82]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
allowed_collision_matrix:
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
  entry_names: [base_link, box_link, ee_link, forearm_link, fts_robotside, fts_toolside, robotiq_85_base_link, robotiq_85_left_finger_link, robotiq_85_left_finger_tip_link, robotiq_85_left_inner_knuckle_link, robotiq_85_left_knuckle_link, robotiq_85_right_finger_link, robotiq_85_right_finger_tip_link, robotiq_85_right_inner_knuckle_link, robotiq_85_right_knuckle_link, shoulder_link, upper_arm_link, wrist_1_link, wrist_2_link, wrist_3_link]