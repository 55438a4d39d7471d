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
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
          position: [-0.7646292561310813, 0.5594419342378949, 1.38]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
          position: [-0.4735240046269983, 0.568133684339054, 1.38]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
          position: [-0.3445871864615949, 0.4141916763202104, 1.38]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
          position: [-0.5854556535293992, 0.7391296561150302, 0.7799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [-0.4601813390244007, 0.5815146352776196, 0.7799999999999999]
          orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitive_poses:
        - position: [-0.1600421355191768, 0.5992662593281859, 0.7799999999999999]
          orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
          position: [-0.8628267671546643, 0.4609626560762642, 1.08]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
          position: [-0.7585425333591855, 0.2822973257627668, 1.08]
    - primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661891]
          position: [-0.5740191387912592, 0.1841013938158731, 1.08]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661889]
          position: [-0.7155405319141659, 0.7502959114599947, 0.6999999999999998]
    - primitive_poses:
        - position: [-0.7155405319141659, 0.7502959114599947, 1]
          orientation: [0, 0, 0.9241534191688165, 0.3820215410661889]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661889]
          position: [-0.7155405319141659, 0.7502959114599947, 1.3]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.9241534191688165, 0.3820215410661889]
          position: [-0.7155405319141659, 0.7502959114599947, 1.6]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [-0.3624940185417069, 1.104355453621409, 0.82]
          orientation: [0, 0, 0.9241534191688165, 0.3820215410661889]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
      primitive_poses:
        - position: [-1.068587045286625, 0.3962363692985805, 0.82]
          orientation: [0, 0, 0.9241534191688165, 0.3820215410661889]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85