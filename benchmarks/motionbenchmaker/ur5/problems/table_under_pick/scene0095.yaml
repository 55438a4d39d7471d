fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8694213434726611, 0.03957217442271968, 1.205391767867091]
          orientation: [0, 0, 0.02955497626102733, 0.9995631562728842]
    - primitive_poses:
        - orientation: [0, 0, -0.4212079690976733, 0.9069640824027232]
          position: [0.71414011455603, 0.5089689096171345, 1.255391767867091]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [1.421320408798554, 0.02753890735237907, 1.255391767867091]
          orientation: [0, 0, 0.696638820134114, 0.7174220196524148]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.1561483171606418, 0.9877336194783995]
          position: [1.090271846194707, -0.218371560127709, 1.305391767867091]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3360114614524258, 0.9418578968042924]
          position: [0.6261202754831374, 0.2371813799887895, 1.305391767867091]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.4298293595459785, 0.9029101404194629]
          position: [0.7765227954750621, -0.2045824773088031, 1.305391767867091]
    - id: Object5
      primitive_poses:
        - position: [1.059404229817063, 0.1918524052752776, 1.305391767867091]
          orientation: [0, 0, -0.3147269419715875, 0.9491822543627821]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitive_poses:
        - position: [1.495446210296372, 0.9266979640448263, 0.7553917678670913]
          orientation: [0, 0, 0.02955497626102732, 0.9995631562728842]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.597018504215594, 0.8735222464057495, 0.7553917678670913]
          orientation: [0, 0, 0.02955497626102732, 0.9995631562728842]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.02955497626102732, 0.9995631562728842]
          position: [1.595889232503517, -0.7703321474410882, 0.7553917678670913]
    - primitive_poses:
        - orientation: [0, 0, 0.02955497626102732, 0.9995631562728842]
          position: [0.6974615264227391, -0.823507865080165, 0.7553917678670913]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [1.096453868359555, 0.05159504948233049, 1.105391767867091]
          orientation: [0, 0, 0.02955497626102732, 0.9995631562728842]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]