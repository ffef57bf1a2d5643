"""testbed.load_scene and Scene: files and text, set/unset as --set/--unset, the canonical
text and hash as the command line gives them, errors as SceneError with their place."""
import json
import subprocess

import pytest

import testbed
from paths import SCENES, cli

CROSSING = SCENES / "regression" / "crossing-cbf.yaml"


def test_a_file_loads_as_the_command_line_reads_it():
    scene = testbed.load_scene(CROSSING)
    assert scene.name == "crossing-cbf"
    text, digest = scene.export()
    printed = cli("export", CROSSING)
    assert printed.returncode == 0
    assert printed.stdout == "# The effective scene of %s (testbed export); scene_hash %s\n%s" % (CROSSING, digest, text)
    assert scene.hash == digest


def test_text_loads_and_set_and_unset_apply_in_order():
    text = CROSSING.read_text()
    scene = testbed.load_scene(text, set={"duration": 3, "controller.safety_filter": {"type": "cbf"}},
                               unset=["expect"])
    assert scene.get("duration") == 3
    assert scene.get("controller.safety_filter.type") == "cbf"
    assert scene.get("goal.x") == pytest.approx(6.0)
    same = cli("export", CROSSING, "--set", "duration=3", "--unset", "expect")
    assert same.stdout.endswith(scene.export()[0])


def test_with_changes_loads_again_with_more_entries():
    scene = testbed.load_scene(CROSSING)
    shorter = scene.with_changes(set={"duration": 2.5})
    assert shorter.get("duration") == 2.5
    assert scene.get("duration") != 2.5
    assert shorter.hash != scene.hash


def test_a_bad_value_is_a_scene_error_at_its_place(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(CROSSING.read_text().replace("duration: ", "duration: -"))
    with pytest.raises(testbed.SceneError) as raised:
        testbed.load_scene(bad)
    e = raised.value
    assert e.file == str(bad) and e.key == "duration" and isinstance(e.line, int) and e.column > 0
    printed = cli("check", bad)
    assert printed.returncode == 2
    assert printed.stderr.strip() == "error: " + str(e)
    assert isinstance(e, testbed.InputError) and isinstance(e, ValueError)


def test_a_bad_set_entry_names_the_entry():
    with pytest.raises(testbed.SceneError) as raised:
        testbed.load_scene(CROSSING, set={"duration": "long"})
    assert raised.value.file == "set['duration']" and raised.value.line is None
    assert raised.value.key == "duration"
    with pytest.raises(testbed.SceneError) as raised:
        testbed.load_scene(CROSSING, set={"controller.apf.nope": 1})
    assert "controller.apf.nope" in str(raised.value)


def test_a_missing_file_and_an_unknown_key_are_input_errors(tmp_path):
    with pytest.raises(testbed.InputError) as raised:
        testbed.load_scene(tmp_path / "none.yaml")
    assert "none.yaml" in str(raised.value)
    with pytest.raises(testbed.InputError):
        testbed.load_scene(CROSSING).get("robot.nope")


def test_a_python_law_scene_cannot_run_from_the_command_line(tmp_path):
    scene = tmp_path / "python.yaml"
    scene.write_text(CROSSING.read_text().replace("  type: sdre\n  cost: none\n", "  type: python\n  name: m.f\n"))
    loaded = testbed.load_scene(scene)
    assert loaded.get("controller.type") == "python"
    printed = cli("run", scene, "--out", tmp_path / "out")
    assert printed.returncode == 2, printed.stderr
    assert "only the Python module can run" in printed.stderr
    assert not (tmp_path / "out").exists()
    with pytest.raises(testbed.SceneError):
        testbed.run(loaded)
