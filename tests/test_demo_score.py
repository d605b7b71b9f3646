"""The demo's scoring of a filtered cloud against the truth."""
import numpy as np

from aabb_body_filter.demo.score import Score


def test_score_counts_robot_left_and_environment_removed():
    raw = np.zeros((2, 3, 3))
    raw[0, 0] = np.nan  # no return
    robot = np.array([[False, True, True], [False, False, False]])
    out = raw.copy()
    out[0, 1] = np.nan  # robot return removed
    out[1, 2] = np.nan  # environment return removed
    score = Score()
    score.add(raw, robot, out)
    score.latencies += [0.010, 0.020, 0.030]
    s = score.summary()
    assert (s["points or beams in"], s["points or beams out"]) == (5, 3)
    assert (s["robot returns in input"], s["robot returns left in output"]) == (2, 1)
    assert (s["environment returns"], s["environment returns removed"]) == (3, 1)
    assert abs(s["environment removed (%)"] - 100 / 3) < 1e-9
    assert s["filter latency median (ms)"] == 20.0


def test_veil_returns_are_neither_robot_nor_environment():
    raw = np.zeros((1, 4, 3))
    labels = np.array([[0, 1, 2, 2]], np.uint8)
    out = raw.copy()
    out[0, 2] = np.nan  # one veil return removed
    score = Score()
    score.add(raw, labels, out)
    s = score.summary()
    assert (s["veil returns in input"], s["veil returns left in output"], s["veil left (%)"]) == (2, 1, 50.0)
    assert (s["environment returns"], s["robot returns in input"], s["robot returns left in output"]) == (1, 1, 1)
