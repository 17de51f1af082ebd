# No plan within max_actions: the target stands at the end of a narrow corridor with a can in
# front of it. Every grasp pushes the can into the target, and the hand cannot get beside the can
# to push it anywhere but into the target or a wall. `plan --task` exits 4 and explains which
# object blocks the grasps, what it tried on it and why that failed.
# Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: task_no_plan
hand: pr2
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.20, 0.30, 0]
    target: true
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.20, 0.21, 0]
obstacles:
  - name: left_wall
    shape: {type: box, size: [0.02, 0.40]}
    pose: [0.12, 0.20, 0]
  - name: right_wall
    shape: {type: box, size: [0.02, 0.40]}
    pose: [0.28, 0.20, 0]
  - name: back_wall
    shape: {type: box, size: [0.18, 0.02]}
    pose: [0.20, 0.41, 0]
planner:
  approach_deg: {from: 60, to: 120, step: 10}
  lateral_offset: {from: -0.02, to: 0.02, step: 0.01}
