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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [1.050185333268953, 0.487605935068009, 0.4400000000000001]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7642492639780386, 0.2218025327249738, 1.44]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
      id: Can10
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
          position: [0.7529319033570397, 0.4291120701954673, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
          position: [1.093174275118237, -0.2998583818845889, 0.6900000000000001]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - position: [0.7863582165963129, -0.1831855996446176, 0.6900000000000001]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.063545911446065, 0.2428690768029945, 0.9400000000000001]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7708109747895211, 0.1016062008329265, 0.9400000000000001]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.093160787512696, -0.2996113181601092, 1.19]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
    - primitive_poses:
        - position: [0.7927245318014121, -0.2998027071804213, 1.19]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.05775669575055, 0.3489149711016443, 1.44]
          orientation: [0, 0, 0.02726535610730293, 0.9996282310721033]
    - primitive_poses:
        - position: [1.30069294847234, -0.4321290958820412, 0.82]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [1.246182509082152, 0.5663841048306428, 0.82]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
          position: [0.7015850280447296, -0.4648353595161542, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.647074588654541, 0.5336778411965298, 0.82]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9738837685634406, 0.05077437265724432, 0.35]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9738837685634406, 0.05077437265724432, 0.85]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
    - primitive_poses:
        - position: [0.9738837685634406, 0.05077437265724432, 0.6]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9738837685634406, 0.05077437265724432, 1.1]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9738837685634406, 0.05077437265724432, 1.35]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9738837685634406, 0.05077437265724432, 1.6]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.9738837685634406, 0.05077437265724432, 0.9]
          orientation: [0, 0, 0.02726535610730292, 0.9996282310721032]