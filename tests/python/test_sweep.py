"""testbed.sweep: without Python methods the command line's bytes; Python methods beside
the file's own, the same bytes in one process or two, shards that merge to the whole,
--resume, and a raising method's runs as error rows."""
import csv
import io
import json
from pathlib import Path

import pytest

import testbed
from paths import SCENES, cli
from pure_pursuit_law import PurePursuit

TABLES = ["results.csv", "summary.json", "sweep.json"]


def raising(obs):
    raise ArithmeticError("deliberately")


@pytest.fixture
def sweep_file(tmp_path):
    text = (SCENES / "sweeps" / "random-methods.yaml").read_text()
    text = text.replace("scene: bases/random.yaml", "scene: %s" % (SCENES / "sweeps" / "bases" / "random.yaml"))
    text = text.replace("samples: 1000", "samples: 12")
    path = tmp_path / "small.yaml"
    path.write_text(text)
    return path


def tables(d):
    return {name: (Path(d) / name).read_bytes() for name in TABLES}


def test_without_python_methods_the_bytes_are_the_command_lines(tmp_path, sweep_file):
    ran = cli("sweep", "run", sweep_file, "--quiet", "-j", "2", "--out", tmp_path / "cli")
    assert ran.returncode == 0, ran.stderr
    report = testbed.sweep(sweep_file, out=tmp_path / "py")
    assert report["runs"] == 60 and report["ran"] == 60
    assert tables(tmp_path / "cli") == tables(tmp_path / "py")
    assert sorted(p.name for p in (tmp_path / "py" / "plots").iterdir()) == \
        sorted(p.name for p in (tmp_path / "cli" / "plots").iterdir())


def test_python_methods_join_in_one_process_or_two(tmp_path, sweep_file):
    one = testbed.sweep(sweep_file, methods={"pure-pursuit-py": PurePursuit}, out=tmp_path / "one", plots=False)
    two = testbed.sweep(sweep_file, methods={"pure-pursuit-py": PurePursuit}, out=tmp_path / "two", jobs=2,
                        plots=False)
    assert one["runs"] == two["runs"] == 72
    assert tables(tmp_path / "one") == tables(tmp_path / "two")
    assert not any(p.name.startswith(".") for p in tmp_path.iterdir())  # the shards were removed
    rows = list(csv.DictReader(io.StringIO((tmp_path / "one" / "results.csv").read_text())))
    mine = [r for r in rows if r["method"] == "pure-pursuit-py"]
    assert len(mine) == 12 and all(r["outcome"] != "error" for r in mine)
    summary = json.loads((tmp_path / "one" / "summary.json").read_text())
    assert "pure-pursuit-py" in [e["method"] for e in summary["methods"]]
    manifest = json.loads((tmp_path / "one" / "sweep.json").read_text())
    assert manifest["methods"][-1] == "pure-pursuit-py"


def test_shards_merge_to_the_whole_and_resume_finishes(tmp_path, sweep_file):
    methods = {"pure-pursuit-py": PurePursuit}
    whole = testbed.sweep(sweep_file, methods=methods, out=tmp_path / "whole", plots=False)
    for k in range(2):
        testbed.sweep(sweep_file, methods=methods, out=tmp_path / ("s%d" % k), shard="%d/2" % k, plots=False)
    merged = cli("sweep", "merge", tmp_path / "s0", tmp_path / "s1", "--out", tmp_path / "merged", "--no-plots",
                 "--quiet")
    assert merged.returncode == 0, merged.stderr
    assert tables(tmp_path / "whole") == tables(tmp_path / "merged")
    again = testbed.sweep(sweep_file, methods=methods, out=tmp_path / "whole", resume=True, plots=False)
    assert again["resumed"] == whole["runs"] and again["ran"] == 0
    with pytest.raises(testbed.InputError, match="already holds"):
        testbed.sweep(sweep_file, methods=methods, out=tmp_path / "whole")
    with pytest.raises(testbed.InputError, match="another sweep"):
        testbed.sweep(sweep_file, methods={"other": PurePursuit}, out=tmp_path / "whole", resume=True)


def test_a_raising_method_gives_error_rows_with_its_traceback(tmp_path, sweep_file):
    testbed.sweep(sweep_file, methods={"raising": raising}, out=tmp_path / "out", plots=False)
    rows = list(csv.DictReader(io.StringIO((tmp_path / "out" / "results.csv").read_text())))
    bad = [r for r in rows if r["method"] == "raising"]
    assert len(bad) == 12 and all(r["outcome"] == "error" and "deliberately" in r["reason"] for r in bad)


def test_bad_methods_are_input_errors(tmp_path, sweep_file):
    with pytest.raises(testbed.InputError, match="already one of"):
        testbed.sweep(sweep_file, methods={"ppf": PurePursuit}, out=tmp_path / "a")
    with pytest.raises(testbed.InputError, match="not callable"):
        testbed.sweep(sweep_file, methods={"x": 3}, out=tmp_path / "b")
    with pytest.raises(ValueError, match="shard"):
        testbed.sweep(sweep_file, methods={"x": PurePursuit}, out=tmp_path / "c", jobs=2, shard="0/2")
    # With workers, everything is refused before any starts, and nothing is left behind.
    with pytest.raises(testbed.InputError, match="cannot be sent"):
        testbed.sweep(sweep_file, methods={"x": lambda obs: (0.0, 0.0)}, out=tmp_path / "d", jobs=2)
    with pytest.raises(testbed.InputError, match="already one of"):
        testbed.sweep(sweep_file, methods={"ppf": PurePursuit}, out=tmp_path / "e", jobs=2)
    (tmp_path / "f").mkdir()
    (tmp_path / "f" / "mine.txt").write_text("not the testbed's")
    with pytest.raises(testbed.InputError, match="not a new or empty"):
        testbed.sweep(sweep_file, methods={"x": PurePursuit}, out=tmp_path / "f", jobs=2)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f", "small.yaml"]


class Interrupting:
    """Ctrl-C at the third run it is made for."""
    made = 0

    def __init__(self):
        Interrupting.made += 1
        self.interrupt = Interrupting.made == 3

    def __call__(self, obs):
        if self.interrupt:
            raise KeyboardInterrupt
        return 0.0, 0.0


def test_ctrl_c_in_a_method_stops_the_sweep_and_resume_finishes_it(tmp_path, sweep_file):
    with pytest.raises(KeyboardInterrupt):
        testbed.sweep(sweep_file, methods={"mine": Interrupting}, out=tmp_path / "out", plots=False)
    rows = list(csv.DictReader(io.StringIO((tmp_path / "out" / "results.csv").read_text())))
    assert 0 < len(rows) < 72 and all(r["outcome"] != "error" for r in rows)
    assert not (tmp_path / "out" / "summary.json").exists()
    done = testbed.sweep(sweep_file, methods={"mine": PurePursuit}, out=tmp_path / "out", resume=True, plots=False)
    assert done["resumed"] == len(rows) and done["resumed"] + done["ran"] == 72


def test_workers_that_could_not_import_a_method_are_refused_before_starting(tmp_path, sweep_file):
    import subprocess
    import sys
    code = ("import testbed\ndef law(obs):\n    return 0.0, 0.0\n"
            "testbed.sweep(%r, methods={'x': law}, out=%r, jobs=2)\n" % (str(sweep_file), str(tmp_path / "out")))
    ran = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert ran.returncode == 1 and "without a file" in ran.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["small.yaml"]
