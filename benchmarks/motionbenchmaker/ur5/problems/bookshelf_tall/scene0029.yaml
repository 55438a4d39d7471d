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
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.5868314786387511, 0.7221742564562108, 1.38]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.708384744617538, 0.2878651100834773, 1.38]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
    - primitive_poses:
        - position: [-0.2394152857426865, 0.5103053446882844, 1.38]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
          position: [-0.5248314547852244, 0.7911275339045739, 0.7799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [-0.4339876011024925, 0.5930356760260103, 0.7799999999999999]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.104952919332288, 0.659847559048776, 0.7799999999999999]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6474059264647272, 0.6548064322583761, 1.08]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5496956439779094, 0.4643510677386877, 1.08]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.07780943848019628, 0.6900351597911611, 1.08]
          orientation: [0, 0, 0.9337035616103679, 0.3580470067408943]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.6529674073662861, 0.7981831245953673, 0.6999999999999998]
          orientation: [0, 0, 0.9337035616103678, 0.3580470067408943]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.6529674073662861, 0.7981831245953673, 1]
          orientation: [0, 0, 0.9337035616103678, 0.3580470067408943]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.6529674073662861, 0.7981831245953673, 1.3]
          orientation: [0, 0, 0.9337035616103678, 0.3580470067408943]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.6529674073662861, 0.7981831245953673, 1.6]
          orientation: [0, 0, 0.9337035616103678, 0.3580470067408943]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3186576419483817, 1.169985465559253, 0.82]
          orientation: [0, 0, 0.9337035616103678, 0.3580470067408943]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.9872771727841906, 0.4263807836314812, 0.82]
          orientation: [0, 0, 0.9337035616103678, 0.3580470067408943]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: ur5_robotiq85