# A plan written by `clutterplan plan --out`: the scene, then the chosen grasp.
name: shelf
support: {friction: 0.5}
hand: pr2
physics:
  hand_object_friction: 0.6
  pressure: [center, periphery]
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.2, 0.12, 0]
    target: true
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.283, 0.125, 0]
  - name: bottle
    shape: {type: circle, radius: 0.035}
    pose: [0.117, 0.12, 0]
obstacles:
  - name: left_wall
    shape: {type: box, size: [0.02, 0.37]}
    pose: [-0.01, 0.175, 0]
  - name: right_wall
    shape: {type: box, size: [0.02, 0.37]}
    pose: [0.41, 0.175, 0]
  - name: back_wall
    shape: {type: box, size: [0.44, 0.02]}
    pose: [0.2, 0.36, 0]
planner:
  approach_deg: {from: 30, to: 150, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  uncertainty_samples: 0
  seed: 1
  primitive: clutter_grasp
plan:
  primitive: clutter_grasp
  approach_deg: 90
  lateral_offset: 0.010000000000000009
  start_pose: [0.19, 0.03749999999999999, 90]
  push_distance: 0.0325
  predicted:
    - {name: juice, pressure: center, final_pose: [0.2, 0.12, 0], moved: false}
    - {name: juice, pressure: periphery, final_pose: [0.2, 0.12, 0], moved: false}
    - {name: can, pressure: center, final_pose: [0.283, 0.125, 0], moved: false}
    - {name: can, pressure: periphery, final_pose: [0.283, 0.125, 0], moved: false}
    - {name: bottle, pressure: center, final_pose: [0.10258707102160008, 0.14176422178196826, 29.42343442651142], moved: true}
    - {name: bottle, pressure: periphery, final_pose: [0.11034745834917536, 0.14896233251415011, 12.205690536689287], moved: true}
