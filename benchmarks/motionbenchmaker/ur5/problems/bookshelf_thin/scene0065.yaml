robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
          position: [-0.8641248025627416, 0.7545132734207471, 0.4400000000000001]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
          position: [-0.8312735021892727, 0.412248412255829, 1.44]
    - primitive_poses:
        - position: [-0.6701426665881975, 0.5239521870122816, 0.4400000000000001]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - position: [-0.5728560574386207, 0.9564350109799752, 0.6900000000000001]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [-0.1846537977986725, 0.8605168119255049, 0.6900000000000001]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.8933042792410636, 0.7342846332710978, 0.9400000000000001]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
          position: [-0.7142629505218908, 0.4933658486473416, 0.9400000000000001]
    - primitive_poses:
        - position: [-0.4094931025502657, 1.06968619998005, 1.19]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2138765535675799, 0.8402581685938552, 1.19]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
          position: [-0.808395890970568, 0.7931472801562828, 1.44]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.409928966206991, 1.312743364017036, 0.82]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.231758987089949, 0.7430106049312373, 0.82]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
          position: [-0.06808931075551183, 0.8196453514872608, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.88991933163847, 0.2499125924014622, 0.82]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6499241489227305, 0.7813279782092489, 0.35]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6499241489227305, 0.7813279782092489, 0.85]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - primitive_poses:
        - position: [-0.6499241489227305, 0.7813279782092489, 0.6]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
          position: [-0.6499241489227305, 0.7813279782092489, 1.1]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6499241489227305, 0.7813279782092489, 1.35]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
    - primitive_poses:
        - position: [-0.6499241489227305, 0.7813279782092489, 1.6]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.6499241489227305, 0.7813279782092489, 0.9]
          orientation: [0, 0, 0.8859268477379492, 0.4638249890390779]