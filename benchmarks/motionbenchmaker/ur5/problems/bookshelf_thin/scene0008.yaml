world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [1.115860815781017, 0.2758030176910998, 0.4400000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [0.8188886107720542, 0.2295671816124494, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [0.759067037598672, 0.5035694279912954, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [1.193082820736834, -0.07789886116867102, 0.6900000000000001]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [0.8905254258956297, -0.09855271270052104, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.114275287640337, 0.283065251851741, 0.9400000000000001]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [0.7601635678548052, 0.498546963059923, 0.9400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [1.200587247372529, -0.1122715740026526, 1.19]
      id: Can7
    - primitive_poses:
        - position: [0.9277276837241558, -0.2689511438122725, 1.19]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [1.067547315960937, 0.49709454813544, 1.44]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
    - primitive_poses:
        - position: [1.445671524342969, -0.2971938469895116, 0.82]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
    - primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [1.232370809475378, 0.6797927471032502, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.8594795678873118, -0.4251742759100661, 0.82]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
    - primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [0.646178853019721, 0.5518123181826957, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
    - id: shelf_bottom
      primitive_poses:
        - position: [1.045925188681345, 0.127309235596592, 0.35]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
          position: [1.045925188681345, 0.127309235596592, 0.85]
      id: shelf_middle
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.045925188681345, 0.127309235596592, 0.6]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.045925188681345, 0.127309235596592, 1.1]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.045925188681345, 0.127309235596592, 1.35]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [1.045925188681345, 0.127309235596592, 1.6]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [1.045925188681345, 0.127309235596592, 0.9]
          orientation: [0, 0, 0.1072693010773312, 0.9942300020852222]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85