# A transit that must go around an obstacle. The hand waits at its rest pose on the far side of a
# divider, and the only grasps approach the target along +x from between the divider and the
# target, so the hand's way there (planned with OMPL) goes round the divider's end.
# Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: task_transit_around
hand: pr2
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.30, 0.0, 90]
    target: true
obstacles:
  - name: divider
    shape: {type: box, size: [0.02, 0.40]}
    pose: [0.10, 0.0, 0]
planner:
  approach_deg: {from: 0, to: 0, step: 10}
  lateral_offset: {from: -0.02, to: 0.02, step: 0.01}
  task:
    rest_pose: [-0.25, 0.0, 0]
