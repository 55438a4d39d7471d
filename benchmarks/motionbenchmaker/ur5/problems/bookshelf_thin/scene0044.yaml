robot_model_name: ur5_robotiq85
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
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
    - id: Can1
      primitive_poses:
        - position: [-0.9239234835998645, 0.5082449251227544, 0.4400000000000001]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.6856202640228369, 0.3252337940967618, 1.44]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.7034831542851685, 0.3044841531299734, 0.4400000000000001]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.5760997646593917, 0.9122790529574452, 0.6900000000000001]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.4480638919368137, 0.6011807073772097, 0.6900000000000001]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.9407947504096154, 0.4886471599338007, 0.9400000000000001]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: Can5
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.6212957163515547, 0.399953576278078, 0.9400000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.7139666829289588, 0.7521320099381212, 1.19]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.394603629766234, 0.6632804700549836, 1.19]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.8674951377750707, 0.5737924316583185, 1.44]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.6034600366688069, 1.187047587358889, 0.82]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-1.255881321124944, 0.4291910919795824, 0.82]
    - primitive_poses:
        - position: [-0.148746139441223, 0.7955948166852068, 0.82]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.8011674238973595, 0.03773832130590019, 0.82]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.7023137302830832, 0.6123929543323945, 0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.7023137302830832, 0.6123929543323945, 0.85]
    - primitive_poses:
        - position: [-0.7023137302830832, 0.6123929543323945, 0.6]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.7023137302830832, 0.6123929543323945, 1.1]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [-0.7023137302830832, 0.6123929543323945, 1.35]
          orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top_top
      primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.7023137302830832, 0.6123929543323945, 1.6]
    - primitive_poses:
        - orientation: [0, 0, 0.9375117320277402, 0.347953664027765]
          position: [-0.7023137302830832, 0.6123929543323945, 0.9]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]