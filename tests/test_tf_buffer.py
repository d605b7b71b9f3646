"""aabb_body_filter._tf: raw TFMessages into tf2, every frame's pose at one common time in one call."""
import io

import numpy as np
import pytest
import rospy
from tf2_msgs.msg import TFMessage

from aabb_body_filter import _core, _tf
from aabb_body_filter.aabb_geometry import origins_poser
from aabb_body_filter.transforms import pose
from transforms_for_tests import transform_stamped

S = 10 ** 9


def raw(*transforms):
    buf = io.BytesIO()
    TFMessage(list(transforms)).serialize(buf)
    return buf.getvalue()


def transform(parent, child, t, x=0.0, yaw=0.0):
    return transform_stamped(parent, child, rospy.Time(*divmod(round(t * S), S)), (x, 0.0, 0.0), yaw=yaw)


def frame_poses(buffer, frames):
    """(base <- frame (N, 4, 4) or None, stamp ns, {frame: why missing}) as posed_body gives the frames."""
    body, stamp, missing = buffer.posed_body("base", frames, origins_poser(len(frames)), 1.0, [0.0, 0.0, 0.0])
    return (None if body is None else _core.pose_matrices(body.link_positions, body.link_orientations)), stamp, missing


def test_poses_at_the_oldest_newest_stamp_of_the_moving_frames():
    b = _tf.TransformBuffer(10.0, S)
    assert b.add_message(raw(transform("base", "head", 0.0, x=0.5)), "rsp", True) == (0, 0, 0)
    for t in (10.0, 10.1, 10.2):  # leg up to 10.2, arm only up to 10.1
        b.add_message(raw(transform("base", "leg", t, x=t - 10.0)), "rsp", False)
        if t < 10.2:
            b.add_message(raw(transform("base", "arm", t, yaw=np.pi / 2)), "rsp", False)
    matrices, stamp, missing = frame_poses(b, ["head", "leg", "arm"])
    assert (stamp, missing) == (10_100_000_000, {})
    np.testing.assert_allclose(matrices[0][:3, 3], [0.5, 0, 0])          # static
    np.testing.assert_allclose(matrices[1][:3, 3], [0.1, 0, 0], atol=1e-9)  # looked up again at 10.1
    np.testing.assert_allclose(matrices[2][:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-12)


def test_posed_body_poses_and_bounds_the_shapes_on_the_frames_in_one_call():
    b = _tf.TransformBuffer(10.0, S)
    b.add_message(raw(transform("base", "head", 0.0, x=0.5)), "rsp", True)
    b.add_message(raw(transform("base", "arm", 10.0, x=-0.2, yaw=0.7)), "rsp", False)
    poser = _core.ShapePoser(np.array([0, 1, 1]), np.tile(np.eye(4), (3, 1, 1)), [[0.1, 0.2, 0.3]] * 3,
                             [0.0, 0.05, 0.0], [0.0, 0.0, 0.02], [0.01, 0.0, 0.0])
    tolerance = [0.02, 0.04, 0.06]
    body, stamp, missing = b.posed_body("base", ["head", "arm"], poser, 2.0, tolerance)
    matrices = np.array([pose(translation=(0.5, 0, 0)), pose(yaw=0.7, translation=(-0.2, 0, 0))])
    positions, orientations, _, _, lo, hi = poser.pose(matrices, 2.0)
    assert (stamp, missing) == (10 * S, {})
    np.testing.assert_allclose(body.shape_positions, positions)
    np.testing.assert_allclose(body.shape_orientations, orientations)
    np.testing.assert_allclose(body.link_positions, matrices[:, :3, 3])
    np.testing.assert_allclose(body.link_orientations, _core.rotation_quaternions(matrices[:, :3, :3]))
    np.testing.assert_allclose(body.aabb_min, lo - np.array(tolerance) / 2)
    np.testing.assert_allclose(body.aabb_size, hi - lo + tolerance)
    body, _, missing = b.posed_body("base", ["head", "foot"], poser, 1.0, tolerance)
    assert body is None and list(missing) == ["foot"]


def test_static_frames_only_have_no_stamp_and_missing_ones_are_named():
    b = _tf.TransformBuffer(10.0, S)
    b.add_message(raw(transform("base", "head", 0.0)), "rsp", True)
    assert frame_poses(b, ["head"])[1] == 0
    _, _, missing = frame_poses(b, ["head", "foot"])
    assert list(missing) == ["foot"] and "foot" in missing["foot"]


def test_clear_keeps_static_transforms_and_bad_bytes_are_a_value_error():
    b = _tf.TransformBuffer(10.0, S)
    b.add_message(raw(transform("base", "head", 0.0)), "rsp", True)
    b.add_message(raw(transform("base", "leg", 5.0)), "rsp", False)
    b.clear()
    assert frame_poses(b, ["head"])[2] == {}
    assert list(frame_poses(b, ["leg"])[2]) == ["leg"]
    with pytest.raises(ValueError, match="TFMessage"):
        b.add_message(b"\x05\x00\x00\x00", "rsp", False)


def test_moving_transforms_stamped_beyond_the_skew_are_left_out_and_counted():
    """A transform sent before ROS time jumped back must not stay every frame's newest pose."""
    b = _tf.TransformBuffer(10.0, S)  # ~max_clock_skew 1 s
    b.add_message(raw(transform("base", "head", 50.0)), "rsp", True, now_ns=11 * S)  # static: its stamp says nothing
    assert b.add_message(raw(transform("base", "leg", 20.0), transform("base", "arm", 11.0)), "rsp", False,
                         now_ns=11 * S) == (0, 0, 1)
    assert b.add_message(raw(transform("base", "leg", 11.0, x=1.0)), "rsp", False, now_ns=11 * S) == (0, 0, 0)
    matrices, stamp, missing = frame_poses(b, ["head", "leg", "arm"])
    assert (stamp, missing) == (11 * S, {})
    np.testing.assert_allclose(matrices[1][:3, 3], [1.0, 0, 0])
    assert b.add_message(raw(transform("base", "leg", 20.0)), "rsp", False) == (0, 0, 0), "now 0: no checks"
    assert frame_poses(b, ["leg"])[1] == 20 * S


def test_a_jump_back_between_messages_clears_all_but_the_static_transforms():
    b = _tf.TransformBuffer(10.0, S)
    b.add_message(raw(transform("base", "head", 0.0)), "rsp", True, now_ns=100 * S)
    b.add_message(raw(transform("base", "leg", 100.0)), "rsp", False, now_ns=100 * S)
    assert b.add_message(raw(transform("base", "leg", 70.0)), "rsp", False, now_ns=70 * S) == (30 * S, 0, 0)
    assert frame_poses(b, ["head", "leg"])[1:] == (70 * S, {}), "the old leg is gone, the head stays"
    assert b.check_clock(40 * S) == 30 * S and list(frame_poses(b, ["leg"])[2]) == ["leg"]
    assert b.check_clock(40 * S + S // 20) == 0, "threads reading the clock in turn: no jump"
