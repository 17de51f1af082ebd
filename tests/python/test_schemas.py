"""docs/schemas/: one JSON Schema per document kind, written from the record classes, that real
outputs of the app validate against."""

import json
import os
import subprocess
import tempfile
import unittest
from pathlib import Path

import clutterplan
from clutterplan import _schemas

try:
    import jsonschema
except ImportError:  # Debian's python3-jsonschema; bootstrap.sh installs it
    jsonschema = None

ROOT = Path(os.environ.get("CLUTTERPLAN_SOURCE_ROOT", Path(__file__).resolve().parents[2]))
APP = os.environ.get("CLUTTERPLAN_APP")
SCHEMAS = ROOT / "docs" / "schemas"


def scene(name):
    return str(ROOT / "scenes" / name)


def app_json(*arguments):
    run = subprocess.run([APP, "-q", *arguments, "--json"], capture_output=True, text=True,
                         check=False)
    if run.returncode not in (0, 4, 5):
        raise AssertionError(f"{arguments}: exit {run.returncode}\n{run.stderr}")
    return json.loads(run.stdout)


class Schemas(unittest.TestCase):
    def test_the_files_are_what_the_records_give(self):
        for kind in _schemas.DOCUMENTS:
            path = SCHEMAS / f"{kind}.schema.json"
            self.assertTrue(path.exists(), f"{path} is missing: run python3 -m clutterplan._schemas docs/schemas")
            self.assertEqual(path.read_text(), _schemas.schema_text(kind),
                             f"{path} is stale: run python3 -m clutterplan._schemas docs/schemas")

    @unittest.skipIf(jsonschema is None or not APP, "needs python3-jsonschema and the app")
    def test_real_outputs_validate(self):
        with tempfile.TemporaryDirectory() as folder:
            plan_file = str(Path(folder) / "plan.yaml")
            task_file = str(Path(folder) / "task.yaml")
            uncertain_file = str(Path(folder) / "uncertain.yaml")
            app_json("plan", scene("shelf.yaml"), "--out", plan_file)
            app_json("plan", scene("task_pick_place.yaml"), "--task", "--out", task_file)
            uncertain = clutterplan.generate_scene(6, seed=2, uncertainty=(0.002, 0.002, 2),
                                                   uncertainty_samples=3)
            uncertain_plan = clutterplan.plan(uncertain)
            self.assertTrue(uncertain_plan.found)
            uncertain_plan.save(uncertain_file)
            documents = [
                ("plan", app_json("plan", scene("shelf.yaml"))),
                ("plan", app_json("plan", scene("shelf.yaml"), "--all", "--check")),
                ("plan", app_json("plan", scene("task_fig12b_no_room_behind.yaml"))),  # none
                ("task", app_json("plan", scene("task_fig12b_no_room_behind.yaml"), "--task",
                                  "--check")),
                ("task", app_json("plan", scene("task_pick_place.yaml"), "--task")),
                ("task", app_json("plan", scene("task_no_plan.yaml"), "--task")),
                ("push", app_json("simulate", scene("pushes/box_off_centre.yaml"))),
                ("push", app_json("simulate", scene("pushes/shelf_grasp.yaml"), "--engine",
                                  "box2d")),
                ("check", app_json("check", plan_file)),
                ("check", app_json("check", uncertain_file, "--perturb", "3")),
                ("task-check", app_json("check", task_file)),
                ("plugins", app_json("plugins")),
                ("scene", json.loads(clutterplan.load_scene(scene("shelf.yaml"))._handle.to_json())),
                ("scene", json.loads(uncertain._handle.to_json())),
            ]
        seen = set()
        for kind, document in documents:
            with self.subTest(kind=kind):
                schema = json.loads((SCHEMAS / f"{kind}.schema.json").read_text())
                jsonschema.Draft202012Validator(schema).validate(document)
                seen.add(kind)
        self.assertEqual(seen, set(_schemas.DOCUMENTS))
        self.assertIn("perturbed", documents[9][1])

    @unittest.skipIf(jsonschema is None, "needs python3-jsonschema")
    def test_a_document_with_an_unknown_key_does_not_validate(self):
        schema = json.loads((SCHEMAS / "push.schema.json").read_text())
        document = {"schema_version": 1, "engine": "quasistatic", "source": "pushdb",
                    "hand_travel": 0.1, "objects": [], "graspable_at": None, "collisions": []}
        jsonschema.Draft202012Validator(schema).validate(document)
        for broken in ({**document, "at": 0.1}, {**document, "schema_version": 0},
                       {k: v for k, v in document.items() if k != "source"}):
            with self.assertRaises(jsonschema.ValidationError):
                jsonschema.Draft202012Validator(schema).validate(broken)


if __name__ == "__main__":
    unittest.main()
