name: ""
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
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8758110058064441, 0.2898178264358101, 1.38]
          orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
          position: [0.8860231467507401, -0.1004065883177337, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.4055903891724346, 0.2849054300851421, 1.38]
          orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6037114275178947, 0.7199112342031933, 0.7799999999999999]
          orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
    - primitive_poses:
        - orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
          position: [0.8393836571705869, -0.02668601463574363, 0.7799999999999999]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4432916267338153, 0.2253130784842639, 0.7799999999999999]
          orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
          position: [0.6778009897894155, 0.6028017828847487, 1.08]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5114394070495168, 0.4916781113928401, 1.08]
          orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
    - primitive_poses:
        - orientation: [0, 0, 0.2783171469279336, 0.9604892324882645]
          position: [0.3973234197980418, 0.2979725912049974, 1.08]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9190015495501234, 0.4085901308904102, 0.6999999999999998]
          orientation: [0, 0, 0.2783171469279335, 0.9604892324882643]
    - primitive_poses:
        - position: [0.9190015495501234, 0.4085901308904102, 1]
          orientation: [0, 0, 0.2783171469279335, 0.9604892324882643]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.2783171469279335, 0.9604892324882643]
          position: [0.9190015495501234, 0.4085901308904102, 1.3]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9190015495501234, 0.4085901308904102, 1.6]
          orientation: [0, 0, 0.2783171469279335, 0.9604892324882643]
    - primitive_poses:
        - orientation: [0, 0, 0.2783171469279335, 0.9604892324882643]
          position: [1.186322172391258, -0.01394943483548497, 0.82]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - primitive_poses:
        - position: [0.651680926708989, 0.8311296966163053, 0.82]
          orientation: [0, 0, 0.2783171469279335, 0.9604892324882643]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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