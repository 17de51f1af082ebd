# A square box pushed off-centre by the PR2 gripper's palm: it turns until its face is flush with
# the palm, then translates, and slides between the fingers. Lengths in metres, poses
# [x, y, yaw_deg] in the world frame.
name: box_off_centre
hand: pr2
physics:
  hand_object_friction: 0.6
  pressure: [center, uniform, periphery]
objects:
  - name: box
    shape: {type: box, size: [0.06, 0.06]}
    pose: [0.10, 0.015, 20]
    target: true
push:
  start: [0.0, 0.0, 0]      # hand frame: +x is the push direction
  distance: 0.2
