#!/usr/bin/env python3
"""Your controller beside the paper's method: a Python law run over 200 random scenarios
next to ppf and ppf with the CBF filter (methods.yaml), then the success rates with their
95% intervals drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare.py [--out DIR] [--jobs N]

writes DIR (default out/python-compare) with the sweep's results.csv, summary.json, ...
and DIR/success.png. The controller is defined at the top level of a module so that
worker processes can import it (testbed.sweep with jobs > 1 spawns them).
"""
import argparse
import json
import math
from pathlib import Path

import testbed


class BrakingPursuit:
    """Steer towards the goal; brake while a shown obstacle is ahead and closing in.

    One instance per run (testbed makes it), so it may keep state; `diagnostics` names
    the per-step values it returns, written as trajectory.csv's python.NAME columns."""

    diagnostics = ("nearest",)
    cruise = 1.0        # m/s
    look = 1.2          # m: obstacles nearer than this ahead make it brake
    speed_gain = 2.0    # 1/s
    steer_gain = 4.0    # 1/s

    def __call__(self, obs):
        x, y, theta, v, phi = (float(s) for s in obs["state"])
        gx, gy, tolerance = (float(g) for g in obs["goal"])
        limits, wheelbase = obs["limits"], obs["robot"]["wheelbase"]
        distance = math.hypot(gx - x, gy - y)
        heading_error = math.remainder(math.atan2(gy - y, gx - x) - theta, 2 * math.pi)
        phi_target = max(-limits["max_steer"], min(limits["max_steer"],
                         math.atan(2 * wheelbase * math.sin(heading_error) / max(distance, 1.0))))
        nearest = math.inf
        for ob in obs["obstacles"]:
            dx, dy = float(ob["centre"][0]) - x, float(ob["centre"][1]) - y
            ahead = dx * math.cos(theta) + dy * math.sin(theta)
            if ahead > 0:
                nearest = min(nearest, math.hypot(dx, dy))
        v_target = 0.0 if distance < tolerance else self.cruise * min(1.0, distance)
        if nearest < self.look:
            v_target = 0.0
        a = max(-limits["max_accel"], min(limits["max_accel"], self.speed_gain * (v_target - v)))
        omega = max(-limits["max_steer_rate"], min(limits["max_steer_rate"], self.steer_gain * (phi_target - phi)))
        return a, omega, {"nearest": nearest}


def draw(summary, path):
    import matplotlib
    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt

    methods = summary["methods"]
    names = [m["method"] for m in methods]
    rates = [100 * m["success_rate"] for m in methods]
    low = [100 * (m["success_rate"] - m["success_interval_95"][0]) for m in methods]
    high = [100 * (m["success_interval_95"][1] - m["success_rate"]) for m in methods]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.bar(names, rates, yerr=[low, high], capsize=6, color=["#4c72b0", "#55a868", "#c44e52"][:len(names)])
    ax.set_ylabel("success (%), 95% Wilson interval")
    ax.set_ylim(0, 100)
    ax.set_title("%s: %d runs per method" % (summary["sweep"], methods[0]["runs"]))
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/python-compare", help="results directory (new or empty)")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    args = parser.parse_args()
    sweep_file = Path(__file__).resolve().parent / "methods.yaml"
    report = testbed.sweep(sweep_file, methods={"braking-pursuit": BrakingPursuit}, out=args.out, jobs=args.jobs)
    summary = json.loads((Path(args.out) / "summary.json").read_text())
    for m in summary["methods"]:
        print("%-16s success %5.1f%% [%5.1f, %5.1f]" % (m["method"], 100 * m["success_rate"],
                                                        100 * m["success_interval_95"][0],
                                                        100 * m["success_interval_95"][1]))
    draw(summary, Path(args.out) / "success.png")
    print("%d runs in %.1f s; figure %s" % (report["runs"], report["wall_s"], Path(args.out) / "success.png"))


if __name__ == "__main__":
    main()
