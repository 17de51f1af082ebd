# Fig. 6, right: the shelf of Fig. 5 with its right wall moved in beside the can. The grasp of
# Fig. 5 pushes the can into the side wall, so clutter_grasp must reject that grasp (pushed
# object hits an immovable obstacle).
# Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: shelf_fig6_wall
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
    pose: [0.327, 0.175, 0]
  - name: back_wall
    shape: {type: box, size: [0.44, 0.02]}
    pose: [0.20, 0.36, 0]
planner:
  # The robot reaches in from the open front: approach directions that point into the shelf.
  approach_deg: {from: 30, to: 150, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  uncertainty_samples: 0
  seed: 1
