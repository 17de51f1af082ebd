"""Typed results: one frozen dataclass per JSON object the app prints, with the same field names.

The C++ core writes the same JSON as `clutterplan ... --json` (docs/cli.md); `from_json` turns it
into these classes, strictly: a key without a field, or a field without its key, raises
`SchemaMismatch`, so the classes cannot drift from the JSON unnoticed (tests/python checks every
document kind). Poses are `Pose(x, y, yaw_deg)` in the world frame; trajectories are NumPy arrays.
"""

from __future__ import annotations

import dataclasses
import sys
import typing
from dataclasses import dataclass
from typing import Any, NamedTuple, Optional, Union


class SchemaMismatch(TypeError):
    """The JSON and the record classes disagree (a bug: report it)."""


class Pose(NamedTuple):
    """A planar pose: position [m] and yaw [deg], as `[x, y, yaw_deg]` in files and JSON."""

    x: float
    y: float
    yaw_deg: float


class Trajectory:
    """Marker type: a list of equal-length rows, converted to a float NumPy array."""


# --- plan (schema 2) --------------------------------------------------------------------------


@dataclass(frozen=True)
class PredictionCounts:
    count: int
    engine_fallbacks: int
    fallback_share: float
    bounded: Optional[int] = None  # single plans only
    refined: Optional[int] = None
    fallback_reasons: Optional[dict[str, int]] = None


@dataclass(frozen=True)
class Grasp:
    approach_deg: float
    lateral_offset: float
    start_pose: Pose
    close_pose: Pose
    push_distance: float


@dataclass(frozen=True)
class PredictedOutcome:
    name: str
    pressure: str
    final_pose: Pose
    moved: bool
    initial_pose: Optional[Pose] = None  # absent in a task plan's predicted_final


@dataclass(frozen=True)
class Evaluation:
    approach_deg: float
    lateral_offset: float
    feasible: bool
    reason_code: str
    reason: str
    grasp: Optional[Grasp]
    predicted: list[PredictedOutcome]


@dataclass(frozen=True)
class Tolerance:
    position: float
    yaw_deg: float


@dataclass(frozen=True)
class ObjectCheck:
    name: str
    pressure: str
    predicted_final: Pose
    simulated_final: Pose
    position_error: float
    yaw_error_deg: float
    yaw_checked: bool
    predicted_moved: bool
    simulated_moved: bool


@dataclass(frozen=True)
class Touch:
    object: str
    other: str
    hand_travel: float
    while_closing: bool


@dataclass(frozen=True)
class PressureCheck:
    engine: str
    pressure: str
    object_pressures: dict[str, str]
    target_grasped: bool
    agrees: bool
    contacts: list[list[str]]
    first_touch: list[Touch]
    objects: list[ObjectCheck]
    disagreements: list[str]
    steps: int


@dataclass(frozen=True)
class PerturbedReplay:
    success: bool
    failure: str
    redraws: int
    poses: list[Pose]
    pressures: list[str]


@dataclass(frozen=True)
class Perturbed:
    draws: int
    seed: int
    succeeded: int
    replays: list[PerturbedReplay]


@dataclass(frozen=True)
class GraspCheck:
    """A Box2D (or other checker's) replay of one grasp: `check --json`, `plan --check`."""

    engine: str
    target_grasped: bool
    agrees: bool
    tolerance: Tolerance
    contacts: list[list[str]]
    objects: list[ObjectCheck]
    pressures: list[PressureCheck]
    schema_version: Optional[int] = None  # standalone reports only
    perturbed: Optional[Perturbed] = None


@dataclass(frozen=True)
class PlanReport:
    """`plan --json`: one primitive's search, its chosen grasp and what it predicts."""

    schema_version: int
    status: str
    primitive: str
    scene: str
    uncertainty_samples: int
    grasps_evaluated: int
    grasps_feasible: int
    candidates: int
    time_to_first_s: Optional[float]
    time_per_evaluation_s: float
    predictions: PredictionCounts
    grasp: Optional[Grasp]
    predicted: list[PredictedOutcome]
    rejections: dict[str, int]
    evaluations: Optional[list[Evaluation]] = None
    check: Optional[GraspCheck] = None


