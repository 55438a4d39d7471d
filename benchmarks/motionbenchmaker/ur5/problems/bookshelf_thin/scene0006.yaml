name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
          position: [-1.210697597123329, 0.07415980607123081, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - position: [-0.8370867901569493, 0.2470458568334089, 1.44]
          orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8450151194793082, 0.2231951969671117, 0.4400000000000001]
          orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
    - id: Can3
      primitive_poses:
        - position: [-1.032185087648646, 0.6111759884531518, 0.6900000000000001]
          orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.7478242884210302, 0.5155727407652106, 0.6900000000000001]
          orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
    - primitive_poses:
        - orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
          position: [-1.149209401228495, 0.2591337124835349, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
          position: [-0.9094325189645762, 0.02940941661844722, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [-1.049351078154021, 0.5595358276872332, 1.19]
          orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
    - primitive_poses:
        - position: [-0.7846357892716169, 0.404833321367073, 1.19]
          orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-1.191616651658906, 0.1315606936599819, 1.44]
          orientation: [0, 0, 0.9871535499761089, 0.1597744309004607]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
          position: [-1.125754911570858, 0.9637188338201387, 0.82]
      id: leg_bl
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
          position: [-1.441198704888463, 0.01477457135927066, 0.82]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.5563883540943373, 0.7744525578295761, 0.82]
          orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
          position: [-0.8718321474119415, -0.174491704631292, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.9987935294913999, 0.3946135645944234, 0.35]
          orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
      id: shelf_bottom
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.9987935294913999, 0.3946135645944234, 0.85]
          orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
          position: [-0.9987935294913999, 0.3946135645944234, 0.6]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - position: [-0.9987935294913999, 0.3946135645944234, 1.1]
          orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.9987935294913999, 0.3946135645944234, 1.35]
          orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.9987935294913999, 0.3946135645944234, 1.6]
          orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.9987935294913999, 0.3946135645944234, 0.9]
          orientation: [0, 0, 0.9871535499761088, 0.1597744309004606]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: ur5_robotiq85