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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.3222784284130466, 0.7463576401152854, 1.270172144729327]
          orientation: [0, 0, 0.5945113825920442, 0.8040871942572501]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [-0.05239242801638477, 0.713764378677214, 1.320172144729327]
          orientation: [0, 0, 0.9835833870228949, 0.1804542068575024]
    - primitive_poses:
        - position: [0.5158121611615507, 1.197828938649337, 1.320172144729327]
          orientation: [0, 0, 0.8416955561597179, 0.5399523967360307]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitive_poses:
        - position: [0.4857676875181962, 0.8778091883204667, 1.370172144729327]
          orientation: [0, 0, 0.5314934954599043, 0.8470623733136853]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.6884454934795081, 0.7252880824250162]
          position: [0.06179058525610201, 0.5471395421454041, 1.370172144729327]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - position: [0.4678484489925495, 0.4349033091664459, 1.370172144729327]
          orientation: [0, 0, 0.8441728635341657, 0.5360710554325124]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.72741272535581, 0.6862002091157023]
          position: [0.2261312118756919, 0.9620612711462808, 1.370172144729327]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitive_poses:
        - position: [-0.3293594794358223, 1.633160396303078, 0.8201721447293273]
          orientation: [0, 0, 0.5945113825920441, 0.8040871942572499]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.5931606681791159, 0.7726902150546945, 0.8201721447293273]
          orientation: [0, 0, 0.5945113825920441, 0.8040871942572499]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.5945113825920441, 0.8040871942572499]
          position: [1.295973085144457, 1.13486926201019, 0.8201721447293273]
    - primitive_poses:
        - position: [1.032171896401163, 0.2743990807618064, 0.8201721447293273]
          orientation: [0, 0, 0.5945113825920441, 0.8040871942572499]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitive_poses:
        - position: [0.3514062084826705, 0.9537797385324419, 1.170172144729327]
          orientation: [0, 0, 0.5945113825920441, 0.8040871942572499]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]