# --- task plans (schema 2) --------------------------------------------------------------------


@dataclass(frozen=True)
class Move:
    """An object a task step moves, under one pressure distribution."""

    name: str
    pressure: str
    initial_pose: Pose
    final_pose: Pose


@dataclass(frozen=True)
class TaskStep:
    primitive: str
    object: str
    approach_deg: float
    lateral_offset: float
    transit: list[Pose]
    start_pose: Pose
    push_distance: float
    back_out: float
    moves: list[Move]
    place_pose: Optional[Pose] = None  # pick_place only
    place_hand_pose: Optional[Pose] = None
    carry: Optional[list[Pose]] = None


@dataclass(frozen=True)
class HandCommand:
    command: str
    pose: Optional[Pose] = None


@dataclass(frozen=True)
class Tried:
    evaluated: int
    feasible: int
    no_transit: int
    rejections: dict[str, int]
    example: str


@dataclass(frozen=True)
class Blocker:
    object: str
    grasps_blocked: int
    tried: dict[str, Tried]


@dataclass(frozen=True)
class TaskExplanation:
    summary: str
    grasp_candidates: int
    grasp_rejections: dict[str, int]
    blockers: list[Blocker]
    best_partial: list[TaskStep]
    best_partial_grasps_blocked: int


@dataclass(frozen=True)
class TaskReplay:
    object_pressures: list[str]
    agrees: bool
    target_grasped: bool
    disagreements: list[str]


@dataclass(frozen=True)
class TaskCheck:
    """Every replay of a whole task plan: under `check` in `plan --task --check`, or alone."""

    engine: str
    agrees: bool
    position_tolerance: float
    yaw_tolerance_deg: float
    replays: list[TaskReplay]
    schema_version: Optional[int] = None  # standalone reports only
    mode: Optional[str] = None


@dataclass(frozen=True)
class TaskReport:
    """`plan --task --json`: a sequence of actions that ends with the target grasped, or why not."""

    schema_version: int
    status: str
    mode: str
    scene: str
    uncertainty_samples: int
    steps: list[TaskStep]
    actions: int
    hand_travel: Optional[float]
    trajectory: list[HandCommand]
    predicted_final: list[PredictedOutcome]
    planning_time_s: float
    time_to_first_plan_s: Optional[float]
    nodes_expanded: int
    evaluations: int
    terminated: bool
    predictions: PredictionCounts
    explanation: Optional[TaskExplanation]
    check: Optional[TaskCheck] = None


# --- pushes (schema 1) ------------------------------------------------------------------------


@dataclass(frozen=True)
class PushedObject:
    name: str
    pressure: str
    initial_pose: Pose
    final_pose: Pose
    moved: bool
    graspable_at: Optional[float]
    trajectory: Trajectory  # NumPy array, one row [s, x, y, yaw_deg] per sample


@dataclass(frozen=True)
class Collision:
    object: str
    other: str
    pressure: str
    hand_travel: float


@dataclass(frozen=True)
class PushReport:
    """`simulate --json`: one linear push, every object under every pressure distribution."""

    schema_version: int
    engine: str
    source: str
    hand_travel: float
    objects: list[PushedObject]
    graspable_at: Optional[float]
    collisions: list[Collision]


# --- plugins (schema 1) -----------------------------------------------------------------------


@dataclass(frozen=True)
class Parameter:
    name: str
    type: str
    default: Any
    min: Optional[float]
    max: Optional[float]
    description: str


@dataclass(frozen=True)
class Capabilities:
    acts_on: str
    moves_target: bool
    moves_others: bool
    grasps_target: bool
    places_object: bool


@dataclass(frozen=True)
class Plugin:
    kind: str
    name: str
    description: str
    file: Optional[str]
    built_in: bool
    framework_version: str
    parameters: list[Parameter]
    capabilities: Optional[Capabilities] = None  # primitives only


@dataclass(frozen=True)
class PluginProblem:
    file: str
    plugin: str
    message: str


@dataclass(frozen=True)
class SearchEntry:
    path: str
    source: str


