"""clutterplan from Python: load scenes, plan grasps through clutter, predict pushes, check plans.

    import clutterplan
    scene = clutterplan.load_scene("scenes/shelf.yaml")
    plan = clutterplan.plan(scene)
    print(plan.grasp.start_pose, plan.grasp.push_distance)
    print(clutterplan.check(plan).agrees)

Every result is a frozen dataclass with the fields of the app's JSON for the same command
(docs/cli.md); docs/python.md lists them. Errors in files raise `SceneError`, which carries every
located diagnostic; naming a plugin that is not loaded raises `UsageError`. Poses are
`Pose(x, y, yaw_deg)`: metres and degrees in the world frame, as in scene files.
"""

from __future__ import annotations

import dataclasses
import json
import os
from typing import Optional, Sequence, Union

from . import _core
from ._records import (Blocker, Capabilities, Collision, Evaluation, Grasp, GraspCheck,
                       HandCommand, Move, ObjectCheck, Obstacle, Parameter, Perturbed, PerturbedReplay,
                       PlannerSettings, PlanReport, Plugin, PluginList, PluginProblem, Pose,
                       PredictedOutcome, PredictionCounts, PressureCheck, PushedObject,
                       PushReport, SceneDescription, SceneObject, SchemaMismatch, SearchEntry,
                       Shape, TaskCheck, TaskExplanation, TaskReplay, TaskReport, TaskStep,
                       Tolerance, Touch, Tried, Uncertainty, from_json)

# plan() and plan_task() results have a `check` field (the JSON's), so their method is replay().

__version__: str = _core.__version__

PathLike = Union[str, "os.PathLike[str]"]


# --- errors -----------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Diagnostic:
    """One located message about an input file; line and column are 1-based, 0 when unknown."""

    severity: str  # "error" or "warning"
    file: str
    line: int
    column: int
    path: str  # key path, e.g. "objects[2].pose"; empty for the whole file
    message: str

    def __str__(self) -> str:
        where = self.file
        if self.line > 0:
            where += f":{self.line}:{self.column}" if self.column > 0 else f":{self.line}"
        key = f"{self.path}: " if self.path else ""
        return f"{where}: {self.severity}: {key}{self.message}"


def _diagnostics(raw) -> list[Diagnostic]:
    return [Diagnostic(*item) for item in raw]


class Error(Exception):
    """Base of clutterplan's exceptions."""


class _Located(Error, ValueError):
    def __init__(self, diagnostics: Sequence[Diagnostic]):
        self.diagnostics: list[Diagnostic] = list(diagnostics)
        super().__init__("\n".join(str(d) for d in self.errors) or "invalid input")

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity == "error"]

    def _first(self, name: str):
        errors = self.errors or self.diagnostics
        return getattr(errors[0], name) if errors else None

    file = property(lambda self: self._first("file"), doc="The first error's file.")
    line = property(lambda self: self._first("line"), doc="The first error's line (1-based).")
    column = property(lambda self: self._first("column"), doc="The first error's column.")
    path = property(lambda self: self._first("path"), doc="The first error's key path.")
    message = property(lambda self: self._first("message"), doc="The first error's message.")


class SceneError(_Located):
    """A scene, push or plan file (or a scene's planner.params) has errors: `diagnostics` holds
    every one, located; `file`, `line`, `column`, `path` and `message` are the first error's."""


class UsageError(_Located):
    """A call named a plugin that is not loaded (the app's exit code 2); `diagnostics` says what
    is available and why a library that would have provided it did not load."""


def _raise_refusal(refusal) -> list[Diagnostic]:
    kind, raw = refusal
    diagnostics = _diagnostics(raw)
    if kind == "usage":
        raise UsageError(diagnostics)
    if kind:
        raise SceneError(diagnostics)
    return diagnostics


# --- scenes -----------------------------------------------------------------------------------


