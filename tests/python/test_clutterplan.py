"""The Python package against the app: the same scenes give the same JSON fields and values, errors
are located exceptions, and every document kind converts strictly (no key without a field)."""

import json
import os
import signal
import subprocess
import tempfile
import threading
import time
import unittest
from pathlib import Path

import numpy

import clutterplan
from clutterplan import _records

ROOT = Path(os.environ.get("CLUTTERPLAN_SOURCE_ROOT", Path(__file__).resolve().parents[2]))
APP = os.environ.get("CLUTTERPLAN_APP")
SHELF = ROOT / "scenes" / "shelf.yaml"
TOUCHING = ROOT / "scenes" / "task_fig12a_touching.yaml"
PUSH = ROOT / "scenes" / "pushes" / "box_off_centre.yaml"

# Keys whose values are wall-clock times: equal in kind, not in value, between two runs.
TIMINGS = {"time_to_first_s", "time_per_evaluation_s", "planning_time_s", "time_to_first_plan_s",
           "steps"}


def app_json(*arguments):
    """The app's JSON for the same request."""
    if not APP:
        raise unittest.SkipTest("CLUTTERPLAN_APP is not set")
    run = subprocess.run([APP, *map(str, arguments), "--json"], capture_output=True, text=True,
                         check=False)
    return json.loads(run.stdout)


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items()
                if k not in TIMINGS or not isinstance(v, (int, float))}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def as_json(record):
    """A record back as the JSON it came from (poses as lists, arrays as lists)."""
    if isinstance(record, numpy.ndarray):
        return record.tolist()
    if isinstance(record, tuple):  # Pose
        return [as_json(v) for v in record]
    if isinstance(record, list):
        return [as_json(v) for v in record]
    if isinstance(record, dict):
        return {k: as_json(v) for k, v in record.items()}
    if hasattr(record, "__dataclass_fields__"):
        out = {}
        for name in record.__dataclass_fields__:
            value = getattr(record, name)
            if value is None and name in ("evaluations", "check", "schema_version", "perturbed",
                                          "place_pose", "place_hand_pose", "carry", "pose",
                                          "initial_pose", "capabilities", "mode", "bounded",
                                          "refined", "fallback_reasons", "size", "radius",
                                          "vertices"):
                continue  # optional keys the JSON leaves out
            out[name] = as_json(value)
        return out
    return record


class Scenes(unittest.TestCase):
    def test_a_scene_loads_with_its_contents(self):
        scene = clutterplan.load_scene(SHELF)
        self.assertEqual(scene.name, "shelf")
        self.assertEqual(scene.target, "juice")
        self.assertEqual([o.name for o in scene.objects], ["juice", "can", "bottle"])
        self.assertEqual(len(scene.obstacles), 3)
        juice = scene.object("juice")
        self.assertEqual(juice.shape.type, "box")
        self.assertIsInstance(juice.pose, clutterplan.Pose)
        self.assertAlmostEqual(juice.pose.x, 0.2)
        self.assertEqual(clutterplan.validate(SHELF), [])

    def test_errors_are_an_exception_with_every_located_diagnostic(self):
        text = SHELF.read_text().replace("target: true", "target: maybe", 1)
        text = text.replace("pose: [0.2", "pose: [zero", 1)
        with self.assertRaises(clutterplan.SceneError) as caught:
            clutterplan.load_scene_string(text, "broken.yaml")
        error = caught.exception
        self.assertIsInstance(error, ValueError)
        self.assertGreaterEqual(len(error.errors), 2, str(error))
        self.assertEqual(error.file, "broken.yaml")
        self.assertGreater(error.line, 0)
        self.assertGreater(error.column, 0)
        self.assertTrue(error.path.startswith("objects[0]"), error.path)
        self.assertTrue(error.message)
        first = error.errors[0]
        self.assertIn(f"broken.yaml:{first.line}:{first.column}: error: {first.path}: ", str(error))

    def test_a_missing_file_is_a_scene_error_too(self):
        with self.assertRaises(clutterplan.SceneError) as caught:
            clutterplan.load_scene(ROOT / "scenes" / "no_such_scene.yaml")
        self.assertIn("no_such_scene.yaml", str(caught.exception))

    def test_a_scene_writes_back_to_the_same_scene(self):
        scene = clutterplan.load_scene(SHELF)
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "again.yaml"
            scene.save(path)
            again = clutterplan.load_scene(path)
        self.assertEqual(again.description, scene.description)

    def test_generated_scenes_follow_their_seed(self):
        a = clutterplan.generate_scene(6, seed=3)
        b = clutterplan.generate_scene(6, seed=3)
        c = clutterplan.generate_scene(6, seed=4)
        self.assertEqual(len(a.objects), 6)
        self.assertEqual(a.to_yaml(), b.to_yaml())
        self.assertNotEqual(a.to_yaml(), c.to_yaml())
        shelf = clutterplan.generate_dense_shelf(12, seed=2)
        self.assertEqual(len(shelf.objects), 12)
        self.assertEqual(len(shelf.obstacles), 3)


