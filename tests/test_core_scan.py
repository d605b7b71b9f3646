"""Laser scans through the core: projection, boxes, moving frames, beams without a return."""
import numpy as np
import pytest

from aabb_body_filter import _core
from aabb_body_filter.transforms import pose
from clouds import inside_box

N = 181
ANGLES = np.radians(np.linspace(-90, 90, N))


def scan(ranges, boxes, removed_value=float("nan"), range_min=0.05, range_max=30.0):
    return _core.filter_scan(ranges=np.asarray(ranges, np.float32), angle_min=ANGLES[0],
                             angle_increment=ANGLES[1] - ANGLES[0], range_min=range_min, range_max=range_max,
                             boxes=boxes, removed_value=removed_value)



def beam_points(ranges):
    r = np.asarray(ranges, np.float32).astype(float)
    return np.stack([r * np.cos(ANGLES), r * np.sin(ANGLES), np.zeros(N)], axis=1)


def test_beams_inside_a_box_are_removed():
    ranges = np.full(N, 2.0)
    box = _core.Box(min=[1.0, -0.5, -0.1], max=[3.0, 0.5, 0.1])
    out, removed, count = scan(ranges, [box])
    truth = inside_box(beam_points(ranges), [1.0, -0.5, -0.1], [3.0, 0.5, 0.1])
    assert 0 < truth.sum() < N and count == truth.sum()
    np.testing.assert_array_equal(removed, truth)
    assert np.isnan(out[truth]).all() and (out[~truth] == 2.0).all()


def test_tilted_scan_plane_and_offset():
    """A lidar mounted upside down, 0.3 m above base_link, pitched 20 degrees down."""
    base_from_scan = pose(pitch=np.radians(20), roll=np.pi, translation=(0.1, 0.0, 0.3))
    box_from_scan = base_from_scan  # the box is axis-aligned in base_link
    lo, hi = np.array([0.4, -0.3, -0.2]), np.array([1.5, 0.6, 0.25])
    ranges = np.linspace(0.3, 2.0, N)
    out, removed, _ = scan(ranges, [_core.Box(min=lo, max=hi, box_from_cloud=box_from_scan)])
    p = beam_points(ranges) @ box_from_scan[:3, :3].T + box_from_scan[:3, 3]
    truth = inside_box(p, lo, hi)
    assert 0 < truth.sum() < N
    np.testing.assert_array_equal(removed, truth)
    wrong = inside_box(beam_points(ranges) @ np.linalg.inv(box_from_scan)[:3, :3].T + np.linalg.inv(box_from_scan)[:3, 3],
                   lo, hi)
    assert (wrong != truth).any()


def test_moving_frame_is_interpolated_over_the_scan():
    first, last = pose(yaw=0.0, translation=(0.2, 0, 0)), pose(yaw=0.6, translation=(0.4, 0, 0))
    lo, hi = np.array([0.9, 0.3, -0.1]), np.array([1.3, 0.9, 0.1])
    ranges = np.full(N, 1.0)
    out, removed, _ = scan(ranges, [_core.Box(min=lo, max=hi, box_from_cloud=first, box_from_cloud_end=last)])
    f = np.arange(N) / (N - 1)
    yaw = 0.6 * f
    pts = beam_points(ranges)
    px = np.cos(yaw) * pts[:, 0] - np.sin(yaw) * pts[:, 1] + 0.2 + 0.2 * f
    py = np.sin(yaw) * pts[:, 0] + np.cos(yaw) * pts[:, 1]
    truth = inside_box(np.stack([px, py, np.zeros(N)], axis=1), lo, hi)
    single = inside_box(pts @ first[:3, :3].T + first[:3, 3], lo, hi)
    assert truth.sum() > 3 and (single != truth).any()
    np.testing.assert_array_equal(removed, truth)


def test_beams_without_return_are_left_alone():
    ranges = np.array([np.nan, np.inf, -np.inf, 0.01, 50.0] + [1.0] * (N - 5))
    box = _core.Box(min=[-100, -100, -1], max=[100, 100, 1])
    out, removed, count = scan(ranges, [box], removed_value=float("inf"))
    assert count == N - 5
    assert np.isnan(out[0]) and out[1] == np.inf and out[2] == -np.inf and out[3] == np.float32(0.01) and out[4] == 50
    assert (out[5:] == np.inf).all() and not removed[:5].any()


def test_bad_scans_raise():
    box = _core.Box(min=[0, 0, 0], max=[1, 1, 1])
    with pytest.raises(ValueError, match="angle"):
        _core.filter_scan(ranges=np.ones(3, np.float32), angle_min=0.0, angle_increment=float("nan"),
                          range_min=0.0, range_max=1.0, boxes=[box])
    with pytest.raises(ValueError, match="range_min"):
        _core.filter_scan(ranges=np.ones(3, np.float32), angle_min=0.0, angle_increment=0.1,
                          range_min=2.0, range_max=1.0, boxes=[box])
    with pytest.raises(ValueError, match="not rigid"):
        _core.Box(min=[0, 0, 0], max=[1, 1, 1], box_from_cloud=np.diag([2.0, 1, 1, 1]))


def test_invert_removes_the_beams_with_a_return_outside_every_box():
    ranges = np.full(N, 2.0)
    ranges[:10] = np.nan  # no return: left alone either way
    box = _core.Box(min=[1.0, -0.5, -0.1], max=[3.0, 0.5, 0.1])
    _, removed, _ = scan(ranges, [box])
    out, inverted, count = _core.filter_scan(ranges=np.asarray(ranges, np.float32), angle_min=ANGLES[0],
                                             angle_increment=ANGLES[1] - ANGLES[0], range_min=0.05, range_max=30.0,
                                             boxes=[box], invert=True)
    has_return = np.isfinite(ranges)
    np.testing.assert_array_equal(inverted, has_return & ~removed)
    assert 0 < count == (has_return & ~removed).sum()
    assert (out[removed] == 2.0).all()
