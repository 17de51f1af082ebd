"""Tutorial 7: plan a grasp on the shelf of the paper's Fig. 1, predict a push, check the plan.

Run from the repository root after building:
    PYTHONPATH=build/python python3 docs/tutorials/python/plan_shelf.py
"""

import tempfile
from pathlib import Path

import clutterplan

# Load the scene; a typo would raise clutterplan.SceneError naming file:line:col and the key.
scene = clutterplan.load_scene("scenes/shelf.yaml")
print(f"scene '{scene.name}': target '{scene.target}', "
      f"{len(scene.objects)} objects, {len(scene.obstacles)} obstacles")

# Plan with the scene's primitive (clutter_grasp); the fields are those of `plan --json`.
plan = clutterplan.plan(scene)
grasp = plan.grasp
print(f"grasp: approach {grasp.approach_deg:g} deg, lateral offset {grasp.lateral_offset:g} m, "
      f"push {grasp.push_distance:.4f} m")
x, y, yaw = grasp.start_pose
print(f"hand starts at [{x:.4f}, {y:.4f}, {yaw:.1f}]")
for outcome in plan.predicted:
    if outcome.moved:
        print(f"  moves '{outcome.name}' ({outcome.pressure}) to "
              f"[{outcome.final_pose.x:.4f}, {outcome.final_pose.y:.4f}, "
              f"{outcome.final_pose.yaw_deg:.1f}]")

# Predict the plan's own push in isolation: trajectories are NumPy arrays [s, x, y, yaw_deg].
push = clutterplan.simulate(scene, grasp.start_pose, grasp.push_distance)
bottle = next(o for o in push.objects if o.name == "bottle" and o.pressure == "center")
print(f"simulated: the bottle's trajectory has {bottle.trajectory.shape[0]} samples, "
      f"ends {1000 * (bottle.trajectory[-1, 1] - bottle.trajectory[0, 1]):+.1f} mm in x")

# Replay the plan in Box2D, as `clutterplan check` does, then from the plan file it writes.
check = clutterplan.check(plan)
print(f"box2d replay: target {'grasped' if check.target_grasped else 'NOT grasped'}, "
      f"{'agrees' if check.agrees else 'DISAGREES'}")
with tempfile.TemporaryDirectory() as folder:
    path = Path(folder) / "plan.yaml"
    plan.save(path)
    again = clutterplan.check(path)
print(f"from the plan file: {'agrees' if again.agrees else 'DISAGREES'}")
assert check.agrees and again.agrees
