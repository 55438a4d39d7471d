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
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
          position: [0.7159206099512953, 0.8548577327089498, 0.4400000000000001]
    - primitive_poses:
        - position: [0.5698596313571358, 0.5601071109763056, 1.44]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - primitive_poses:
        - position: [0.4042855100118544, 0.7615386531716555, 0.4400000000000001]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
          position: [1.110364151146602, 0.3749918565296831, 0.6900000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
          position: [0.8400457041361291, 0.231408417742209, 0.6900000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
          position: [0.6253362757831609, 0.9650593873031219, 0.9400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4613201285379297, 0.6921523802753431, 0.9400000000000001]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9378454389582866, 0.5848719390649263, 1.19]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.709067855209799, 0.3907513747713578, 1.19]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5929501361122232, 1.004459204174666, 1.44]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.336789130030191, 0.4144934576668815, 0.82]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7017921258241516, 1.187008056007492, 0.82]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8732803710258243, 0.03349525514325782, 0.82]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2382833668197849, 0.8060098534838688, 0.82]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7875362484249878, 0.6102516555753751, 0.35]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7875362484249878, 0.6102516555753751, 0.85]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7875362484249878, 0.6102516555753751, 0.6]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7875362484249878, 0.6102516555753751, 1.1]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7875362484249878, 0.6102516555753751, 1.35]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7875362484249878, 0.6102516555753751, 1.6]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.7875362484249878, 0.6102516555753751, 0.9]
          orientation: [0, 0, 0.3372576178972012, 0.9414123959085654]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""