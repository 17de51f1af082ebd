# The shelf of the paper's Fig. 1 and Fig. 5: walls on three sides (left, right, back), three
# objects in a row, the target in the middle. The robot reaches in from the open front (y < 0).
# Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: shelf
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
planner:
  # The robot reaches in from the open front: approach directions that point into the shelf.
  approach_deg: {from: 30, to: 150, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  uncertainty_samples: 0
  seed: 1
