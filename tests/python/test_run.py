"""testbed.run: the scene's own law gives the command line's bytes; a Python law sees the
observation and gets everything a built-in law gets; its errors fail the run with the
traceback and leave nothing written; the example plug-in's law in Python gives its
trajectory.csv byte for byte."""
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

import testbed
from paths import SCENES, SOURCE, cli, same_tree
from pure_pursuit_law import PurePursuit

CROSSING = SCENES / "regression" / "crossing-cbf.yaml"


def test_the_scenes_own_law_writes_the_command_lines_bytes(tmp_path):
    for scene in [CROSSING, SCENES / "paper" / "fixed-near-goal-ppf.yaml"]:
        ran = cli("run", scene, "--quiet", "--out", tmp_path / "cli")
        assert ran.returncode == 0, ran.stderr
        result = testbed.run(testbed.load_scene(scene), out=tmp_path / "py")
        assert same_tree(tmp_path / "cli", tmp_path / "py") == []
        metrics = json.loads((tmp_path / "cli" / "metrics.json").read_text())
        assert result.metrics == metrics
        header = (tmp_path / "cli" / "trajectory.csv").read_text().splitlines()[0].split(",")
        assert list(result.trajectory) == header
        # One row per control step, then the run's end at t = duration with NaN inputs.
        assert len(result.trajectory["t"]) == metrics["control_steps"] + 1
        assert result.trajectory["t"][-1] == metrics["simulated_time"]
        assert math.isnan(result.trajectory["a_cmd"][-1]) and not math.isnan(result.trajectory["a_cmd"][-2])


def test_a_python_law_sees_the_observation_each_control_step():
    seen = []

    def law(obs):
        seen.append(obs)
        return 0.5, 0.0

    result = testbed.run(testbed.load_scene(CROSSING, set={"duration": 1.0}, unset=["expect"]), controller=law)
    assert len(seen) == result.metrics["control_steps"] == 100
    first = seen[0]
    assert first["state"].shape == (5,) and first["goal"].tolist() == [6.0, 0.0, 0.1]
    assert first["time"] == 0.0 and first["control_period"] == 0.01
    assert set(first["limits"]) == {"max_accel", "max_steer_rate", "max_speed", "max_steer"}
    obstacles = first["obstacles"]
    assert obstacles.dtype == testbed.obstacle_dtype and len(obstacles) == 1
    assert obstacles["centre"][0].tolist() == [3.0, -1.5] and obstacles["velocity"][0].tolist() == [0.0, 0.5]
    assert obstacles["footprint"]["kind"][0] == 0 and obstacles["seen"][0]
    assert seen[-1]["time"] == pytest.approx(0.99)
    # The scene's CBF filter wraps the Python law as it wraps a built-in one.
    assert result.metrics["controller"] == "python" and result.metrics["callable"].endswith("law")
    assert result.metrics["safety_filter"]["type"] == "cbf" and len(result.trajectory["cbf_rows"]) == 101


def test_a_class_is_instantiated_per_run_and_diagnostics_are_columns(tmp_path):
    class Counting:
        diagnostics = ("count",)
        made = 0

        def __init__(self):
            Counting.made += 1
            self.n = 0

        def __call__(self, obs):
            self.n += 1
            return 0.0, 0.0, {"count": self.n}

    scene = testbed.load_scene(CROSSING, set={"duration": 0.5}, unset=["expect"])
    first = testbed.run(scene, controller=Counting, out=tmp_path / "a")
    testbed.run(scene, controller=Counting)
    assert Counting.made == 2
    assert first.trajectory["python.count"][:-1].tolist() == list(range(1, 51))
    assert math.isnan(first.trajectory["python.count"][-1])  # the end: no control there
    header = (tmp_path / "a" / "trajectory.csv").read_text().splitlines()[0]
    assert "python.count" in header.split(",")


@pytest.mark.parametrize("law,expected", [
    (lambda obs: 1 / 0, "ZeroDivisionError"),
    (lambda obs: (1.0,), "expected (a, omega)"),
    (lambda obs: (float("nan"), 0.0), "as a"),
    (lambda obs: ("x", 0.0), "not a number"),
])
def test_a_law_that_fails_fails_the_run_and_writes_nothing(tmp_path, law, expected):
    with pytest.raises(testbed.RunError) as raised:
        testbed.run(CROSSING, controller=law, out=tmp_path / "out")
    assert expected in str(raised.value)
    assert not (tmp_path / "out").exists()
    assert [p.name for p in tmp_path.iterdir()] == []


