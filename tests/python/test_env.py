"""testbed.Env: gymnasium-shaped stepping on the same run as run(controller=...): the same
actions give the same bytes; terminated and truncated as documented; usage errors."""
import numpy as np
import pytest

import testbed
from paths import SCENES, same_tree

CROSSING = SCENES / "regression" / "crossing-cbf.yaml"
NOISY = SCENES / "regression" / "crossing-cbf-noisy.yaml"


def recorded_law(actions):
    def law(obs):
        a, w = 0.8 * np.cos(obs["time"]), 0.3 * np.sin(2 * obs["time"])
        actions.append((float(a), float(w)))
        return float(a), float(w)
    return law


@pytest.mark.parametrize("path", [CROSSING, NOISY])
def test_stepping_the_actions_of_a_run_gives_its_bytes(tmp_path, path):
    scene = testbed.load_scene(path, set={"duration": 4.0}, unset=["expect"])
    actions = []
    testbed.run(scene, controller=recorded_law(actions), out=tmp_path / "run", name="same")
    env = testbed.Env(scene, out=tmp_path / "env", name="same")
    obs, info = env.reset()
    assert obs["time"] == 0.0 and info["control_steps"] == 0
    steps = 0
    truncated = False
    while not truncated:
        obs, reward, terminated, truncated, info = env.step(actions[steps])
        steps += 1
        assert reward == 0.0
    assert steps == len(actions)
    assert "metrics" in info and info["metrics"]["control_steps"] == steps
    assert same_tree(tmp_path / "run", tmp_path / "env") == []


def test_the_goal_terminates_and_the_duration_truncates():
    env = testbed.Env(testbed.load_scene(CROSSING, set={"goal.x": 0.3, "duration": 3.0}, unset=["expect", "obstacles"]))
    obs, _ = env.reset()
    terminated = truncated = False
    while not (terminated or truncated):
        x, y, theta, v, phi = obs["state"]
        obs, _, terminated, truncated, info = env.step((2.0 * (0.3 - v), 0.0))
    assert terminated and not truncated and info["distance_to_goal"] < 0.1
    assert len(obs["obstacles"]) == 0


def test_a_collision_stop_terminates():
    scene = testbed.load_scene(CROSSING, set={"stop_on_collision": True, "obstacles[0].motion":
                                              {"type": "fixed", "start": [1.0, 0.0]}},
                               unset=["expect", "controller.safety_filter"])
    env = testbed.Env(scene)
    env.reset()
    terminated = truncated = False
    while not (terminated or truncated):
        _, _, terminated, truncated, info = env.step((1.0, 0.0))
    assert terminated and not truncated and info["collision"]
    assert env.result().metrics["collision"]


def test_reset_seeds_the_sensing_and_usage_errors_are_clear():
    env = testbed.Env(testbed.load_scene(NOISY, set={"duration": 0.5}, unset=["expect"]))
    with pytest.raises(RuntimeError, match="before reset"):
        env.step((0.0, 0.0))

    def shown_after_20_steps(seed):
        env.reset(seed=seed)
        for _ in range(20):
            obs, *_ = env.step((0.0, 0.0))
        assert len(obs["obstacles"]) == 1
        return obs["obstacles"]["centre"]

    a, b, c = shown_after_20_steps(1), shown_after_20_steps(2), shown_after_20_steps(1)
    assert not np.array_equal(a, b)
    assert np.array_equal(a, c)
    with pytest.raises(testbed.InputError):
        env.step((0.0,))
    with pytest.raises(testbed.InputError):
        env.step((float("inf"), 0.0))
    truncated = False
    while not truncated:
        *_, truncated, _ = env.step((0.0, 0.0))
    with pytest.raises(RuntimeError, match="has ended"):
        env.step((0.0, 0.0))
    assert len(env.result().trajectory["t"]) == 50 + 1  # the control steps and the end
    assert env.result().trajectory["t"][-1] == 0.5


def test_a_refused_seed_keeps_the_run_and_result_mid_run_says_it_stopped_early(tmp_path):
    env = testbed.Env(testbed.load_scene(CROSSING, set={"duration": 1.0}, unset=["expect"]), out=tmp_path / "out")
    env.reset()
    env.step((0.1, 0.0))
    for bad in (-1, 2 ** 70, 1.5, True):
        with pytest.raises(testbed.InputError, match="seed"):
            env.reset(seed=bad)
    _, _, _, _, info = env.step((0.1, 0.0))
    assert info["control_steps"] == 2 and not info["ended"]
    result = env.result()
    assert result.metrics["stopped_early"] and result.metrics["control_steps"] == 2
    assert result.out == str(tmp_path / "out") and (tmp_path / "out" / "metrics.json").is_file()
    assert env.result().out == result.out
