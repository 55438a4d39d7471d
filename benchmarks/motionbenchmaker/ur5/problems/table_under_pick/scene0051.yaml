world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.05424773982543142, 0.8657239506812138, 1.317595512517216]
          orientation: [0, 0, 0.7153588102950322, 0.6987573058890162]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.4035182605824334, 0.7647129084251131, 1.367595512517216]
          orientation: [0, 0, 0.7763134750854578, 0.6303470380677143]
    - primitive_poses:
        - position: [-0.04048072181396889, 1.242466997963341, 1.367595512517216]
          orientation: [0, 0, 0.3252092053524465, 0.9456420954854063]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.8509019301634728, 0.5253245713309792]
          position: [0.2018967150319543, 1.011098835495828, 1.417595512517216]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [-0.1530019653989368, 0.6131126351347508, 1.417595512517216]
          orientation: [0, 0, 0.8525012812573535, 0.5227251337505889]
    - id: Object4
      primitive_poses:
        - position: [0.3325532226266753, 0.6889998678818832, 1.417595512517216]
          orientation: [0, 0, 0.1956526346962308, 0.9806732618647371]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.9806275527827562, 0.1958816038409499]
          position: [-0.1836243609353363, 0.9460983032972587, 1.417595512517216]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.7153588102950322, 0.6987573058890162]
          position: [-0.798488819988205, 1.465262533921321, 0.8675955125172161]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.777360010548102, 0.5655105828750098, 0.8675955125172161]
          orientation: [0, 0, 0.7153588102950322, 0.6987573058890162]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.7153588102950322, 0.6987573058890162]
          position: [0.9010426430992722, 1.505172507308183, 0.8675955125172161]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.9221714525393752, 0.605420556261871, 0.8675955125172161]
          orientation: [0, 0, 0.7153588102950322, 0.6987573058890162]
    - primitive_poses:
        - orientation: [0, 0, 0.7153588102950322, 0.6987573058890162]
          position: [0.06184131627558508, 1.035341545091596, 1.217595512517216]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: ur5_robotiq85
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]