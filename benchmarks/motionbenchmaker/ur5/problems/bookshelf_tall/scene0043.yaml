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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
          position: [0.9857745921534052, 0.3282410841665884, 1.38]
    - primitive_poses:
        - orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
          position: [0.7919591204031469, 0.2768088774627363, 1.38]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
          position: [0.6881431907385723, -0.2500001903990611, 1.38]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.030308787107017, 0.09301182276558452, 0.7799999999999999]
          orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
          position: [0.8928124558531856, -0.2558976333982224, 0.7799999999999999]
    - primitive_poses:
        - position: [0.5950523362912959, 0.241704957917428, 0.7799999999999999]
          orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
          position: [1.055566551544819, -0.0403994868928343, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.779132683987886, 0.3445580119763726, 1.08]
          orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
      id: Can8
    - primitive_poses:
        - orientation: [0, 0, 0.09341758203027595, 0.9956270161901076]
          position: [0.5705075878193824, 0.3713501229492797, 1.08]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.13305321065572, 0.08789858852842623, 0.6999999999999998]
          orientation: [0, 0, 0.09341758203027593, 0.9956270161901076]
    - primitive_poses:
        - position: [1.13305321065572, 0.08789858852842623, 1]
          orientation: [0, 0, 0.09341758203027593, 0.9956270161901076]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.09341758203027593, 0.9956270161901076]
          position: [1.13305321065572, 0.08789858852842623, 1.3]
    - primitive_poses:
        - position: [1.13305321065572, 0.08789858852842623, 1.6]
          orientation: [0, 0, 0.09341758203027593, 0.9956270161901076]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.09341758203027593, 0.9956270161901076]
          position: [1.226062279112218, -0.4033745668391905, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.09341758203027593, 0.9956270161901076]
          position: [1.040044142199222, 0.579171743896043, 0.82]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
robot_model_name: ur5_robotiq85