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
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
          position: [0.414295222074928, 0.8748412062666404, 1.38]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.131710793823134, 0.7211454992035193, 1.38]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
          position: [0.5363171846018788, 0.4474920759731777, 1.38]
    - primitive_poses:
        - position: [0.5909021039926893, 0.8440122754550267, 0.7799999999999999]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - position: [0.1141256704342057, 0.7242152015072122, 0.7799999999999999]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
    - primitive_poses:
        - position: [0.6709746787432107, 0.4239859332619241, 0.7799999999999999]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitive_poses:
        - position: [0.6565982833669921, 0.832544189123822, 1.08]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - primitive_poses:
        - position: [0.3397845216867796, 0.6848236385242172, 1.08]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
          position: [0.4944944353523658, 0.454792757741429, 1.08]
    - primitive_poses:
        - orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
          position: [0.3734077029452831, 0.9834908012186101, 0.6999999999999998]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.3734077029452831, 0.9834908012186101, 1]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.3734077029452831, 0.9834908012186101, 1.3]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3734077029452831, 0.9834908012186101, 1.6]
          orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
    - primitive_poses:
        - orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
          position: [0.8659594863409606, 0.8975097528780742, 0.82]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6434430446119255, 0.7654939897481466]
          position: [-0.1191440804503945, 1.069471849559146, 0.82]