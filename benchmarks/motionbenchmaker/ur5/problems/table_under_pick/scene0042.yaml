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
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8186442268649357, 0.574300992355674]
          position: [-0.2342633492800441, 0.8429456914427969, 1.273133024031361]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [-0, -0, -0.9998788422697693, 0.01556601366007891]
          position: [-0.5768852331642141, 0.5880062370780766, 1.323133024031361]
      id: Cube
    - id: Object1
      primitive_poses:
        - position: [-0.4545144744302629, 1.286051137293492, 1.323133024031361]
          orientation: [0, 0, 0.8894718465893232, 0.4569899715803177]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [-0.2193699754300319, 1.175284273055227, 1.373133024031361]
          orientation: [0, 0, 0.908909694797765, 0.4169930055799905]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.7968378879614405, 0.6041931647322327]
          position: [-0.3936794284193549, 0.4853227713175787, 1.373133024031361]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.9729961352611306, 0.2308214044816982]
          position: [0.01792359720107883, 0.6480778464205301, 1.373133024031361]
    - primitive_poses:
        - position: [-0.4751395930407981, 0.8837144035247652, 1.373133024031361]
          orientation: [-0, -0, -0.999925159095163, 0.0122342228405863]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [-1.30491897892754, 1.160965743472859, 0.8231330240313605]
          orientation: [0, 0, 0.8186442268649357, 0.574300992355674]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.9985979126048214, 0.3146989980982622, 0.8231330240313605]
          orientation: [0, 0, 0.8186442268649357, 0.574300992355674]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [0.2935848734466983, 1.739572202082439, 0.8231330240313605]
          orientation: [0, 0, 0.8186442268649357, 0.574300992355674]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.5999059397694171, 0.8933054567078418, 0.8231330240313605]
          orientation: [0, 0, 0.8186442268649357, 0.574300992355674]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.8186442268649357, 0.574300992355674]
          position: [-0.3525065195790614, 1.02713560009035, 1.17313302403136]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""