class Scene:
    """A loaded scene (immutable). `description` has the scene's contents as a typed record."""

    def __init__(self, handle, warnings: Sequence[Diagnostic] = ()):
        self._handle = handle
        self.warnings: list[Diagnostic] = list(warnings)
        self._description: Optional[SceneDescription] = None

    @property
    def description(self) -> SceneDescription:
        if self._description is None:
            self._description = from_json(SceneDescription, json.loads(self._handle.to_json()))
        return self._description

    @property
    def file(self) -> str:
        return self._handle.file

    name = property(lambda self: self.description.name)
    target = property(lambda self: self.description.target, doc="The target's name.")
    objects = property(lambda self: self.description.objects)
    obstacles = property(lambda self: self.description.obstacles)

    def object(self, name: str) -> SceneObject:
        for o in self.objects:
            if o.name == name:
                return o
        raise KeyError(name)

    def to_yaml(self) -> str:
        """The scene as a scene file that loads back to the same scene."""
        return self._handle.to_yaml()

    def save(self, path: PathLike) -> None:
        """Writes to_yaml() to `path` atomically."""
        self._handle.save(os.fspath(path))

    def __repr__(self) -> str:
        return (f"<clutterplan.Scene '{self.name}': {len(self.objects)} objects, target "
                f"'{self.target}', {len(self.obstacles)} obstacles>")


def _loaded_scene(result) -> Scene:
    handle, raw = result
    diagnostics = _diagnostics(raw)
    if handle is None:
        raise SceneError(diagnostics)
    return Scene(handle, [d for d in diagnostics if d.severity == "warning"])


def load_scene(path: PathLike) -> Scene:
    """Loads a scene file (docs/scene-format.md); raises SceneError with every problem."""
    return _loaded_scene(_core.load_scene(os.fspath(path)))


def load_scene_string(text: str, name: str = "<string>") -> Scene:
    """Loads a scene from YAML text; `name` stands for the file in diagnostics."""
    return _loaded_scene(_core.load_scene_string(text, name))


def validate(path: PathLike) -> list[Diagnostic]:
    """Every diagnostic of loading `path`, errors and warnings; empty for a clean scene."""
    _, raw = _core.load_scene(os.fspath(path))
    return _diagnostics(raw)


def _scene(scene: Union[Scene, PathLike]) -> Scene:
    return scene if isinstance(scene, Scene) else load_scene(scene)


@dataclasses.dataclass(frozen=True)
class PushFile:
    """A push file: a scene and where the hand starts and how far it pushes along its +x."""

    scene: Scene
    start_pose: Pose
    distance: float
    stop_when_graspable: bool


def _loaded_push(result) -> PushFile:
    handle, push, raw = result
    diagnostics = _diagnostics(raw)
    if handle is None:
        raise SceneError(diagnostics)
    start, distance, stop = push
    warnings = [d for d in diagnostics if d.severity == "warning"]
    return PushFile(Scene(handle, warnings), Pose(*start), distance, stop)


def load_push_file(path: PathLike) -> PushFile:
    """Loads a push file (a scene plus `push:`); raises SceneError with every problem."""
    return _loaded_push(_core.load_push_file(os.fspath(path)))


def generate_scene(objects: int = 6, *, seed: int = 1, area: tuple[float, float] = (0.4, 0.5),
                   shelf: bool = False,
                   uncertainty: Optional[tuple[float, float, float]] = None,
                   uncertainty_samples: int = 0) -> Scene:
    """A random scene as the paper's Section III draws them (docs/scene-generator.md): household
    objects in an `area` [m] rectangle, one the target; a `shelf` adds walls. `uncertainty` is
    (sigma_x [m], sigma_y [m], sigma_yaw [deg]) for every object."""
    return Scene(_core.generate_scene(objects, seed, area[0], area[1], shelf,
                                      list(uncertainty) if uncertainty else None,
                                      uncertainty_samples))


def generate_dense_shelf(cylinders: int = 10, *, seed: int = 1, radius: float = 0.03,
                         width: float = 0.59, depth: float = 0.60) -> Scene:
    """A dense shelf (`bench --task`): cylinders in a walled shelf, the target at the back."""
    return Scene(_core.generate_dense_shelf(cylinders, seed, radius, width, depth))


# --- plans ------------------------------------------------------------------------------------


class _Executable:
    """What a plan made here or read from a file can do: be replayed and saved. (The method is
    `replay`, not `check`: results have a `check` field, the JSON's.)"""

    _handle = None

    def replay(self, *, checker: str = "box2d", position_tolerance: float = 0.01,
              yaw_tolerance_deg: float = 10.0, perturb: int = 0, perturb_seed: int = 1,
              plugin_path: Sequence[PathLike] = ()) -> Union[GraspCheck, TaskCheck]:
        """Replays the plan with a cross-checker (`clutterplan check`): a GraspCheck for one
        action, a TaskCheck for a task plan. `perturb` K adds K replays on true poses drawn from
        the objects' uncertainty (single grasps only)."""
        if self._handle is None:
            raise ValueError("there is no plan to check (none was found)")
        text, refusal = self._handle.check(checker, position_tolerance, yaw_tolerance_deg,
                                           perturb, perturb_seed,
                                           [os.fspath(p) for p in plugin_path], self._file)
        _raise_refusal(refusal)
        kind = TaskCheck if self._handle.is_task else GraspCheck
        return from_json(kind, json.loads(text))

    def to_yaml(self) -> str:
        """The plan file (`plan --out`, or `plan --task --out`) that `check` reads back."""
        if self._handle is None:
            raise ValueError("there is no plan to write (none was found)")
        return self._handle.to_yaml()

    def save(self, path: PathLike) -> None:
        """Writes to_yaml() to `path` atomically."""
        if self._handle is None:
            raise ValueError("there is no plan to write (none was found)")
        self._handle.save(os.fspath(path))

    _file = "plan"