class Planning(unittest.TestCase):
    def test_a_plan_has_the_fields_and_values_of_the_apps_json(self):
        plan = clutterplan.plan(SHELF)
        self.assertTrue(plan.found)
        self.assertIsInstance(plan, clutterplan.PlanReport)
        self.assertIsInstance(plan.grasp.start_pose, clutterplan.Pose)
        self.assertEqual(plan.schema_version, 2)
        self.assertEqual(without_timings(as_json(plan)), without_timings(app_json("plan", SHELF)))

    def test_every_feasible_candidate_carries_its_whole_grasp(self):
        plan = clutterplan.plan(SHELF, evaluate_all=True)
        feasible = [e for e in plan.evaluations if e.feasible]
        self.assertEqual(len(feasible), plan.grasps_feasible)
        self.assertGreater(len(feasible), 0)
        for e in plan.evaluations:
            self.assertEqual(e.grasp is not None, e.feasible)
            if e.feasible:
                self.assertEqual(e.grasp.lateral_offset, e.lateral_offset)
                self.assertGreater(len(e.predicted), 0)
            # Grid values are the decimals the range spells.
            self.assertEqual(e.lateral_offset, round(e.lateral_offset, 3))
        self.assertEqual(without_timings(as_json(plan)),
                         without_timings(app_json("plan", SHELF, "--all")))

    def test_a_plan_is_checked_saved_and_checked_again(self):
        plan = clutterplan.plan(SHELF, check=True)
        self.assertTrue(plan.check.agrees)
        check = clutterplan.check(plan)
        self.assertIsInstance(check, clutterplan.GraspCheck)
        self.assertTrue(check.agrees)
        self.assertTrue(check.target_grasped)
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "plan.yaml"
            plan.save(path)
            loaded = clutterplan.load_plan(path)
            self.assertFalse(loaded.is_task)
            again = clutterplan.check(path)
            self.assertEqual(as_json(again), as_json(check))
            self.assertEqual(without_timings(as_json(again)),
                             without_timings(app_json("check", path)))

    def test_requests_naming_what_is_not_loaded_are_usage_errors(self):
        with self.assertRaises(clutterplan.UsageError) as caught:
            clutterplan.plan(SHELF, "jump")
        self.assertIn("no primitive plugin named 'jump'", str(caught.exception))
        with self.assertRaises(clutterplan.UsageError):
            clutterplan.plan(SHELF, check=True, checker="bullet")

    def test_threads_default_to_the_machine_and_are_checked(self):
        one = clutterplan.plan(SHELF, threads=1)
        every = clutterplan.plan(SHELF)
        self.assertEqual(one.grasp, every.grasp)
        for bad in (0, 257):
            with self.assertRaises(ValueError):
                clutterplan.plan(SHELF, threads=bad)

    def test_a_bad_parameter_in_the_scene_is_located(self):
        text = SHELF.read_text()
        scene = clutterplan.load_scene_string(
            text.replace("planner:\n", "planner:\n  params:\n    clutter_grasp: {max_push_distance: -1}\n", 1),
            "params.yaml")
        with self.assertRaises(clutterplan.SceneError) as caught:
            clutterplan.plan(scene)
        self.assertEqual(caught.exception.path, "planner.params.clutter_grasp.max_push_distance")
        self.assertGreater(caught.exception.line, 0)

    def test_a_task_plan_pushes_then_grasps_and_comes_true(self):
        task = clutterplan.plan_task(TOUCHING, check=True)
        self.assertTrue(task.found)
        self.assertEqual([s.primitive for s in task.steps][-1], "clutter_grasp")
        self.assertEqual(task.actions, len(task.steps))
        self.assertGreaterEqual(task.actions, 2)
        self.assertTrue(task.check.agrees)
        self.assertEqual(task.trajectory[0].command, "move")
        self.assertEqual(without_timings(as_json(task)),
                         without_timings(app_json("plan", TOUCHING, "--task", "--check")))
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "task.yaml"
            task.save(path)
            loaded = clutterplan.load_plan(path)
            self.assertTrue(loaded.is_task)
            replay = loaded.replay()
            self.assertIsInstance(replay, clutterplan.TaskCheck)
            self.assertTrue(replay.agrees)

    def test_without_a_plan_the_report_says_why(self):
        task = clutterplan.plan_task(ROOT / "scenes" / "task_no_plan.yaml")
        self.assertFalse(task.found)
        self.assertIsNone(task.hand_travel)
        self.assertIsNone(task.time_to_first_plan_s)
        self.assertGreater(len(task.explanation.blockers), 0)
        with self.assertRaises(ValueError):
            task.replay()

    def test_ctrl_c_stops_a_long_plan_promptly(self):
        shelf = clutterplan.generate_dense_shelf(25, seed=5)
        timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
        start = time.monotonic()
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                clutterplan.plan_task(shelf, max_actions=8, time_budget_s=600, node_budget=100000,
                                      no_cache=True)
        finally:
            timer.cancel()
        self.assertLess(time.monotonic() - start, 10.0)


