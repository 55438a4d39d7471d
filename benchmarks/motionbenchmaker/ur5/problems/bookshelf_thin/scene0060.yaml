robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
          position: [0.9196446394828038, 0.6483821019209822, 0.4400000000000001]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
          position: [0.6974290162127622, 0.4182618890866772, 1.44]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
          position: [0.5757856862309263, 0.6711760959066129, 0.4400000000000001]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.106442652524978, 0.260001815791394, 0.6900000000000001]
          orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.826078194064728, 0.1507815037722885, 0.6900000000000001]
          orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.9228581680981855, 0.6417007077091189, 0.9400000000000001]
          orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
          position: [0.6564968962138824, 0.5033657304935257, 0.9400000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.179773260270097, 0.107536797806026, 1.19]
          orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - id: Can8
      primitive_poses:
        - position: [0.8875420651357434, 0.02298916035050047, 1.19]
          orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.2222803477795121, 0.9749827931768946]
          position: [0.8664709922290118, 0.7589378621169913, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
          position: [1.414152641934823, 0.08165382761717811, 0.82]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.9807136132420229, 0.9828367215992168, 0.82]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
          position: [0.8734429055455999, -0.1784095895985021, 0.82]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
          position: [0.4400038768527995, 0.7227733043835365, 0.82]
    - id: shelf_bottom
      primitive_poses:
        - position: [0.9270782593938113, 0.4022135660003572, 0.35]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9270782593938113, 0.4022135660003572, 0.85]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9270782593938113, 0.4022135660003572, 0.6]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9270782593938113, 0.4022135660003572, 1.1]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9270782593938113, 0.4022135660003572, 1.35]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9270782593938113, 0.4022135660003572, 1.6]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.9270782593938113, 0.4022135660003572, 0.9]
          orientation: [0, 0, 0.222280347779512, 0.9749827931768946]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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