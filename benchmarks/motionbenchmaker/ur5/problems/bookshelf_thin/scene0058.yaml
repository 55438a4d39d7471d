fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.7549491646685699, 0.7036637400452493, 0.4400000000000001]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
          position: [-0.5177594724350363, 0.5152979102408415, 1.44]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.6600210984330641, 0.3796933455767624, 0.4400000000000001]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
          position: [-0.3790994109016871, 1.061925793364997, 0.6900000000000001]
      id: Can3
    - primitive_poses:
        - position: [-0.3399246730537704, 0.6848110195072482, 0.6900000000000001]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
          position: [-0.8409940797536384, 0.6216452535432736, 0.9400000000000001]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5391680899064709, 0.4948910982709436, 0.9400000000000001]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
    - primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
          position: [-0.4734434060876838, 0.9719965780469857, 1.19]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.301954954130695, 0.7210039645046045, 1.19]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961948]
          position: [-0.9577615631727447, 0.5103418458612363, 1.44]
    - primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
          position: [-0.4506704349424921, 1.270008132462167, 0.82]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
          position: [-1.174510232171093, 0.5800400549773753, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.03668958845161729, 0.8357042541250065, 0.82]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
    - primitive_poses:
        - position: [-0.7605293856802176, 0.145736176640215, 0.82]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.6055999103113548, 0.7078721545511909, 0.35]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
    - primitive_poses:
        - position: [-0.6055999103113548, 0.7078721545511909, 0.85]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055999103113548, 0.7078721545511909, 0.6]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
    - primitive_poses:
        - position: [-0.6055999103113548, 0.7078721545511909, 1.1]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.6055999103113548, 0.7078721545511909, 1.35]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055999103113548, 0.7078721545511909, 1.6]
          orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.9192301337219073, 0.3937206639961947]
          position: [-0.6055999103113548, 0.7078721545511909, 0.9]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
robot_model_name: ur5_robotiq85