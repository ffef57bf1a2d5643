"""Where the tests find the build (ctest sets TESTBED_BUILD and TESTBED_SOURCE)."""
import filecmp
import os
import subprocess
from pathlib import Path

BUILD = Path(os.environ["TESTBED_BUILD"])
SOURCE = Path(os.environ["TESTBED_SOURCE"])
TESTBED = BUILD / "testbed"
SCENES = SOURCE / "scenes"


def cli(*args, cwd=None):
    """Runs the command line; returns the CompletedProcess (text)."""
    return subprocess.run([str(TESTBED), *map(str, args)], capture_output=True, text=True, cwd=cwd)


def files_below(root):
    root = Path(root)
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


def same_tree(a, b):
    """The files of two directories that differ in name or bytes (empty: the same)."""
    fa, fb = files_below(a), files_below(b)
    if fa != fb:
        return ["names: %s vs %s" % (sorted(set(fa) - set(fb)), sorted(set(fb) - set(fa)))]
    return [f for f in fa if not filecmp.cmp(Path(a) / f, Path(b) / f, shallow=False)]
