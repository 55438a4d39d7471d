world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
          position: [1.10952796094133, 0.4112648578378945, 0.4400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
          position: [0.8095440247960386, 0.3655186664727246, 1.44]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8095781363182419, 0.2684888172150998, 0.4400000000000001]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.109714326953587, -0.1188512116898289, 0.6900000000000001]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
          position: [0.8097355565712367, -0.1792913588535076, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.109511997549219, 0.456672550900734, 0.9400000000000001]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8095696837625458, 0.2925320188098704, 0.9400000000000001]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - primitive_poses:
        - position: [1.10974304196778, -0.20053075334018, 1.19]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8098148016141486, -0.4047030107379959, 1.19]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
          position: [1.109628611325744, 0.1249659477749269, 1.44]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.309840878342645, -0.4787900885322051, 0.82]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.309489321369648, 0.5212098496716403, 0.82]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - primitive_poses:
        - position: [0.7098409154203377, -0.4790010227160036, 0.82]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
          position: [0.7094893584473401, 0.5209989154878418, 0.82]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.009665118394993, 0.02110441347781835, 0.35]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.009665118394993, 0.02110441347781835, 0.85]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.009665118394993, 0.02110441347781835, 0.6]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.009665118394993, 0.02110441347781835, 1.1]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - primitive_poses:
        - position: [1.009665118394993, 0.02110441347781835, 1.35]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.009665118394993, 0.02110441347781835, 1.6]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
    - primitive_poses:
        - position: [1.009665118394993, 0.02110441347781835, 0.9]
          orientation: [0, 0, 0.0001757784892143451, 0.9999999845509613]
      id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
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
name: ""
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world