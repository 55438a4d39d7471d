robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint, robotiq_85_left_inner_knuckle_joint, robotiq_85_left_finger_tip_joint, robotiq_85_left_knuckle_joint, robotiq_85_right_inner_knuckle_joint, robotiq_85_right_finger_tip_joint, robotiq_85_right_knuckle_joint]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.7181368225783108, 0.6959019356612882]
          position: [-0.1195453523850154, 0.8848849664359479, 1.307803364539444]
      id: Can1
    - primitive_poses:
        - position: [-0.521612494859005, 0.714429619378272, 1.357803364539444]
          orientation: [0, 0, 0.9804633644413053, 0.1967017818639067]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.8337796193726041, 0.5520974065496735]
          position: [-0.07508839501575904, 1.367647940076079, 1.357803364539444]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - position: [0.02922774562476904, 1.162261128044844, 1.407803364539444]
          orientation: [0, 0, 0.6010786204598703, 0.7991898973498471]
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.9881723394686143, 0.153347407898294]
          position: [-0.3684765809317327, 0.5969769931097655, 1.407803364539444]
    - primitive_poses:
        - orientation: [0, 0, 0.5630676444487146, 0.8264108105385456]
          position: [0.01198467447509854, 0.5980787089205579, 1.407803364539444]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.9914309631426236, 0.1306317163712157]
          position: [-0.2490482847718107, 1.022606639074088, 1.407803364539444]
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - position: [-0.9678718012433257, 1.496124723805212, 0.8578033645394442]
          orientation: [0, 0, 0.7181368225783108, 0.6959019356612882]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.7181368225783108, 0.6959019356612882]
          position: [-0.9395749085461558, 0.5965696749818031, 0.8578033645394442]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.7181368225783108, 0.6959019356612882]
          position: [0.7312877354231124, 1.549574410010977, 0.8578033645394442]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.7181368225783108, 0.6959019356612882]
          position: [0.7595846281202824, 0.6500193611875686, 0.8578033645394442]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.1041435865615216, 1.07307204249639, 1.207803364539444]
          orientation: [0, 0, 0.7181368225783108, 0.6959019356612882]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top