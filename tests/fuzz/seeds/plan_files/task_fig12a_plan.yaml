# A task plan written by `clutterplan plan --task --out`: the scene, then the plan's steps
# and the hand's trajectory. Poses [x, y, yaw_deg] in the world frame, metres.
name: task_fig12a_touching
support: {friction: 0.5}
hand: pr2
physics:
  hand_object_friction: 0.6
  pressure: [center, periphery]
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.2, 0.25, 0]
    target: true
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.233, 0.12, 0]
  - name: bottle
    shape: {type: circle, radius: 0.033}
    pose: [0.167, 0.12, 0]
obstacles:
  - name: left_wall
    shape: {type: box, size: [0.02, 0.42]}
    pose: [-0.01, 0.2, 0]
  - name: right_wall
    shape: {type: box, size: [0.02, 0.42]}
    pose: [0.41, 0.2, 0]
  - name: back_wall
    shape: {type: box, size: [0.44, 0.02]}
    pose: [0.2, 0.4, 0]
planner:
  approach_deg: {from: 30, to: 150, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  uncertainty_samples: 0
  seed: 1
  primitive: clutter_grasp
task_plan:
  version: 1
  hand_travel: 0.6185605938770273
  steps:
    - primitive: push
      object: bottle
      approach_deg: 140
      lateral_offset: 0.06
      back_off: 0
      transit: [[0.1999999999999999, -0.26023796041628644, 90], [0.19661668357860856, 0.016824214372558634, 140], [0.1920204169198947, 0.020680940030677872, 140]]
      start_pose: [0.1920204169198947, 0.020680940030677872, 140]
      push_distance: 0.1
      back_out: 0.006
      predicted:
        - {name: juice, pressure: center, final_pose: [0.2, 0.25, 0], moved: false}
        - {name: juice, pressure: periphery, final_pose: [0.2, 0.25, 0], moved: false}
        - {name: can, pressure: center, final_pose: [0.233, 0.12, 0], moved: false}
        - {name: can, pressure: periphery, final_pose: [0.233, 0.12, 0], moved: false}
        - {name: bottle, pressure: center, final_pose: [0.09040154041031409, 0.18427373919045326, 0], moved: true}
        - {name: bottle, pressure: periphery, final_pose: [0.09040154041031409, 0.18427373919045326, 0], moved: true}
    - primitive: clutter_grasp
      object: juice
      approach_deg: 60
      lateral_offset: -0.019999999999999997
      back_off: 0
      transit: [[0.12001223926671076, 0.0811029753412126, 140], [0.12018574245068873, 0.07175765075620508, 59.99999999999999], [0.12418574245068874, 0.07868585398648059, 59.99999999999999]]
      start_pose: [0.12418574245068874, 0.07868585398648059, 59.99999999999999]
      push_distance: 0.21213082729024718
      back_out: 0
      predicted:
        - {name: juice, pressure: center, final_pose: [0.23976575855209586, 0.3088648052833427, -30.000000000000004], moved: true}
        - {name: juice, pressure: periphery, final_pose: [0.2528920444381773, 0.3070599055421715, -18.716646388433766], moved: true}
        - {name: can, pressure: center, final_pose: [0.26039208698742117, 0.128574797943899, -64.76683023674279], moved: true}
        - {name: can, pressure: periphery, final_pose: [0.27748550113362036, 0.15818613446114246, -39.41870939503836], moved: true}
        - {name: bottle, pressure: center, final_pose: [0.08462165862713064, 0.19618910128340455, 47.626668636670054], moved: true}
        - {name: bottle, pressure: periphery, final_pose: [0.09236512966307077, 0.20959474102055048, 21.926570949007136], moved: true}
  trajectory:
    - {command: move, pose: [0.1999999999999999, -0.26023796041628644, 90]}
    - {command: move, pose: [0.19661668357860856, 0.016824214372558634, 140]}
    - {command: move, pose: [0.1920204169198947, 0.020680940030677872, 140]}
    - {command: push, pose: [0.1154159726079969, 0.08495970099933182, 140]}
    - {command: move, pose: [0.12001223926671076, 0.0811029753412126, 140]}
    - {command: move, pose: [0.12018574245068873, 0.07175765075620508, 59.99999999999999]}
    - {command: move, pose: [0.12418574245068874, 0.07868585398648059, 59.99999999999999]}
    - {command: push, pose: [0.23025115609581237, 0.2623965393456439, 59.99999999999999]}
    - {command: close}
    - {command: lift}
