# The grasp of the paper's Fig. 5 as a push: the hand approaches the shelf's target from the open
# front, offset 2 cm to the right, and shoves the can aside on its way. Lengths in metres, poses
# [x, y, yaw_deg] in the world frame.
name: shelf_grasp
hand: pr2
physics:
  hand_object_friction: 0.6
  pressure: [center, periphery]
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.20, 0.12, 0]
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
    pose: [0.20, 0.36, 0]
push:
  start: [0.22, -0.05, 90]
  distance: 0.15
  stop_when_graspable: true
