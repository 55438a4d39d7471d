robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: ur5_robotiq85
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-1.188520932580001, 0.1969322971699449, 0.4400000000000001]
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-0.8714400522101151, 0.1757643903270864, 1.44]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [-0.8596916611509087, 0.2033352269385285, 0.4400000000000001]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
    - primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-0.9921569209074946, 0.6577545540139935, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-0.6955028891719959, 0.58864941871601, 0.6900000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-1.153498992063978, 0.2791209300573597, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-0.8415984300054511, 0.2457959789828309, 0.9400000000000001]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.020671044084179, 0.5908383075883324, 1.19]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
      id: Can7
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-0.7385685380915475, 0.4875840078062979, 1.19]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222479]
          position: [-1.147599283812007, 0.2929662209955431, 1.44]
      id: Can9
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
      primitive_poses:
        - position: [-1.074746415674461, 0.9741259201370013, 0.82]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-1.466756949977384, 0.05416519217328188, 0.82]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
      primitive_poses:
        - position: [-0.5227699788962291, 0.7389195995552471, 0.82]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
          position: [-0.9147805131991527, -0.1810411284084724, 0.82]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: shelf_bottom
      primitive_poses:
        - position: [-0.9947634644368067, 0.3965423958642644, 0.35]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle
      primitive_poses:
        - position: [-0.9947634644368067, 0.3965423958642644, 0.85]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.9947634644368067, 0.3965423958642644, 0.6]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.9947634644368067, 0.3965423958642644, 1.1]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.9947634644368067, 0.3965423958642644, 1.35]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.9947634644368067, 0.3965423958642644, 1.6]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.9947634644368067, 0.3965423958642644, 0.9]
          orientation: [0, 0, 0.979785876598484, 0.2000490840222478]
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
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]