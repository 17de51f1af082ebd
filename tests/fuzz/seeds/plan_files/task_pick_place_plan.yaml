# A task plan written by `clutterplan plan --task --out`: the scene, then the plan's steps
# and the hand's trajectory. Poses [x, y, yaw_deg] in the world frame, metres.
name: task_pick_place
support: {friction: 0.5}
hand: pr2
physics:
  hand_object_friction: 0.6
  pressure: [center, periphery]
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.2, 0.3, 0]
    target: true
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.2, 0.21, 0]
obstacles:
  - name: left_wall
    shape: {type: box, size: [0.02, 0.4]}
    pose: [0.12, 0.2, 0]
  - name: right_wall
    shape: {type: box, size: [0.02, 0.4]}
    pose: [0.28, 0.2, 0]
  - name: back_wall
    shape: {type: box, size: [0.18, 0.02]}
    pose: [0.2, 0.41, 0]
planner:
  approach_deg: {from: 60, to: 120, step: 10}
  lateral_offset: {from: -0.02, to: 0.02, step: 0.01}
  uncertainty_samples: 0
  seed: 1
  primitive: clutter_grasp
  task:
    max_actions: 3
    time_budget_s: 10
    primitives: [clutter_grasp, push, pick_place]
    transit_clearance: 0.005
task_plan:
  version: 1
  hand_travel: 1.9046668772541568
  steps:
    - primitive: pick_place
      object: can
      approach_deg: 90
      lateral_offset: -0.01
      back_off: 0.23999999999999996
      transit: [[0.19999999999999996, -0.25024984394500793, 90], [0.21, -0.06500781249999996, 90], [0.21, -0.06300781249999995, 90]]
      start_pose: [0.21, -0.06300781249999995, 90]
      push_distance: 0.22300781249999996
      back_out: 0
      place_hand_pose: [-0.21024984394500792, 0.15015200371818319, 90]
      carry: [[-0.21024984394500792, 0.15015200371818319, 90], [0.19999999999999996, -0.25024984394500793, 90]]
      predicted:
        - {name: juice, pressure: center, final_pose: [0.2, 0.3, 0], moved: false}
        - {name: juice, pressure: periphery, final_pose: [0.2, 0.3, 0], moved: false}
        - {name: can, pressure: center, final_pose: [0.20000000000000004, 0.21, 0], moved: false}
        - {name: can, pressure: periphery, final_pose: [0.20000000000000004, 0.21, 0], moved: false}
    - primitive: clutter_grasp
      object: juice
      approach_deg: 90
      lateral_offset: 0.009999999999999998
      back_off: 0.32
      transit: [[0.19999999999999996, -0.25024984394500793, 90], [0.18999999999999997, -0.067, 90], [0.18999999999999997, -0.065, 90]]
      start_pose: [0.18999999999999997, -0.065, 90]
      push_distance: 0.315
      back_out: 0
      predicted:
        - {name: juice, pressure: center, final_pose: [0.2, 0.3, 0], moved: false}
        - {name: juice, pressure: periphery, final_pose: [0.2, 0.3, 0], moved: false}
        - {name: can, pressure: center, final_pose: [-0.2202498439450079, 0.20015200371818317, 0], moved: false}
        - {name: can, pressure: periphery, final_pose: [-0.2202498439450079, 0.20015200371818317, 0], moved: false}
  trajectory:
    - {command: move, pose: [0.19999999999999996, -0.25024984394500793, 90]}
    - {command: move, pose: [0.21, -0.06500781249999996, 90]}
    - {command: move, pose: [0.21, -0.06300781249999995, 90]}
    - {command: push, pose: [0.21, 0.16, 90]}
    - {command: close}
    - {command: lift}
    - {command: move_above, pose: [-0.21024984394500792, 0.15015200371818319, 90]}
    - {command: place}
    - {command: open}
    - {command: lift}
    - {command: move_above, pose: [0.19999999999999996, -0.25024984394500793, 90]}
    - {command: lower}
    - {command: move, pose: [0.18999999999999997, -0.067, 90]}
    - {command: move, pose: [0.18999999999999997, -0.065, 90]}
    - {command: push, pose: [0.19, 0.25, 90]}
    - {command: close}
    - {command: lift}
