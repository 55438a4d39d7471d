world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.5275762631547289, 0.8860961056940508, 1.38]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.4222905700079682, 0.7081146300237018, 1.38]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
          position: [-0.5605023498043801, 0.2838074683483476, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [-0.5631501273280428, 0.8501090525619411, 0.7799999999999999]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
          position: [-0.7811993824833244, 0.3450371065585337, 0.7799999999999999]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.3460759547694001, 0.5007244170794685, 0.7799999999999999]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.4972194746390952, 0.9168054870508235, 1.08]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
          position: [-0.269566814312556, 0.8626122658152359, 1.08]
    - primitive_poses:
        - position: [-0.389419940301436, 0.456876992950917, 1.08]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.7636909112081151, 0.7894840246749871, 0.6999999999999998]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
    - primitive_poses:
        - position: [-0.7636909112081151, 0.7894840246749871, 1]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [-0.7636909112081151, 0.7894840246749871, 1.3]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
          position: [-0.7636909112081151, 0.7894840246749871, 1.6]
    - primitive_poses:
        - position: [-0.4121847785167797, 1.145072886537084, 0.82]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-1.11519704389945, 0.4338951628128901, 0.82]
          orientation: [0, 0, 0.9249804656651388, 0.3800146551620122]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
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