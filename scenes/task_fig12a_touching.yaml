# The paper's Fig. 12(a): objects that start out touching. A can and a bottle stand side by side
# in front of the target, in a shelf walled on three sides; the robot reaches in from the open
# front (y < 0). Every grasp that reaches the target pushes one of them into the other, or needs
# the hand to pass through them, so no single grasp exists; `plan --task` first pushes one aside.
# Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: task_fig12a_touching
hand: pr2
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.20, 0.25, 0]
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
    pose: [-0.01, 0.20, 0]
  - name: right_wall
    shape: {type: box, size: [0.02, 0.42]}
    pose: [0.41, 0.20, 0]
  - name: back_wall
    shape: {type: box, size: [0.44, 0.02]}
    pose: [0.20, 0.40, 0]
planner:
  approach_deg: {from: 30, to: 150, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  task:
    max_actions: 3
    primitives: [clutter_grasp, push]
