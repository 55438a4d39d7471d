world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4146958665625144, 0.9099600750889929]
          position: [0.5822602927840315, 0.6893260683439324, 1.216481671935212]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.274404519506994, 0.9347507483462377, 1.266481671935212]
          orientation: [0, 0, 0.6251081367745627, 0.7805381587970156]
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [1.018381724969365, 1.141884748482524, 1.266481671935212]
          orientation: [0, 0, -0.3042475000819039, 0.9525930183944832]
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, -0.04358901456319451, 0.9990495472244657]
          position: [0.9341746922940996, 0.7462089945132711, 1.316481671935212]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.2617887692443833, 0.9651251941056722]
          position: [0.324719313903408, 0.7112120197547058, 1.316481671935212]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.8403038141065324, 0.5421157625434029]
          position: [0.7292686918482828, 0.4221253134285009, 1.316481671935212]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.5316564123701502, 0.9902289893123798, 1.316481671935212]
          orientation: [0, 0, 0.3022324911710138, 0.9532342426080608]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.4187157871796906, 1.754741400639587, 0.7664816719352119]
          orientation: [0, 0, 0.4146958665625142, 0.9099600750889929]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.1717334216810472, 1.07549937326221, 0.7664816719352119]
          orientation: [0, 0, 0.4146958665625142, 0.9099600750889929]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.70172850555918, 0.6394484505693043, 0.7664816719352119]
          orientation: [0, 0, 0.4146958665625142, 0.9099600750889929]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.111279296698442, -0.03979357680807252, 0.7664816719352119]
          orientation: [0, 0, 0.4146958665625142, 0.9099600750889929]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.7649975419390663, 0.8574739119157571, 1.116481671935212]
          orientation: [0, 0, 0.4146958665625142, 0.9099600750889929]
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
robot_model_name: ur5_robotiq85
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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