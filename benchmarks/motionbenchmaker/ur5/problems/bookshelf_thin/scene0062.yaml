world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
          position: [-0.6708627658498486, 0.8315488879860436, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [-0.6595989808708475, 0.5156959517216581, 1.44]
          orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
          position: [-0.3115042460565804, 0.6450298059714794, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - position: [-0.1082871002816242, 1.040572673347002, 0.6900000000000001]
          orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
          position: [0.06128853132834282, 0.7835401651167095, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.4039890176884676, 0.9307052583523585, 0.9400000000000001]
          orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
    - primitive_poses:
        - position: [-0.3482699331093821, 0.6313695935778081, 0.9400000000000001]
          orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.01788775940632016, 1.074160355112096, 1.19]
          orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
          position: [-0.04170717996862416, 0.7452723288613113, 1.19]
    - primitive_poses:
        - position: [-0.4181859429304958, 0.9254304211416554, 1.44]
          orientation: [0, 0, 0.8210617492570881, 0.5708393853851458]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.04471718545739026, 1.31077973613862, 0.82]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.8926715831609472, 0.9624949439524026, 0.82]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2536880607691211, 0.748346474967618, 0.82]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
    - primitive_poses:
        - position: [-0.6837007078492164, 0.4000616827813999, 0.82]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.319491761195913, 0.8554207094600101, 0.35]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
    - primitive_poses:
        - position: [-0.319491761195913, 0.8554207094600101, 0.85]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.319491761195913, 0.8554207094600101, 0.6]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.319491761195913, 0.8554207094600101, 1.1]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.319491761195913, 0.8554207094600101, 1.35]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
          position: [-0.319491761195913, 0.8554207094600101, 1.6]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.319491761195913, 0.8554207094600101, 0.9]
          orientation: [0, 0, 0.821061749257088, 0.5708393853851458]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""