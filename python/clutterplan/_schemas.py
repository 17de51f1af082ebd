"""JSON Schemas (draft 2020-12) of the app's JSON documents, derived from the record classes.

The records in _records.py are the one description of each document; the schema files in
docs/schemas/ are written from them by

    PYTHONPATH=build/python python3 -m clutterplan._schemas docs/schemas

and the test suite checks that the files are what this writes and that real outputs of the app
validate against them.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import typing
from pathlib import Path
from typing import Any, Union

from . import _records
from ._records import Pose, Trajectory

# Document kind → (record class, schema_version, the command that prints it).
DOCUMENTS = {
    "plan": (_records.PlanReport, 2, "clutterplan plan SCENE --json"),
    "task": (_records.TaskReport, 2, "clutterplan plan SCENE --task --json"),
    "push": (_records.PushReport, 1, "clutterplan simulate PUSH --json"),
    "check": (_records.GraspCheck, 1, "clutterplan check PLAN --json"),
    "task-check": (_records.TaskCheck, 1, "clutterplan check TASK_PLAN --json"),
    "plugins": (_records.PluginList, 1, "clutterplan plugins --json"),
    "scene": (_records.SceneDescription, 1, "Scene.description in Python (io/scene_json.hpp)"),
}


def _type_schema(kind: Any, definitions: dict[str, Any]) -> dict[str, Any]:
    origin = typing.get_origin(kind)
    if origin is Union:
        (inner,) = [a for a in typing.get_args(kind) if a is not type(None)]
        return {"anyOf": [_type_schema(inner, definitions), {"type": "null"}]}
    if kind is Any:
        return {}
    if kind is Pose:
        return {"$ref": "#/$defs/Pose"}
    if kind is Trajectory:
        return {"type": "array", "items": {"type": "array", "items": {"type": "number"}}}
    if origin is list:
        (item,) = typing.get_args(kind)
        return {"type": "array", "items": _type_schema(item, definitions)}
    if origin is dict:
        _, item = typing.get_args(kind)
        return {"type": "object", "additionalProperties": _type_schema(item, definitions)}
    if dataclasses.is_dataclass(kind):
        _define(kind, definitions)
        return {"$ref": f"#/$defs/{kind.__name__}"}
    simple = {float: "number", int: "integer", bool: "boolean", str: "string"}
    return {"type": simple[kind]}


def _object_schema(cls: type, definitions: dict[str, Any]) -> dict[str, Any]:
    hints = _records._hints(cls)
    fields = dataclasses.fields(cls)
    schema: dict[str, Any] = {"type": "object"}
    doc = (cls.__doc__ or "").strip()
    if doc and not doc.startswith(cls.__name__ + "("):  # not the dataclass's generated signature
        schema["description"] = " ".join(doc.split())
    schema["properties"] = {f.name: _type_schema(hints[f.name], definitions) for f in fields}
    schema["required"] = [f.name for f in fields if f.default is dataclasses.MISSING]
    schema["additionalProperties"] = False
    return schema


def _define(cls: type, definitions: dict[str, Any]) -> None:
    if cls.__name__ in definitions:
        return
    definitions[cls.__name__] = {}  # reserve: records nest but never recurse
    definitions[cls.__name__] = _object_schema(cls, definitions)


def schema(kind: str) -> dict[str, Any]:
    """The JSON Schema of document `kind` (a key of DOCUMENTS)."""
    cls, version, command = DOCUMENTS[kind]
    definitions: dict[str, Any] = {
        "Pose": {"description": "[x, y, yaw_deg]: metres and degrees in the world frame",
                 "type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
    }
    body = _object_schema(cls, definitions)
    body["properties"]["schema_version"] = {"const": version}
    if kind in ("check", "task-check"):  # optional when embedded under "check", present alone
        body["required"] = sorted(set(body["required"]) | {"schema_version"},
                                  key=list(body["properties"]).index)
    out = {"$schema": "https://json-schema.org/draft/2020-12/schema",
           "title": f"{kind}: what `{command}` prints"}
    out.update(body)
    out["$defs"] = dict(sorted(definitions.items()))
    return out


def schema_text(kind: str) -> str:
    return json.dumps(schema(kind), indent=2) + "\n"


def main(arguments: list[str]) -> int:
    if len(arguments) != 1:
        print("usage: python3 -m clutterplan._schemas DIR", file=sys.stderr)
        return 2
    folder = Path(arguments[0])
    folder.mkdir(parents=True, exist_ok=True)
    for kind in DOCUMENTS:
        (folder / f"{kind}.schema.json").write_text(schema_text(kind))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
