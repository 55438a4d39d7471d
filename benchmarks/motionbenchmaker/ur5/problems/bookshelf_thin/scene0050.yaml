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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.6487399677437535, 0.8728532553101285, 0.4400000000000001]
          orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.3200026349075728, 0.7681893897929108, 1.44]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.3978618855270883, 0.6962205807448821, 0.4400000000000001]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.9969416698867437, 0.5509947527901183, 0.6900000000000001]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.7419124663883818, 0.3781991464278218, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.4822412035519142, 1.026755555570025, 0.9400000000000001]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.1991473341446311, 0.8799013828296137, 0.9400000000000001]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.8811630868387328, 0.658014107188388, 1.19]
    - primitive_poses:
        - position: [0.5844729235692572, 0.5237276007039853, 1.19]
          orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4007600704692532, 0.9161830417102684]
          position: [0.6888745693885112, 0.8357550369352104, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - primitive_poses:
        - position: [1.23524090333369, 0.6030777647996605, 0.82]
          orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
          position: [0.5009017426166067, 1.281860496634619, 0.82]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
          position: [0.8279712642327152, 0.1624742683694102, 0.82]
      id: leg_fl
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.09363210351563148, 0.8412570002043689, 0.82]
          orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
    - primitive_poses:
        - position: [0.6644365034246609, 0.7221673825020146, 0.35]
          orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
    - primitive_poses:
        - position: [0.6644365034246609, 0.7221673825020146, 0.85]
          orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6644365034246609, 0.7221673825020146, 0.6]
          orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
      id: shelf_middle_bottom
    - primitive_poses:
        - position: [0.6644365034246609, 0.7221673825020146, 1.1]
          orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.6644365034246609, 0.7221673825020146, 1.35]
          orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
          position: [0.6644365034246609, 0.7221673825020146, 1.6]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4007600704692531, 0.9161830417102683]
          position: [0.6644365034246609, 0.7221673825020146, 0.9]