robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.040134515407742, 0.2442803680799604, 1.38]
          orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
          position: [0.5604971613088732, 0.5126618263338816, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
          position: [0.5370466126575204, 0.2262957248337419, 1.38]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [0.9634549582740778, 0.3375268116310694, 0.7799999999999999]
          orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6055554213838511, 0.4578685716301711, 0.7799999999999999]
          orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
          position: [0.4116541747365501, 0.3787796373836276, 0.7799999999999999]
      id: Can6
    - id: Can7
      primitive_poses:
        - position: [0.7365864301891766, 0.613411078420925, 1.08]
          orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
          position: [0.7598606766902942, 0.2702251264092969, 1.08]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912153, 0.9413776596493176]
          position: [0.3444758021359825, 0.4604721322637791, 1.08]
      id: Can9
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912152, 0.9413776596493175]
          position: [0.9198518157534628, 0.5479921771346878, 0.6999999999999998]
      id: shelf_bottom
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9198518157534628, 0.5479921771346878, 1]
          orientation: [0, 0, 0.3373545640912152, 0.9413776596493175]
    - primitive_poses:
        - position: [0.9198518157534628, 0.5479921771346878, 1.3]
          orientation: [0, 0, 0.3373545640912152, 0.9413776596493175]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912152, 0.9413776596493175]
          position: [0.9198518157534628, 0.5479921771346878, 1.6]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
      primitive_poses:
        - position: [1.237429865769667, 0.1618002790478615, 0.82]
          orientation: [0, 0, 0.3373545640912152, 0.9413776596493175]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.3373545640912152, 0.9413776596493175]
          position: [0.6022737657372589, 0.934184075221514, 0.82]
name: ""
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
robot_model_name: ur5_robotiq85