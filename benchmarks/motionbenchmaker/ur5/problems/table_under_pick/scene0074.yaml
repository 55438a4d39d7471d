world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.8386878755315557, 0.5446123827424106]
          position: [-0.320518334129993, 0.830329131511782, 1.313725252874505]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4517580291986295, 0.892140506341109]
          position: [-0.6157266098608903, 0.6225246080047727, 1.363725252874505]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [-0, -0, -0.9840405286435218, 0.1779444800688637]
          position: [-0.6444008422359604, 1.316156486027697, 1.363725252874505]
    - primitive_poses:
        - orientation: [0, 0, 0.4491822208939363, 0.8934401672371749]
          position: [-0.1934580063653237, 1.036263095408943, 1.413725252874505]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.8548588882141315, 0.5188605604989645]
          position: [-0.4106110379325508, 0.5799705784387866, 1.413725252874505]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [-0.03485123940757306, 0.6895975213025859, 1.413725252874505]
          orientation: [0, 0, 0.6496101619429224, 0.7602674776027778]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [-0.6481092146719356, 0.9662412584301304, 1.413725252874505]
          orientation: [0, 0, 0.9113857483408309, 0.4115531772702329]
      id: Object5
    - primitive_poses:
        - position: [-1.37831752412735, 1.087679023278053, 0.863725252874505]
          orientation: [0, 0, 0.8386878755315557, 0.5446123827424106]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-1.012202289512809, 0.2655113791913137, 0.863725252874505]
          orientation: [0, 0, 0.8386878755315557, 0.5446123827424106]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.1746658035920464, 1.779230021994409, 0.863725252874505]
          orientation: [0, 0, 0.8386878755315557, 0.5446123827424106]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.540781038206588, 0.9570623779076695, 0.863725252874505]
          orientation: [0, 0, 0.8386878755315557, 0.5446123827424106]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.4187682429603811, 1.022370700592861, 1.213725252874505]
          orientation: [0, 0, 0.8386878755315557, 0.5446123827424106]
robot_model_name: ur5_robotiq85
name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world