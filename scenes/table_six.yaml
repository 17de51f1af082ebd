# Six household objects on an open table (no walls) in a 0.4 m × 0.5 m area, the target in the
# middle of the clutter: the benchmark scene of bench_planning (docs/bench-planning.md). The hand
# may come from any direction. Lengths in metres, poses [x, y, yaw_deg] in the world frame.
name: table_six
hand: pr2
physics:
  hand_object_friction: 0.6
  pressure: [center, periphery]
objects:
  - name: juice
    shape: {type: box, size: [0.06, 0.09]}
    pose: [0.20, 0.25, 0]
    target: true
  - name: can
    shape: {type: circle, radius: 0.033}
    pose: [0.285, 0.25, 0]
  - name: bottle
    shape: {type: circle, radius: 0.035}
    pose: [0.115, 0.26, 0]
  - name: cereal
    shape: {type: box, size: [0.05, 0.12]}
    pose: [0.20, 0.37, 90]
  - name: mug
    shape: {type: circle, radius: 0.04}
    pose: [0.13, 0.13, 0]
  - name: sponge
    shape: {type: polygon, points: [[-0.025, -0.035], [0.05, 0.0], [-0.025, 0.035]]}
    pose: [0.29, 0.14, 30]
planner:
  approach_deg: {from: 0, to: 350, step: 10}
  lateral_offset: {from: -0.06, to: 0.06, step: 0.01}
  uncertainty_samples: 0
  seed: 1
