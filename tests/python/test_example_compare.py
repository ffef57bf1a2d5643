"""examples/python/compare.py runs as its docstring says and draws its figure."""
import json
import os
import subprocess
import sys

from paths import SOURCE


def test_compare_runs_and_draws_the_success_rates(tmp_path):
    out = tmp_path / "compare"
    ran = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "compare.py"), "--out", str(out),
                          "--jobs", "2"], capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    assert ran.returncode == 0, ran.stderr
    figure = out / "success.png"
    assert figure.is_file() and figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and figure.stat().st_size > 5000
    summary = json.loads((out / "summary.json").read_text())
    assert [m["method"] for m in summary["methods"]] == ["ppf", "ppf-cbf", "braking-pursuit"]
    assert all(m["runs"] == 200 for m in summary["methods"])
    assert "braking-pursuit" in ran.stdout
