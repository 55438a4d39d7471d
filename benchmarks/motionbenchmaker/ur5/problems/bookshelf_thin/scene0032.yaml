world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
          position: [0.4433562628229253, 1.149253796567962, 0.4400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
          position: [0.3180268973272844, 0.8739976078850247, 1.44]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.4584891479301271, 0.7870020564460644, 0.4400000000000001]
          orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
          position: [0.9993475179798136, 0.8048995972722669, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.6713521574425821, 0.6551649627499596, 0.6900000000000001]
          orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6222272960128254, 1.038469695487234, 0.9400000000000001]
          orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - position: [0.303952718535321, 0.8827144762236885, 0.9400000000000001]
          orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
    - primitive_poses:
        - orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
          position: [0.8946204363480512, 0.8697625065453709, 1.19]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7135127559806609, 0.6290527190469347, 1.19]
          orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - id: Can9
      primitive_poses:
        - position: [0.3091685487201566, 1.232363202366332, 1.44]
          orientation: [0, 0, 0.4865482645113626, 0.8736536993002326]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
          position: [1.195464928915983, 0.9186866940326702, 0.82]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.3453155465590636, 1.445228266634633, 0.82]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
      id: leg_br
    - primitive_poses:
        - orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
          position: [0.8795399853548059, 0.4085970646185182, 0.82]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - position: [0.02939060299788596, 0.9351386372204806, 0.82]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6124277659569347, 0.9269126656265755, 0.35]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
      primitive_poses:
        - position: [0.6124277659569347, 0.9269126656265755, 0.85]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
    - primitive_poses:
        - position: [0.6124277659569347, 0.9269126656265755, 0.6]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6124277659569347, 0.9269126656265755, 1.1]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6124277659569347, 0.9269126656265755, 1.35]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6124277659569347, 0.9269126656265755, 1.6]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
    - primitive_poses:
        - position: [0.6124277659569347, 0.9269126656265755, 0.9]
          orientation: [0, 0, 0.4865482645113625, 0.8736536993002326]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""