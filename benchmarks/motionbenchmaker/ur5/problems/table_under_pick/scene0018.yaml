fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.7683547568555844, 0.239170422262587, 1.283295185881408]
          orientation: [0, 0, 0.9779509439065545, 0.2088347464199372]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [-0, -0, -0.8881667227999008, 0.4595213515288319]
          position: [-0.9148186180015133, -0.02714860026219046, 1.333295185881408]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [-1.220384826841865, 0.4102972008991556, 1.333295185881408]
          orientation: [-0, -0, -0.999825085864059, 0.01870287884061946]
    - id: Object2
      primitive_poses:
        - position: [-0.8145108274990345, 0.5443822162898853, 1.383295185881408]
          orientation: [-0, -0, -0.9097494153524391, 0.4151578028483812]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [-0.6909475101425324, -0.08796240114360487, 1.383295185881408]
          orientation: [-0, -0, -0.9564237715456163, 0.2919821385332652]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - id: Object4
      primitive_poses:
        - orientation: [-0, -0, -0.9985602279902901, 0.05364206442690186]
          position: [-0.5611147779305777, 0.3194286892486228, 1.383295185881408]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitive_poses:
        - position: [-1.051118190321274, 0.1556223238848652, 1.383295185881408]
          orientation: [0, 0, 0.6707506911383987, 0.7416828906866875]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.9779509439065543, 0.2088347464199371]
          position: [-1.721706894672318, -0.2353973947189313, 0.8332951858814078]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.9002084070344205, -0.6030116420062857, 0.8332951858814078]
          orientation: [0, 0, 0.9779509439065543, 0.2088347464199371]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.9779509439065543, 0.2088347464199371]
          position: [-1.027324427573982, 1.316321970819319, 0.8332951858814078]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.2058259399360849, 0.9487077235319644, 0.8332951858814078]
          orientation: [0, 0, 0.9779509439065543, 0.2088347464199371]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-0.9637664173042012, 0.3566551644065166, 1.183295185881408]
          orientation: [0, 0, 0.9779509439065543, 0.2088347464199371]
      id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: ur5_robotiq85
name: ""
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]