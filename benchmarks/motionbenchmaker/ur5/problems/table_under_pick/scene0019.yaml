world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3163151995287558, 0.9486541490696615]
          position: [0.7924861557555937, 0.5969587835932789, 1.182723177403406]
    - primitive_poses:
        - orientation: [0, 0, -0.162996733493868, 0.9866266086368891]
          position: [0.3109947029573477, 0.8724462176746609, 1.232723177403406]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.3813330302005796, 0.9244377318554474]
          position: [1.026449628143738, 0.8986320009508506, 1.232723177403406]
    - primitive_poses:
        - position: [1.038842378838274, 0.5176918320606531, 1.282723177403406]
          orientation: [0, 0, -0.006605594741062208, 0.9999781828210639]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [0.5760596223309207, 0.6384341348106796, 1.282723177403406]
          orientation: [0, 0, 0.6917396175594077, 0.722147008232233]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.5508322996393412, 0.8346159462136074]
          position: [0.676336219949097, 0.3418972918220888, 1.282723177403406]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.8447289887841621, 0.8059444905448749, 1.282723177403406]
          orientation: [0, 0, 0.8941852006119908, 0.4476972492728695]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.7650656594867769, 1.659793394137002, 0.732723177403406]
          orientation: [0, 0, 0.3163151995287557, 0.9486541490696615]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.3163151995287557, 0.9486541490696615]
          position: [0.04516520930202655, 1.119660686532848, 0.732723177403406]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.785316329405733, 0.2999814326769183, 0.732723177403406]
          orientation: [0, 0, 0.3163151995287557, 0.9486541490696615]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.065415879220983, -0.2401512749272353, 0.732723177403406]
          orientation: [0, 0, 0.3163151995287557, 0.9486541490696615]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.91524076935388, 0.7098210596048833, 1.082723177403406]
          orientation: [0, 0, 0.3163151995287557, 0.9486541490696615]
name: ""
robot_model_name: ur5_robotiq85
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]