robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
          position: [0.6355474723254358, 0.8799873487232375, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2769542577849285, 0.7950789600350898, 1.44]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
    - id: Can2
      primitive_poses:
        - position: [0.1857680377293618, 0.8748403023801297, 0.4400000000000001]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - position: [0.9792058567003348, 0.579386512005078, 0.6900000000000001]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6502302292737143, 0.4685713744267445, 0.6900000000000001]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.461702233924729, 1.032051219412078, 0.9400000000000001]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3306082187186966, 0.7481473957746365, 0.9400000000000001]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7646030379165571, 0.7671013760140557, 1.19]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5485709584666419, 0.5574935810545538, 1.19]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
    - primitive_poses:
        - position: [0.5904658020755019, 0.9194206592837586, 1.44]
          orientation: [0, 0, 0.4132915183562098, 0.9105987705102719]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.186884070688047, 0.6634438872739005, 0.82]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4341985737330707, 1.321824128983538, 0.82]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7918559256622639, 0.211832589100915, 0.82]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.03917042870728779, 0.8702128308105526, 0.82]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6130272496976672, 0.7668283590422266, 0.35]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6130272496976672, 0.7668283590422266, 0.85]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6130272496976672, 0.7668283590422266, 0.6]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6130272496976672, 0.7668283590422266, 1.1]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6130272496976672, 0.7668283590422266, 1.35]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6130272496976672, 0.7668283590422266, 1.6]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6130272496976672, 0.7668283590422266, 0.9]
          orientation: [0, 0, 0.4132915183562096, 0.9105987705102719]