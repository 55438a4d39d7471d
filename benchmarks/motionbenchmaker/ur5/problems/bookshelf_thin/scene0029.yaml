name: ""
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
          position: [-0.7673488308189144, 0.8351488771209851, 0.4400000000000001]
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6545066421970795, 0.5538620895866191, 1.44]
          orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
    - id: Can2
      primitive_poses:
        - position: [-0.752895419884099, 0.4969883357015958, 0.4400000000000001]
          orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [-0.3027739212772856, 1.103696974653793, 0.6900000000000001]
          orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
          position: [-0.246045782636223, 0.789973391550624, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
          position: [-0.8882548370969457, 0.7652590115699361, 0.9400000000000001]
      id: Can5
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.772137282054564, 0.4858655536211661, 0.9400000000000001]
          orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.4470504225099619, 1.020297765766355, 1.19]
          orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
      id: Can7
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
          position: [-0.2866688470831344, 0.7664911792117477, 1.19]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.018093142638243, 0.6902058194498513, 1.44]
          orientation: [0, 0, 0.8661567639983935, 0.4997724083818869]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
          position: [-0.2985922377643149, 1.337124437533352, 0.82]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.164354741723792, 0.8366693578930146, 0.82]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
    - primitive_poses:
        - position: [0.001680810019887596, 0.8176669351576653, 0.82]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.8640816939395898, 0.3172118555173281, 0.82]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.5813369658519523, 0.8271681465253399, 0.35]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.5813369658519523, 0.8271681465253399, 0.85]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.5813369658519523, 0.8271681465253399, 0.6]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
    - primitive_poses:
        - position: [-0.5813369658519523, 0.8271681465253399, 1.1]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.5813369658519523, 0.8271681465253399, 1.35]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]
          position: [-0.5813369658519523, 0.8271681465253399, 1.6]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.5813369658519523, 0.8271681465253399, 0.9]
          orientation: [0, 0, 0.8661567639983934, 0.4997724083818869]