class Pushes(unittest.TestCase):
    def test_a_push_gives_trajectories_as_arrays(self):
        push = clutterplan.simulate(PUSH)
        self.assertEqual(push.schema_version, 1)
        box = push.objects[0]
        self.assertIsInstance(box.trajectory, numpy.ndarray)
        self.assertEqual(box.trajectory.shape[1], 4)
        self.assertEqual(box.trajectory[0, 0], 0.0)
        numpy.testing.assert_allclose(box.trajectory[0, 1:], box.initial_pose)
        numpy.testing.assert_allclose(box.trajectory[-1, 1:], box.final_pose)
        self.assertTrue(numpy.all(numpy.diff(box.trajectory[:, 0]) > 0))
        self.assertEqual(as_json(push), app_json("simulate", PUSH))

    def test_a_push_in_a_scene_needs_its_start_and_length(self):
        scene = clutterplan.load_push_file(PUSH).scene
        with self.assertRaises(ValueError):
            clutterplan.simulate(scene)
        short = clutterplan.simulate(scene, (0.0, 0.0, 0.0), 0.05)
        self.assertAlmostEqual(short.hand_travel, 0.05)

    def test_box2d_replays_a_push_with_full_contact(self):
        push = clutterplan.simulate(PUSH, engine="box2d")
        self.assertEqual(push.engine, "box2d")
        self.assertEqual(push.objects[0].trajectory.shape[1], 4)
        with self.assertRaises(clutterplan.UsageError):
            clutterplan.simulate(PUSH, engine="bullet")


class Plugins(unittest.TestCase):
    def test_the_bundled_plugins_are_found_beside_the_module(self):
        found = clutterplan.plugins()
        names = {(p.kind, p.name) for p in found.plugins}
        for expected in [("primitive", "clutter_grasp"), ("primitive", "push_grasp"),
                         ("primitive", "static_grasp"), ("primitive", "push"),
                         ("primitive", "pick_place"), ("checker", "box2d")]:
            self.assertIn(expected, names)
        self.assertEqual(found.search_path[-1].source, "beside the Python module")
        clutter = next(p for p in found.plugins if p.name == "clutter_grasp")
        self.assertTrue(clutter.capabilities.grasps_target)
        app = app_json("plugins")
        self.assertEqual(as_json(found)["plugins"], app["plugins"])
        self.assertEqual(as_json(found)["problems"], app["problems"])


class Records(unittest.TestCase):
    def test_conversion_is_strict_both_ways(self):
        good = {"position": 0.01, "yaw_deg": 10}
        self.assertEqual(_records.from_json(_records.Tolerance, good).yaw_deg, 10.0)
        with self.assertRaises(_records.SchemaMismatch):
            _records.from_json(_records.Tolerance, {**good, "extra": 1})
        with self.assertRaises(_records.SchemaMismatch):
            _records.from_json(_records.Tolerance, {"position": 0.01})
        with self.assertRaises(_records.SchemaMismatch):
            _records.from_json(_records.Tolerance, {"position": "near", "yaw_deg": 1})


if __name__ == "__main__":
    unittest.main()
