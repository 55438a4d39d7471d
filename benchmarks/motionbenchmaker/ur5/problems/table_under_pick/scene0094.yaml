world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.9949250008789049, 0.1006192954959989]
          position: [-0.800471269787667, 0.2362904587597628, 1.193787284570641]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [-0, -0, -0.985305074899359, 0.1708037159360675]
          position: [-0.8110750906795274, -0.1662017878360674, 1.243787284570641]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - position: [-1.302900441728038, 0.4173090058496625, 1.243787284570641]
          orientation: [0, 0, 0.8590745138985663, 0.5118505441727527]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [-0.9451287917188625, 0.4867429972719013, 1.293787284570641]
          orientation: [-0, -0, -0.928897371519333, 0.3703372425026607]
    - primitive_poses:
        - position: [-0.7264447800085949, -0.08662090693210978, 1.293787284570641]
          orientation: [-0, -0, -0.9840446456189841, 0.1779217115155098]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.4787534764399676, 0.4586328935300522, 1.293787284570641]
          orientation: [-0, -0, -0.9798635402180702, 0.1996683313680726]
    - primitive_poses:
        - position: [-0.9786868566527624, 0.05798442335613863, 1.293787284570641]
          orientation: [0, 0, 0.8147642789642017, 0.5797923505221031]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.9949250008789049, 0.1006192954959988]
          position: [-1.634694555642226, -0.4653691770192281, 0.7437872845706414]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9949250008789049, 0.1006192954959988]
          position: [-0.7529181923692259, -0.6455647518068526, 0.7437872845706414]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.9949250008789049, 0.1006192954959988]
          position: [-1.294325136598935, 1.200208398051994, 0.7437872845706414]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.4125487733259351, 1.02001282326437, 0.7437872845706414]
          orientation: [0, 0, 0.9949250008789049, 0.1006192954959988]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - position: [-1.02362166448408, 0.2773218231225708, 1.093787284570641]
          orientation: [0, 0, 0.9949250008789049, 0.1006192954959988]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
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