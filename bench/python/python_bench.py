#!/usr/bin/env python3
"""The Python module's costs, each as a ratio or difference against a reference measured in
the same process (docs/performance.md keeps the figures):

  1. Env.step() over the C++ loop: the median time per control step of a stepped run that
     replays the inputs of an in-tree pure pursuit run, minus that of the pure pursuit run
     itself (the same path, so the same physics and collision work; the law's own ~0.1 us
     is in the reference; both end by making the Result), kinematic plant, five obstacles (five_obstacles.yaml). Target:
     at most 5 us.
  2. A trivial Python law against the same law as a plug-in, whole runs of a 10 s paper
     scene (scenes/paper/constant-velocity-ppf.yaml). Target: at most 5x.
  3. A sweep with a Python method on 2 processes against 1 (examples/python/methods.yaml,
     200 samples: 600 runs). Target: at least 1.6x.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/python_bench.py [--build build] [--repeats 7]
"""
import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import testbed

ROOT = Path(__file__).resolve().parents[2]


def constant_law(obs):
    return 0.5, 0.1


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def replayed(scene, actions):
    env = testbed.Env(scene)
    env.reset()
    for action in actions:
        env.step(action)
    env.result()  # as run() does: the trajectory's arrays and the metrics' dict


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"), help="the build tree (its test plug-in)")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--samples", type=int, default=200, help="samples of the sweep (3 methods each)")
    args = parser.parse_args()
    plugin = str(Path(args.build) / "lib" / "libtestbed_test_plugin_ok.so")
    as_plugin = {"controller": {"type": "plugin", "library": plugin}}

    bench = testbed.load_scene(ROOT / "bench" / "python" / "five_obstacles.yaml",
                               set={"controller": {"type": "pure_pursuit"}})
    reference = testbed.run(bench).trajectory
    actions = list(zip(reference["a_cmd"].tolist(), reference["omega_cmd"].tolist()))
    t_loop = median_time(lambda: testbed.run(bench), args.repeats) / len(actions)
    t_env = median_time(lambda: replayed(bench, actions), args.repeats) / len(actions)
    print("1. Env.step: %.2f us per control step; the C++ loop (pure pursuit) %.2f us; overhead %.2f us "
          "(target <= 5)" % (1e6 * t_env, 1e6 * t_loop, 1e6 * (t_env - t_loop)))

    paper = testbed.load_scene(ROOT / "scenes" / "paper" / "constant-velocity-ppf.yaml", unset=["expect"])
    paper_plugin = paper.with_changes(set=as_plugin)
    r_plugin = median_time(lambda: testbed.run(paper_plugin), args.repeats)
    r_python = median_time(lambda: testbed.run(paper, controller=constant_law), args.repeats)
    print("2. a 10 s paper scene: trivial Python law %.1f ms, as a plug-in %.1f ms: %.2fx (target <= 5)" %
          (1e3 * r_python, 1e3 * r_plugin, r_python / r_plugin))

    text = (ROOT / "examples" / "python" / "methods.yaml").read_text()
    text = text.replace("scene: ../../scenes/", "scene: %s/scenes/" % ROOT).replace("samples: 200",
                                                                                 "samples: %d" % args.samples)
    with tempfile.TemporaryDirectory() as tmp:
        sweep_file = Path(tmp) / "methods.yaml"
        sweep_file.write_text(text)
        walls = {}
        for jobs in (1, 2):
            t0 = time.perf_counter()
            testbed.sweep(sweep_file, methods={"constant": constant_law}, out=Path(tmp) / ("j%d" % jobs), jobs=jobs,
                          plots=False)
            walls[jobs] = time.perf_counter() - t0
    print("3. a sweep of %d runs with a Python method: 1 process %.2f s, 2 processes %.2f s: %.2fx (target >= 1.6)" %
          (3 * args.samples, walls[1], walls[2], walls[1] / walls[2]))


if __name__ == "__main__":
    sys.exit(main())
