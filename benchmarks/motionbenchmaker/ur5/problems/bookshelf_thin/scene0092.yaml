robot_model_name: ur5_robotiq85
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
          position: [0.1210158313882151, 1.025081436218972, 0.4400000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
          position: [0.171988104423515, 0.6766889906713621, 1.44]
      id: Can10
    - primitive_poses:
        - position: [-0.06109248875700751, 0.7767967521044643, 0.4400000000000001]
          orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
          position: [0.7418614607971652, 0.7584291795571807, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
          position: [0.4798317454711509, 0.5444706135161869, 0.6900000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2811488530354012, 0.9563045461747524, 0.9400000000000001]
          orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
    - primitive_poses:
        - position: [-0.1210280348122927, 0.8025389782760708, 0.9400000000000001]
          orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7594741403631081, 0.7508645603835049, 1.19]
          orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3460361625828799, 0.6019356135396258, 1.19]
          orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
    - primitive_poses:
        - position: [0.07717758696419577, 1.043909895742613, 1.44]
          orientation: [0, 0, 0.550164151713359, 0.8350565287269601]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.83505652872696]
          position: [0.9136979050402493, 0.9022923082832871, 0.82]
    - primitive_poses:
        - position: [-0.005138428479290913, 1.296931120622328, 0.82]
          orientation: [0, 0, 0.550164151713359, 0.83505652872696]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.83505652872696]
          position: [0.6769146176368249, 0.3509905081715631, 0.82]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.83505652872696]
          position: [-0.2419217158827153, 0.7456293205106036, 0.82]
    - primitive_poses:
        - position: [0.3358880945787669, 0.8239608143969454, 0.35]
          orientation: [0, 0, 0.550164151713359, 0.83505652872696]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3358880945787669, 0.8239608143969454, 0.85]
          orientation: [0, 0, 0.550164151713359, 0.83505652872696]
    - primitive_poses:
        - position: [0.3358880945787669, 0.8239608143969454, 0.6]
          orientation: [0, 0, 0.550164151713359, 0.83505652872696]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.3358880945787669, 0.8239608143969454, 1.1]
          orientation: [0, 0, 0.550164151713359, 0.83505652872696]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.83505652872696]
          position: [0.3358880945787669, 0.8239608143969454, 1.35]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.83505652872696]
          position: [0.3358880945787669, 0.8239608143969454, 1.6]
    - primitive_poses:
        - orientation: [0, 0, 0.550164151713359, 0.83505652872696]
          position: [0.3358880945787669, 0.8239608143969454, 0.9]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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