"""Tutorial 7: with no room behind the target (the paper's Fig. 12b) no single grasp works, so the
task planner pushes a blocker aside first.

Run from the repository root after building:
    PYTHONPATH=build/python python3 docs/tutorials/python/task_plan.py
"""

import clutterplan

scene = clutterplan.load_scene("scenes/task_fig12b_no_room_behind.yaml")
single = clutterplan.plan(scene)
print(f"one grasp alone: {single.status} ({single.grasps_feasible} of {single.candidates} feasible)")

task = clutterplan.plan_task(scene, check=True)
print(f"task plan: {task.actions} actions, hand travel {task.hand_travel:.3f} m")
for number, step in enumerate(task.steps, 1):
    print(f"  {number}. {step.primitive} '{step.object}' from [{step.start_pose.x:.3f}, "
          f"{step.start_pose.y:.3f}, {step.start_pose.yaw_deg:.1f}], push {step.push_distance:.3f} m")

# The whole plan as hand commands a robot program can execute in order.
commands = [c.command for c in task.trajectory]
print(f"{len(commands)} hand commands, of kinds:", " ".join(dict.fromkeys(commands)))
replays = task.check.replays
print(f"box2d: {sum(r.agrees for r in replays)} of {len(replays)} replays agree")
assert task.found and task.check.agrees
