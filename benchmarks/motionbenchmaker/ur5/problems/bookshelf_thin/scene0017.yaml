name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-1.197566636236299, 0.1620912733014561, 0.4400000000000001]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
      id: Can1
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.9040682479786334, 0.07052941818281225, 1.44]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [-0.9564737886538058, -0.0203705215429798, 0.4400000000000001]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
    - primitive_poses:
        - position: [-0.8900292876146744, 0.6955296481941247, 0.6900000000000001]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [-0.6301139743318082, 0.5457163285988957, 0.6900000000000001]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
          position: [-1.2089530298896, 0.1423410239300279, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.9016262601506163, 0.0747651639363722, 0.9400000000000001]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.9887444880735771, 0.52430336837473, 1.19]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
    - primitive_poses:
        - position: [-0.69001603315495, 0.4418133163158052, 1.19]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.202330926162235, 0.1538273824699853, 1.44]
          orientation: [0, 0, 0.9660064907639806, 0.2585178133163357]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.9391438048161213, 1.010770797962905, 0.82]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.438603576099504, 0.1444337175666249, 0.82]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
    - primitive_poses:
        - position: [-0.4193415565783527, 0.7110949351928759, 0.82]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.9188013278617353, -0.1552421452034048, 0.82]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
    - primitive_poses:
        - position: [-0.9289725663389282, 0.4277643263797503, 0.35]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.9289725663389282, 0.4277643263797503, 0.85]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.9289725663389282, 0.4277643263797503, 0.6]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.9289725663389282, 0.4277643263797503, 1.1]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.9289725663389282, 0.4277643263797503, 1.35]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
    - primitive_poses:
        - position: [-0.9289725663389282, 0.4277643263797503, 1.6]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.9289725663389282, 0.4277643263797503, 0.9]
          orientation: [0, 0, 0.9660064907639805, 0.2585178133163357]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]