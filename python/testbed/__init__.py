"""The SDRE-APF obstacle-avoidance testbed from Python (docs/python.md).

load_scene() reads a scene as the command line does; run() runs it with its own law or a
Python controller and, with out=, writes every output `testbed run` writes; Env steps a run
one control step at a time (gymnasium-shaped); sweep() runs a sweep file with Python
methods beside its own. Errors: SceneError / InputError (bad input), RunError (a failed
run); a RuntimeError that says "internal error" is a bug.
"""
import os
from pathlib import Path

from . import _layout
from ._testbed import (InputError, RunError, Scene, SceneError, __version__,  # noqa: F401
                       obstacle_dtype)
from . import _testbed
from ._sweep import sweep  # noqa: F401

__all__ = ["load_scene", "run", "Env", "Result", "Scene", "sweep", "SceneError", "InputError", "RunError",
           "obstacle_dtype", "__version__"]


def _assets():
    env = os.environ.get("TESTBED_ASSETS")
    if env:
        return env
    return str((Path(__file__).resolve().parent / _layout.ASSETS).resolve())


def load_scene(path_or_text, set=None, unset=None):
    """A scene from a file (a path) or YAML text (a str holding a newline), with `set`
    ({key: value}) and `unset` ([key]) applied in that order, as --set and --unset are.
    Raises SceneError naming the file (or the entry), line, column and key."""
    is_text = isinstance(path_or_text, str) and "\n" in path_or_text
    source = path_or_text if is_text else os.fspath(path_or_text)
    return _testbed._load_scene(source, is_text, dict(set or {}), list(unset or []))


def _with_changes(self, set=None, unset=None):
    """The same scene with more set/unset entries applied after its own (SceneError)."""
    return self._with_changes(dict(set or {}), list(unset or []))


Scene.with_changes = _with_changes


class Result:
    """A run's result: `metrics` (the dict metrics.json holds), `trajectory` (a dict of
    numpy columns named as trajectory.csv's), `out` (its output directory, or None)."""

    def __init__(self, raw):
        self.metrics = raw["metrics"]
        self.trajectory = raw["trajectory"]
        self.out = raw["out"]

    @property
    def ok(self):
        """No numerical failure (the command line's exit 0 rather than 1)."""
        return self.metrics.get("numerical_failure") is None

    def __repr__(self):
        return "<testbed.Result %s collision=%s out=%s>" % (self.metrics["scene"], self.metrics["collision"], self.out)


def run(scene, controller=None, out=None, name=None):
    """Runs `scene` (a Scene, or what load_scene takes) with its own law, or with
    `controller` as the nominal law: a callable (observation) -> (a, omega) or
    (a, omega, {diagnostics}), or a class of them (one instance per run). The scene's
    safety filter, sensing, delay and saturation apply as to any law. With `out`, writes
    what `testbed run` writes there. Returns a Result; raises RunError when the
    controller raises (with its traceback) or returns something else, and nothing is
    written then. `name` is how outputs name the controller (default: module.qualname)."""
    if not isinstance(scene, Scene):
        scene = load_scene(scene)
    return Result(_testbed._run(scene, controller, None if out is None else os.fspath(out), name, _assets()))


class Env:
    """A run stepped one control step at a time (docs/python.md):
    reset(seed=None) -> (observation, info); step((a, omega)) -> (observation, 0.0,
    terminated, truncated, info); result() -> Result. With `out`, each run writes what
    `testbed run` writes there when it ends."""

    def __init__(self, scene, out=None, name="testbed.Env"):
        if not isinstance(scene, Scene):
            scene = load_scene(scene)
        self.scene = scene
        self._env = _testbed._Env(scene, None if out is None else os.fspath(out), name, _assets())
        # The native methods themselves: a step is called thousands of times per run.
        self.reset = self._env.reset
        self.step = self._env.step

    def result(self):
        return Result(self._env.result())
