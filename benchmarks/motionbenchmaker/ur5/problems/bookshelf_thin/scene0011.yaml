fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.7545597871009382, 0.8162675783735327, 0.4400000000000001]
          orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
    - primitive_poses:
        - orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
          position: [-0.5687174202381955, 0.5803377188602437, 1.44]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitive_poses:
        - position: [-0.7318068553624515, 0.4389235122263502, 0.4400000000000001]
          orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
          position: [-0.4878954045867733, 1.04749121381029, 0.6900000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - position: [-0.3273396501080464, 0.7896354323265198, 0.6900000000000001]
          orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
          position: [-0.9998642856064472, 0.6035650142040506, 0.9400000000000001]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.626840329452153, 0.5299395732815105, 0.9400000000000001]
          orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.435032294391337, 1.093328608383348, 1.19]
          orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2993055743013634, 0.8139436690059593, 1.19]
          orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-1.004375772880865, 0.5996531213633854, 1.44]
          orientation: [0, 0, 0.9097020895223931, 0.4152614939030494]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.4243040457848468, 1.36734639288971, 0.82]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-1.179832543188435, 0.7122306095268944, 0.82]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.0312345757671573, 0.9140292944475569, 0.82]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.7867630731707458, 0.258913511084741, 0.82]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055335594777963, 0.8131299519872256, 0.35]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055335594777963, 0.8131299519872256, 0.85]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055335594777963, 0.8131299519872256, 0.6]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055335594777963, 0.8131299519872256, 1.1]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055335594777963, 0.8131299519872256, 1.35]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [-0.6055335594777963, 0.8131299519872256, 1.6]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [-0.6055335594777963, 0.8131299519872256, 0.9]
          orientation: [0, 0, 0.909702089522393, 0.4152614939030492]