robot_model_name: ur5_robotiq85
name: ""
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
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.4644789403104807, 0.9757562199641276, 0.4400000000000001]
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.3634813852207858, 0.6932461205903805, 1.44]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.62102457933216, 0.6045778697657341, 0.4400000000000001]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
      id: Can2
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [0.06728390773554496, 1.158834176081202, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [0.1291233039655379, 0.8628425111643097, 0.6900000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.5028606592023001, 0.9625419710319304, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.3188604457053583, 0.7086084394069838, 0.9400000000000001]
      id: Can6
    - primitive_poses:
        - position: [0.1253826538730495, 1.17883670114459, 1.19]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [0.2017706628614734, 0.8878539049328722, 1.19]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [-0.3873825951287997, 1.002299332842027, 1.44]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1122636051723711, 1.385841369581073, 0.82]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
    - primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.8332673816830896, 1.060309262261167, 0.82]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3075828695643149, 0.8185227774677969, 0.82]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.6379481172911456, 0.4929906701478906, 0.82]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.2628422560593873, 0.9394160198644819, 0.35]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.2628422560593873, 0.9394160198644819, 0.85]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
      primitive_poses:
        - position: [-0.2628422560593873, 0.9394160198644819, 0.6]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.2628422560593873, 0.9394160198644819, 1.1]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.2628422560593873, 0.9394160198644819, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.2628422560593873, 0.9394160198644819, 1.6]
          orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
    - primitive_poses:
        - orientation: [0, 0, 0.8141044488638747, 0.5807184742541319]
          position: [-0.2628422560593873, 0.9394160198644819, 0.9]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world