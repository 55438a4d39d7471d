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
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
          position: [-0.4839876661530048, 0.9653384608226668, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1213249015852505, 0.9951259555502096, 1.38]
          orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
          position: [-0.5308348108253738, 0.4208266117686713, 1.38]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
          position: [-0.713304611655273, 0.7859390164705462, 0.7799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [-0.6868107553695776, 0.5527345407522597, 0.7799999999999999]
          orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
    - primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
          position: [-0.6154171013932204, 0.3546561161837682, 0.7799999999999999]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.6263229370627347, 0.8539866003790978, 1.08]
          orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
          position: [-0.1295397678988853, 0.9886992937574445, 1.08]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137499]
          position: [-0.5461180035327808, 0.4088702503509404, 1.08]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - primitive_poses:
        - position: [-0.598424538309505, 1.002777688332486, 0.6999999999999998]
          orientation: [0, 0, 0.8989348388192105, 0.4380823616137496]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [-0.598424538309505, 1.002777688332486, 1]
          orientation: [0, 0, 0.8989348388192105, 0.4380823616137496]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitive_poses:
        - position: [-0.598424538309505, 1.002777688332486, 1.3]
          orientation: [0, 0, 0.8989348388192105, 0.4380823616137496]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.598424538309505, 1.002777688332486, 1.6]
          orientation: [0, 0, 0.8989348388192105, 0.4380823616137496]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137496]
          position: [-0.2046170411827098, 1.310861532775406, 0.82]
    - primitive_poses:
        - orientation: [0, 0, 0.8989348388192105, 0.4380823616137496]
          position: [-0.9922320354363001, 0.694693843889566, 0.82]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]