@dataclass(frozen=True)
class PluginList:
    """`plugins --json`: what the search path provides, and what failed to load."""

    schema_version: int
    plugins: list[Plugin]
    problems: list[PluginProblem]
    search_path: list[SearchEntry]


# --- scenes (schema 1) ------------------------------------------------------------------------


@dataclass(frozen=True)
class Shape:
    type: str  # "box", "circle" or "polygon"
    size: Optional[list[float]] = None  # box: full extents [x, y]
    radius: Optional[float] = None  # circle
    vertices: Optional[list[list[float]]] = None  # polygon, counter-clockwise


@dataclass(frozen=True)
class Uncertainty:
    sigma_x: float
    sigma_y: float
    sigma_yaw_deg: float


@dataclass(frozen=True)
class SceneObject:
    name: str
    shape: Shape
    pose: Pose
    target: bool
    uncertainty: Optional[Uncertainty]
    friction: Optional[float]


@dataclass(frozen=True)
class Obstacle:
    name: str
    shape: Shape
    pose: Pose


@dataclass(frozen=True)
class PlannerSettings:
    primitive: str
    uncertainty_samples: int
    seed: int
    task_primitives: list[str]


@dataclass(frozen=True)
class SceneDescription:
    schema_version: int
    name: str
    target: str
    hand: str
    objects: list[SceneObject]
    obstacles: list[Obstacle]
    planner: PlannerSettings


# --- conversion -------------------------------------------------------------------------------

_hints_cache: dict[type, dict[str, Any]] = {}


def _hints(cls: type) -> dict[str, Any]:
    if cls not in _hints_cache:
        _hints_cache[cls] = typing.get_type_hints(cls, vars(sys.modules[__name__]))
    return _hints_cache[cls]


def _convert(kind: Any, value: Any, path: str) -> Any:
    origin = typing.get_origin(kind)
    if origin is Union:  # Optional[X]
        if value is None:
            return None
        (inner,) = [a for a in typing.get_args(kind) if a is not type(None)]
        return _convert(inner, value, path)
    if kind is Any:
        return value
    if kind is Trajectory:
        import numpy  # only pushes need it

        return numpy.asarray(value, dtype=float).reshape(len(value), -1)
    if kind is Pose:
        if not isinstance(value, list) or len(value) != 3:
            raise SchemaMismatch(f"{path}: expected [x, y, yaw_deg], got {value!r}")
        return Pose(*(float(v) for v in value))
    if origin is list:
        if not isinstance(value, list):
            raise SchemaMismatch(f"{path}: expected a list, got {value!r}")
        (item,) = typing.get_args(kind)
        return [_convert(item, v, f"{path}[{i}]") for i, v in enumerate(value)]
    if origin is dict:
        if not isinstance(value, dict):
            raise SchemaMismatch(f"{path}: expected an object, got {value!r}")
        _, item = typing.get_args(kind)
        return {k: _convert(item, v, f"{path}.{k}") for k, v in value.items()}
    if dataclasses.is_dataclass(kind):
        return from_json(kind, value, path)
    if kind is float and isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if kind in (int, str, bool) and type(value) is kind:
        return value
    raise SchemaMismatch(f"{path}: expected {getattr(kind, '__name__', kind)}, got {value!r}")


def from_json(cls: type, value: Any, path: str = "$") -> Any:
    """An instance of dataclass `cls` from a parsed JSON object, strictly (see the module doc)."""
    if not isinstance(value, dict):
        raise SchemaMismatch(f"{path}: expected an object for {cls.__name__}, got {value!r}")
    hints = _hints(cls)
    unknown = sorted(set(value) - set(hints))
    if unknown:
        raise SchemaMismatch(f"{path}: {cls.__name__} has no field for key(s) {unknown}")
    arguments = {}
    for f in dataclasses.fields(cls):
        if f.name in value:
            arguments[f.name] = _convert(hints[f.name], value[f.name], f"{path}.{f.name}")
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise SchemaMismatch(f"{path}: key '{f.name}' of {cls.__name__} is missing")
    return cls(**arguments)


__all__ = [name for name, value in dict(globals()).items()
           if isinstance(value, type) and value.__module__ == __name__]
