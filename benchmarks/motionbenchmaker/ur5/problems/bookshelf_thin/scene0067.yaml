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
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [1.158709646741229, 0.2054005913658892, 0.4400000000000001]
    - id: Can10
      primitive_poses:
        - position: [0.8707285638558235, 0.03456627330360965, 1.44]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8567791872771876, 0.2197439262280641, 0.4400000000000001]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
    - primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [1.197434039930711, -0.3086648366715626, 0.6900000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [0.8835752617438208, -0.1359733453896239, 0.6900000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [1.148757326253458, 0.3375174167084537, 0.9400000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [0.8475955104753173, 0.3416570243368098, 0.9400000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [1.181189946737222, -0.09302487351625766, 1.19]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
    - primitive_poses:
        - position: [0.9041121176386955, -0.4085996345734023, 1.19]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitive_poses:
        - position: [1.162801932581034, 0.1510755910592995, 1.44]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.410941060159588, -0.4804479058520567, 0.82]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
    - primitive_poses:
        - position: [1.335824188883747, 0.5167268309166447, 0.82]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8126362180983676, -0.5255180286175619, 0.82]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
    - primitive_poses:
        - position: [0.7375193468225256, 0.4716567081511396, 0.82]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [1.074230203491057, -0.004395598850458579, 0.35]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [1.074230203491057, -0.004395598850458579, 0.85]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [1.074230203491057, -0.004395598850458579, 0.6]
    - primitive_poses:
        - position: [1.074230203491057, -0.004395598850458579, 1.1]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [1.074230203491057, -0.004395598850458579, 1.35]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [1.074230203491057, -0.004395598850458579, 1.6]
          orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.03758499189369852, 0.9992934345748253]
          position: [1.074230203491057, -0.004395598850458579, 0.9]
robot_model_name: ur5_robotiq85