robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.9779953291491873, 0.7241590240142018, 0.4400000000000001]
          orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
          position: [-0.6879232686556384, 0.5756135394662221, 1.44]
    - primitive_poses:
        - orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
          position: [-0.6946395814896215, 0.5700001194000277, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.564018116809139, 1.070156604552549, 0.6900000000000001]
          orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.2800397603953269, 0.9165180694567203, 0.6900000000000001]
          orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.9573174089795004, 0.7414414012465987, 0.9400000000000001]
          orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
          position: [-0.6729012162598386, 0.5881688048980729, 0.9400000000000001]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6345771557556349, 1.011184139322881, 1.19]
          orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
    - primitive_poses:
        - position: [-0.3599704655239743, 0.8497128691682583, 1.19]
          orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.038072533481937, 0.6739471603535402, 1.44]
          orientation: [0, 0, 0.9058961598360772, 0.4234998790959081]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
          position: [-0.5128797042199551, 1.373553863529057, 0.82]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.280173532548007, 0.7322581587175545, 0.82]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
    - primitive_poses:
        - position: [-0.1281022813330535, 0.9131775665322257, 0.82]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.8953961096611055, 0.271881861720723, 0.82]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
          position: [-0.7041379069405304, 0.82271786262489, 0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7041379069405304, 0.82271786262489, 0.85]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.7041379069405304, 0.82271786262489, 0.6]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
    - primitive_poses:
        - position: [-0.7041379069405304, 0.82271786262489, 1.1]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [-0.7041379069405304, 0.82271786262489, 1.35]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
          position: [-0.7041379069405304, 0.82271786262489, 1.6]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.7041379069405304, 0.82271786262489, 0.9]
          orientation: [0, 0, 0.9058961598360771, 0.4234998790959081]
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: ur5_robotiq85