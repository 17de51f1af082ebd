# The paper's Fig. 12(b): no room behind the target. The target's pose is uncertain (10 samples),
# so a grasp must push it into the hand, and a cereal box stands 1 cm behind it: every such push
# drives the target into the box. `plan --task` first pushes the box aside, reaching past the
# target from the side, then grasps. Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: task_fig12b_no_room_behind
hand: pr2
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.20, 0.20, 0]
    target: true
    uncertainty: [0.005, 0.005, 3]
  - name: cereal
    shape: {type: box, size: [0.16, 0.06]}
    pose: [0.20, 0.275, 0]
planner:
  approach_deg: {from: 30, to: 150, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  uncertainty_samples: 10