@dataclasses.dataclass(frozen=True)
class PlanResult(PlanReport, _Executable):
    """`plan()`'s result: the fields of `plan --json` (PlanReport), plus replay() and save()."""

    @property
    def found(self) -> bool:
        return self.status == "found"


@dataclasses.dataclass(frozen=True)
class TaskResult(TaskReport, _Executable):
    """`plan_task()`'s result: the fields of `plan --task --json` (TaskReport), plus replay() and
    save()."""

    @property
    def found(self) -> bool:
        return self.status == "found"


class PlanFile(_Executable):
    """A plan file or task-plan file read back (`load_plan`)."""

    def __init__(self, handle, path: str):
        self._handle = handle
        self._file = path
        self.scene = Scene(handle.scene())
        self.is_task: bool = handle.is_task

    def __repr__(self) -> str:
        kind = "task plan" if self.is_task else "plan"
        return f"<clutterplan.PlanFile {kind} of '{self.scene.name}' from {self._file}>"


def load_plan(path: PathLike) -> PlanFile:
    """Reads a plan file (`plan --out`) or task-plan file (`plan --task --out`)."""
    path = os.fspath(path)
    handle, raw = _core.load_plan_file(path)
    if handle is None:
        raise SceneError(_diagnostics(raw))
    return PlanFile(handle, path)


def _attach(result, handle, warnings, file: str):
    object.__setattr__(result, "_handle", handle)
    object.__setattr__(result, "_file", file)
    object.__setattr__(result, "warnings", warnings)
    return result


def _plan(scene, primitive, task, max_actions, time_budget_s, node_budget, evaluate_all,
          threads, seed, check, checker, position_tolerance, yaw_tolerance_deg, cache, no_cache,
          plugin_path):
    scene = _scene(scene)
    if threads is not None and not 1 <= threads <= 256:
        raise ValueError(f"threads must be 1 to 256 (or None: every hardware thread), got {threads}")
    text, handle, refusal = _core.plan(
        scene._handle, primitive or "", task, max_actions, time_budget_s, node_budget,
        evaluate_all, threads or 0, seed, checker if check else "", position_tolerance,
        yaw_tolerance_deg, os.fspath(cache) if cache else "", no_cache,
        [os.fspath(p) for p in plugin_path])
    warnings = _raise_refusal(refusal)
    kind = TaskResult if task else PlanResult
    return _attach(from_json(kind, json.loads(text)), handle, warnings, scene.file)


def plan(scene: Union[Scene, PathLike], primitive: Optional[str] = None, *,
         evaluate_all: bool = False, threads: Optional[int] = None, seed: Optional[int] = None,
         check: bool = False, checker: str = "box2d", position_tolerance: float = 0.01,
         yaw_tolerance_deg: float = 10.0, cache: Optional[PathLike] = None,
         no_cache: bool = False, plugin_path: Sequence[PathLike] = ()) -> PlanResult:
    """Plans one grasp (`clutterplan plan`) with `primitive` (default: the scene's
    planner.primitive). `evaluate_all` evaluates every candidate (`evaluations`, each feasible
    one with its grasp); `threads` defaults to every hardware thread (the plan does not depend
    on it); `check` replays the plan in Box2D (`check` field). Predictions come
    from the push database in `cache` (default: the user's cache), or the engine with
    `no_cache`. Raises SceneError for a bad planner.params value, UsageError for an unknown
    primitive or checker. Ctrl-C stops it (KeyboardInterrupt)."""
    return _plan(scene, primitive, False, None, None, 200, evaluate_all, threads, seed, check,
                 checker, position_tolerance, yaw_tolerance_deg, cache, no_cache, plugin_path)


