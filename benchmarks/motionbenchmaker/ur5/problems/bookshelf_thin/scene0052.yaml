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
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.1063361174861158, 1.186734956040822, 0.4400000000000001]
          orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.07281129464465221, 0.8796075414846545, 1.44]
          orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
          position: [-0.04607986592474031, 0.8760424307654767, 0.4400000000000001]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2892661197148495, 1.133974372566086, 0.6900000000000001]
          orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
          position: [0.5492181172801047, 0.7966488733441468, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
          position: [-0.2619129939192861, 1.207483895262875, 0.9400000000000001]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.03913355427425853, 0.8751160167535897, 0.9400000000000001]
          orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2676299930020419, 1.136859934279735, 1.19]
          orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
          position: [0.4298209095155365, 0.8125726112670767, 1.19]
    - primitive_poses:
        - orientation: [0, 0, 0.6587119072015115, 0.7523952573687236]
          position: [0.07860558685720427, 1.162069695553408, 1.44]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
          position: [0.6691845706845747, 1.285076356561599, 0.82]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3220388592168729, 1.417273603183495, 0.82]
          orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5898662227114373, 0.690342298620731, 0.82]
          orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
          position: [-0.4013572071900103, 0.8225395452426265, 0.82]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1339136817472822, 1.053807950902113, 0.35]
          orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1339136817472822, 1.053807950902113, 0.85]
          orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
          position: [0.1339136817472822, 1.053807950902113, 0.6]
    - primitive_poses:
        - position: [0.1339136817472822, 1.053807950902113, 1.1]
          orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
          position: [0.1339136817472822, 1.053807950902113, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1339136817472822, 1.053807950902113, 1.6]
          orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.1339136817472822, 1.053807950902113, 0.9]
          orientation: [0, 0, 0.6587119072015113, 0.7523952573687236]