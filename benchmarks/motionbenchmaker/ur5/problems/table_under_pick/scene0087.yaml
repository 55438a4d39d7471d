fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9854931409536093, 0.1697152589880759]
          position: [-0.8351559701090991, 0.3570773691710849, 1.32551745920276]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.675764479965541, 0.7371176077241016]
          position: [-0.7735363229758414, -0.08088098297073298, 1.37551745920276]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitive_poses:
        - orientation: [-0, -0, -0.9567026244242187, 0.2910671544846865]
          position: [-1.339417465148587, 0.5426810503992198, 1.37551745920276]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.8664483987438265, 0.4992666344892869]
          position: [-1.009085087869444, 0.634092937542422, 1.42551745920276]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [-0.7376211199711125, 0.1719259494029837, 1.42551745920276]
          orientation: [0, 0, 0.5773097738124922, 0.816525213977235]
      id: Object3
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [-0, -0, -0.876789202355911, 0.4808749261836031]
          position: [-0.5347647368706249, 0.4944020758380269, 1.42551745920276]
      id: Object4
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [-0, -0, -0.8765769661853411, 0.4812616984067021]
          position: [-1.116307788440822, 0.2840794113591244, 1.42551745920276]
      id: Object5
    - primitive_poses:
        - position: [-1.698910230457175, -0.243176384327209, 0.8755174592027598]
          orientation: [0, 0, 0.9854931409536093, 0.1697152589880759]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.850756114897276, -0.5442321868934547, 0.8755174592027598]
          orientation: [0, 0, 0.9854931409536093, 0.1697152589880759]
    - primitive_poses:
        - orientation: [0, 0, 0.9854931409536093, 0.1697152589880759]
          position: [-1.130249270054267, 1.358892500619266, 0.8755174592027598]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.9854931409536093, 0.1697152589880759]
          position: [-0.2820951544943677, 1.057836698053021, 0.8755174592027598]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.9905026924757712, 0.4073301568629059, 1.22551745920276]
          orientation: [0, 0, 0.9854931409536093, 0.1697152589880759]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box