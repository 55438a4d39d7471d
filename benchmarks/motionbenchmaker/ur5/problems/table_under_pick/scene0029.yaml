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
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3791870113937689, 0.9253200583529259]
          position: [0.699384133356197, 0.6014192261333747, 1.302675116565903]
    - primitive_poses:
        - position: [0.2832601266288503, 0.9097779252016454, 1.352675116565903]
          orientation: [0, 0, -0.3360860312885328, 0.9418312903979797]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.8449036672887914, 0.5349184919237248]
          position: [1.067766777992658, 0.994827695233918, 1.352675116565903]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.8504954301422764, 0.5712322247482879, 1.402675116565903]
          orientation: [0, 0, 0.7375380687307348, 0.6753055583755686]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.1418282415765549, 0.9898912818543775]
          position: [0.289954675837407, 0.5773645359809132, 1.402675116565903]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3863712270452762, 0.9223433606372021]
          position: [0.7238526511543089, 0.278639891550807, 1.402675116565903]
      id: Object4
    - id: Object5
      primitive_poses:
        - position: [0.6782067049635456, 0.8659547545456019, 1.402675116565903]
          orientation: [0, 0, -0.2599364500512991, 0.9656257255969979]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.5228222406002119, 1.665093784240812, 0.8526751165659027]
          orientation: [0, 0, 0.3791870113937689, 0.9253200583529257]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.1183687381022595, 1.033528958723615, 0.8526751165659027]
          orientation: [0, 0, 0.3791870113937689, 0.9253200583529257]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3791870113937689, 0.9253200583529257]
          position: [1.715778022132694, 0.4539552689139217, 0.8526751165659027]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.3791870113937689, 0.9253200583529257]
          position: [1.074587043430223, -0.177609556603275, 0.8526751165659027]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3791870113937689, 0.9253200583529257]
          position: [0.7987046420152174, 0.7437421138187684, 1.202675116565902]
      id: table_top
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world