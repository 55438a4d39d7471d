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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
          position: [-0.9753953099690665, 0.09184879779470743, 1.38]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
          position: [-0.7937886682335645, -0.1261870313544673, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
          position: [-0.5877558328881587, -0.06632350527374919, 1.38]
      id: Can3
    - primitive_poses:
        - position: [-0.9572609540482665, 0.2981652586556572, 0.7799999999999999]
          orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitive_poses:
        - position: [-0.8046488065315643, -0.2497439587628338, 0.7799999999999999]
          orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitive_poses:
        - position: [-0.5769631279949466, 0.056466225247097, 0.7799999999999999]
          orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitive_poses:
        - position: [-0.9419071706227936, 0.4728468558959373, 1.08]
          orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7837916769221159, -0.01245021734002377, 1.08]
          orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5821162441577199, -0.002161315413956783, 1.08]
          orientation: [0, 0, 0.9990393888526249, 0.04382122226700182]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-1.06724058411433, 0.1890123011325478, 0.6999999999999998]
          orientation: [0, 0, 0.9990393888526248, 0.04382122226700182]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-1.06724058411433, 0.1890123011325478, 1]
          orientation: [0, 0, 0.9990393888526248, 0.04382122226700182]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-1.06724058411433, 0.1890123011325478, 1.3]
          orientation: [0, 0, 0.9990393888526248, 0.04382122226700182]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-1.06724058411433, 0.1890123011325478, 1.6]
          orientation: [0, 0, 0.9990393888526248, 0.04382122226700182]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-1.023461457001929, 0.6870920016115739, 0.82]
          orientation: [0, 0, 0.9990393888526248, 0.04382122226700182]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-1.11101971122673, -0.3090673993464783, 0.82]
          orientation: [0, 0, 0.9990393888526248, 0.04382122226700182]
robot_model_name: ur5_robotiq85
name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world