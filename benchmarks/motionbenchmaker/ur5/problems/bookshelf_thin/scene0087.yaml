fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
          position: [1.098351710453198, 0.4465759881472724, 0.4400000000000001]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8189002227336931, 0.2979528972435553, 1.44]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
          position: [0.8229942276689203, 0.2732638994997548, 0.4400000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [1.208043364665603, -0.2149222382132082, 0.6900000000000001]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9302856472396847, -0.3737596526505998, 0.6900000000000001]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
          position: [1.098500829954963, 0.4456767193137267, 0.9400000000000001]
    - id: Can6
      primitive_poses:
        - position: [0.8405317100085448, 0.1675036796745908, 0.9400000000000001]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitive_poses:
        - position: [1.193266084295846, -0.1258074844499219, 1.19]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
          position: [0.8813084285320487, -0.07840132717184552, 1.19]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.135452576009212, 0.222838303289144, 1.44]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330415]
      id: Can9
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
          position: [1.434560707794077, -0.3583658761872173, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
      primitive_poses:
        - position: [1.270971533432208, 0.6281626748601421, 0.82]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
    - primitive_poses:
        - orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
          position: [0.8426435771656615, -0.4565193808043389, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
    - primitive_poses:
        - position: [0.6790544028037921, 0.5300091702430203, 0.82]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
          position: [1.056807555298935, 0.0858216470279016, 0.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.056807555298935, 0.0858216470279016, 0.85]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
      primitive_poses:
        - position: [1.056807555298935, 0.0858216470279016, 0.6]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.056807555298935, 0.0858216470279016, 1.1]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.056807555298935, 0.0858216470279016, 1.35]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.056807555298935, 0.0858216470279016, 1.6]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [1.056807555298935, 0.0858216470279016, 0.9]
          orientation: [0, 0, 0.08207145957225587, 0.9966264473330414]
name: ""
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