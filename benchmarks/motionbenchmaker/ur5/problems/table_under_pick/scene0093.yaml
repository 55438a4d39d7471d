fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.7696665077693938, 0.2969648469085482, 1.284417818815911]
          orientation: [0, 0, 0.983960555437003, 0.1783861691502585]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [-0.7778228070336148, -0.1509270973384333, 1.33441781881591]
          orientation: [-0, -0, -0.9543242872834607, 0.2987727475873841]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [-1.292776190296785, 0.428150467219047, 1.33441781881591]
          orientation: [0, 0, -0.8509396202491052, 0.5252635173799041]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.8344614133726646, 0.5510663749423431]
          position: [-0.9931137391257203, 0.4521985036718016, 1.384417818815911]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [-0, -0, -0.9991868175177866, 0.04032001610462771]
          position: [-0.6434612184006867, -0.085351396439035, 1.384417818815911]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.5689405772047369, 0.3714555300351177, 1.384417818815911]
          orientation: [0, 0, 0.9734992915141705, 0.2286900291254697]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.9417451604164592, 0.2026542386888268, 1.384417818815911]
          orientation: [0, 0, 0.6645652360896277, 0.7472302503118683]
    - primitive_poses:
        - position: [-1.660593189514256, -0.327393384716536, 0.8344178188159105]
          orientation: [0, 0, 0.983960555437003, 0.1783861691502585]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.8178721151336446, -0.6433383020593977, 0.8344178188159105]
          orientation: [0, 0, 0.983960555437003, 0.1783861691502585]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-1.063808345644407, 1.264413089113508, 0.8344178188159105]
          orientation: [0, 0, 0.983960555437003, 0.1783861691502585]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.983960555437003, 0.1783861691502585]
          position: [-0.2210872712637948, 0.9484681717706466, 0.8344178188159105]
    - primitive_poses:
        - position: [-0.9408402303890255, 0.3105373935270552, 1.18441781881591]
          orientation: [0, 0, 0.983960555437003, 0.1783861691502585]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: ur5_robotiq85