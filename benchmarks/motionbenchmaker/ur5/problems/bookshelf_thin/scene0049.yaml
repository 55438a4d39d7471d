fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.5293882541751791, 1.064788781541827, 0.4400000000000001]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.4673398696440873, 0.6717862552019188, 1.44]
    - primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.3957510008892662, 0.7572014127244969, 0.4400000000000001]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.9765906569412272, 0.5312161138753194, 0.6900000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.7379212840357851, 0.3489462029012961, 0.6900000000000001]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.5904423864005434, 0.9919429828563632, 0.9400000000000001]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.4743233684886713, 0.6634540009807804, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [1.102513250651991, 0.3809735082225775, 1.19]
      id: Can7
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - position: [0.8102231694522561, 0.2626803205170132, 1.19]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.6293819712891519, 0.9454828161436393, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [1.288725912529588, 0.4701531364088409, 0.82]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.6463752198848934, 1.236563984230609, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.8288794038365269, 0.0847427208220243, 0.82]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
          position: [0.1865287111918325, 0.8511535686437923, 0.82]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7376273118607101, 0.6606533525263166, 0.35]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7376273118607101, 0.6606533525263166, 0.85]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7376273118607101, 0.6606533525263166, 0.6]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7376273118607101, 0.6606533525263166, 1.1]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7376273118607101, 0.6606533525263166, 1.35]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7376273118607101, 0.6606533525263166, 1.6]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.7376273118607101, 0.6606533525263166, 0.9]
          orientation: [0, 0, 0.3417522144611735, 0.9397900956654545]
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