fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
          position: [-0.679782392162424, 0.9018858146806266, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6976819915384781, 0.5740998720148975, 1.44]
          orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
    - primitive_poses:
        - orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
          position: [-0.5409040522230578, 0.6337437258574163, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [-0.3215732381353151, 1.038161202156291, 0.6900000000000001]
          orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
          position: [0.01458031287248028, 0.8450695566996382, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.6087004894779108, 0.9289278757835834, 0.9400000000000001]
          orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
    - primitive_poses:
        - position: [-0.6270234860493348, 0.6009808579018626, 0.9400000000000001]
          orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
          position: [-0.08533205368734473, 1.128035675174144, 1.19]
      id: Can7
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.05375609303422091, 0.8190719793375442, 1.19]
          orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.8563621373172478, 0.8347086559709788, 1.44]
          orientation: [0, 0, 0.8232779623069326, 0.5676384384269144]
    - id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
          position: [-0.04892013443415968, 1.355872255404427, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
          position: [-0.9835685682645579, 1.000299048963919, 0.82]
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
          position: [0.1644237894301451, 0.7950831951061882, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [-0.7702246444002531, 0.43950998866568, 0.82]
          orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
          position: [-0.4095723894172063, 0.8976911220350536, 0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4095723894172063, 0.8976911220350536, 0.85]
          orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [-0.4095723894172063, 0.8976911220350536, 0.6]
          orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.4095723894172063, 0.8976911220350536, 1.1]
          orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
    - primitive_poses:
        - position: [-0.4095723894172063, 0.8976911220350536, 1.35]
          orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
          position: [-0.4095723894172063, 0.8976911220350536, 1.6]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.8232779623069321, 0.5676384384269145]
          position: [-0.4095723894172063, 0.8976911220350536, 0.9]
name: ""