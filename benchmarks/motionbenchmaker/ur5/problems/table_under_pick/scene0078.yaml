world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.276158127902419, 0.9611122142567077]
          position: [0.6800000532985498, 0.3785231523601783, 1.349465695421072]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3527579109670676, 0.9357146232960938]
          position: [0.3764993897381649, 0.6712900935322174, 1.399465695421072]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.7017687463757876, 0.7124048193338924]
          position: [1.002435195859847, 0.5707792887613017, 1.399465695421072]
    - primitive_poses:
        - position: [0.9808160265598728, 0.379464680482468, 1.449465695421073]
          orientation: [0, 0, 0.6609112684266442, 0.7504640532808249]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.5166482108748721, 0.8561977728304331]
          position: [0.3297768794184717, 0.34569611588399, 1.449465695421073]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6211511343427141, 0.02261454899450771, 1.449465695421073]
          orientation: [0, 0, -0.2263892726738675, 0.9740369075236305]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.1140138613579022, 0.9934791590256241]
          position: [0.6701753396203821, 0.6556109053107229, 1.449465695421073]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2761581279024189, 0.9611122142567076]
          position: [0.7516023737689155, 1.422841339105717, 0.8994656954210726]
    - primitive_poses:
        - position: [-0.01112366533926087, 0.9450872294778108, 0.8994656954210726]
          orientation: [0, 0, 0.2761581279024189, 0.9611122142567076]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [1.65402680306607, -0.01786340143194991, 0.8994656954210726]
          orientation: [0, 0, 0.2761581279024189, 0.9611122142567076]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.2761581279024189, 0.9611122142567076]
          position: [0.891300763957894, -0.4956175110598555, 0.8994656954210726]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.2761581279024189, 0.9611122142567076]
          position: [0.8214515688634046, 0.4636119140229303, 1.249465695421072]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world