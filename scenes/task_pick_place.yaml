# Lifting clears what pushing cannot: the corridor of task_no_plan.yaml (a can in front of the
# target, the hand unable to get beside it), with pick_place among the task planner's
# primitives. No push moves the can anywhere but into the target or a wall; the plan picks the
# can up, sets it down in the place region (the default: a square beside the scene, on the
# hand's left) and then grasps the target.
# Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: task_pick_place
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
  task:
    primitives: [clutter_grasp, push, pick_place]