def plan_task(scene: Union[Scene, PathLike], *, max_actions: Optional[int] = None,
              time_budget_s: Optional[float] = None, node_budget: int = 200,
              threads: Optional[int] = None,
              seed: Optional[int] = None, check: bool = False, checker: str = "box2d",
              position_tolerance: float = 0.01, yaw_tolerance_deg: float = 10.0,
              cache: Optional[PathLike] = None, no_cache: bool = False,
              plugin_path: Sequence[PathLike] = ()) -> TaskResult:
    """Plans a sequence of actions that ends with the target grasped (`clutterplan plan --task`,
    docs/task-planner.md) with the primitives of the scene's planner.task.primitives."""
    return _plan(scene, None, True, max_actions, time_budget_s, node_budget, False, threads, seed,
                 check, checker, position_tolerance, yaw_tolerance_deg, cache, no_cache,
                 plugin_path)


def check(plan: Union[PlanResult, TaskResult, PlanFile, PathLike], **options
          ) -> Union[GraspCheck, TaskCheck]:
    """Replays a plan with a cross-checker (`clutterplan check`): a result of plan() or
    plan_task(), a PlanFile, or the path of a plan file. Options as for replay()."""
    if not isinstance(plan, _Executable):
        plan = load_plan(plan)
    return plan.replay(**options)


# --- pushes -----------------------------------------------------------------------------------


def simulate(push: Union[PushFile, Scene, PathLike], start_pose: Optional[Sequence[float]] = None,
             distance: Optional[float] = None, *, stop_when_graspable: Optional[bool] = None,
             step: float = 1e-3, engine: str = "quasistatic", cache: Optional[PathLike] = None,
             no_cache: bool = False, plugin_path: Sequence[PathLike] = ()) -> PushReport:
    """Predicts a linear push (`clutterplan simulate`): the hand starts at `start_pose` (x, y,
    yaw_deg) and moves `distance` [m] along its +x. `push` is a push file (path or PushFile),
    whose values the arguments override, or a Scene (then start_pose and distance are needed).
    Each object's `trajectory` is a NumPy array of rows [s, x, y, yaw_deg]. `engine` "box2d"
    replays it with full contact instead."""
    if isinstance(push, PushFile):
        loaded = push
    elif isinstance(push, Scene):
        loaded = None
        scene = push
    else:
        loaded = load_push_file(push)
    if loaded is not None:
        scene = loaded.scene
        start_pose = loaded.start_pose if start_pose is None else start_pose
        distance = loaded.distance if distance is None else distance
        if stop_when_graspable is None:
            stop_when_graspable = loaded.stop_when_graspable
    if start_pose is None or distance is None:
        raise ValueError("a scene needs start_pose and distance (a push file has them)")
    text, refusal = _core.simulate(scene._handle, [float(v) for v in start_pose], float(distance),
                                   bool(stop_when_graspable), step, engine,
                                   os.fspath(cache) if cache else "", no_cache,
                                   [os.fspath(p) for p in plugin_path])
    _raise_refusal(refusal)
    return from_json(PushReport, json.loads(text))


# --- plugins ----------------------------------------------------------------------------------


def plugins(plugin_path: Sequence[PathLike] = ()) -> PluginList:
    """The plugins found (`clutterplan plugins --json`): `plugin_path` first, then
    $CLUTTERPLAN_PLUGIN_PATH, then the plugins bundled with this module."""
    return from_json(PluginList, json.loads(_core.plugins([os.fspath(p) for p in plugin_path])))


__all__ = [
    "Blocker", "Capabilities", "Collision", "Diagnostic", "Error", "Evaluation", "Grasp",
    "GraspCheck", "HandCommand", "Move", "ObjectCheck", "Obstacle", "Parameter", "Perturbed",
    "PerturbedReplay", "PlanFile", "PlanReport", "PlanResult", "PlannerSettings", "Plugin",
    "PluginList", "PluginProblem", "Pose", "PredictedOutcome", "PredictionCounts",
    "PressureCheck", "PushFile", "PushReport", "PushedObject", "Scene", "SceneDescription",
    "SceneError", "SceneObject", "SchemaMismatch", "SearchEntry", "Shape", "TaskCheck",
    "TaskExplanation", "TaskReplay", "TaskReport", "TaskResult", "TaskStep", "Tolerance",
    "Touch", "Tried", "Uncertainty", "UsageError", "check", "generate_dense_shelf",
    "generate_scene", "load_plan", "load_push_file", "load_scene", "load_scene_string",
    "plan", "plan_task", "plugins", "simulate", "validate",
]