def test_the_traceback_names_the_line_that_raised():
    def law(obs):
        raise ValueError("no such gain")

    with pytest.raises(testbed.RunError) as raised:
        testbed.run(CROSSING, controller=law)
    text = str(raised.value)
    assert "Traceback" in text and "no such gain" in text and "test_run.py" in text and "raised at t=0" in text


def test_undeclared_or_bad_diagnostics_are_refused():
    class Bad:
        diagnostics = ("Bad Name",)

        def __call__(self, obs):
            return 0.0, 0.0

    with pytest.raises(testbed.InputError):
        testbed.run(CROSSING, controller=Bad)

    class Missing:
        diagnostics = ("x",)

        def __call__(self, obs):
            return 0.0, 0.0, {"y": 1.0}

    with pytest.raises(testbed.RunError) as raised:
        testbed.run(CROSSING, controller=Missing)
    assert "no diagnostic 'x'" in str(raised.value)
    with pytest.raises(testbed.InputError):
        testbed.run(CROSSING, controller=42)


def test_the_plug_ins_law_in_python_gives_its_trajectory_byte_for_byte(tmp_path):
    plugin = os.environ["TESTBED_EXAMPLE_PLUGIN"]
    example = SOURCE / "examples" / "controllers" / "pure_pursuit" / "crossing.yaml"
    ran = cli("run", example, "--quiet", "--set", "controller.library=" + plugin, "--out", tmp_path / "plugin")
    assert ran.returncode == 0, ran.stderr
    scene = testbed.load_scene(example, set={"controller.library": plugin})
    testbed.run(scene, controller=PurePursuit, out=tmp_path / "python")
    plug = (tmp_path / "plugin" / "trajectory.csv").read_text()
    mine = (tmp_path / "python" / "trajectory.csv").read_text()
    # The columns are named after where the law comes from; everything else is the same.
    assert mine == plug.replace("plugin.ttc,plugin.braking", "python.ttc,python.braking", 1)
    assert "plugin.ttc" in plug.splitlines()[0]


def test_ctrl_c_in_a_law_is_a_keyboard_interrupt_not_a_failed_run(tmp_path):
    def law(obs):
        if obs["time"] >= 0.5:
            raise KeyboardInterrupt
        return 0.0, 0.0

    with pytest.raises(KeyboardInterrupt, match="interrupted in the Python controller"):
        testbed.run(CROSSING, controller=law, out=tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_an_instance_is_named_by_its_class_never_by_its_address():
    class Law:
        def __call__(self, obs):
            return 0.0, 0.0

    result = testbed.run(testbed.load_scene(CROSSING, set={"duration": 0.1}, unset=["expect"]), controller=Law())
    assert result.metrics["callable"] == "test_run.test_an_instance_is_named_by_its_class_never_by_its_address." \
                                         "<locals>.Law"


def test_what_a_law_returns_that_python_cannot_read_is_a_run_error():
    import numpy
    with pytest.raises(testbed.RunError, match="raised at t=0"):
        testbed.run(CROSSING, controller=lambda obs: numpy.array(1.0))  # 0-d: len() raises

    class Interrupted:
        def __init__(self):
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        testbed.run(CROSSING, controller=Interrupted)


def test_a_run_that_stops_at_its_start_writes_its_outputs_without_plots(tmp_path):
    scene = testbed.load_scene(CROSSING, set={"stop_on_collision": True,
                                              "obstacles[0].motion": {"type": "fixed", "start": [0.2, 0.0]}},
                               unset=["expect", "controller.safety_filter"])
    result = testbed.run(scene, out=tmp_path / "out")
    assert result.metrics["collision"] and result.metrics["control_steps"] == 0
    assert (tmp_path / "out" / "metrics.json").is_file() and not (tmp_path / "out" / "plots").exists()
    env = testbed.Env(scene)
    obs, info = env.reset()
    assert info["ended"] and len(obs["obstacles"]) == 0
