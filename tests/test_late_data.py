"""Late data on the mismatched simulator: an arm whose hand moves at 2 m/s, seen at the end of a sweep
through joint states 20 ms late (~motion_tolerance), and at the start of one a driver stamped 50 ms
late (~stamp_offset). Truth from the simulator, which casts against the robot where it truly was."""
import numpy as np
import pytest
import yaml

from body_scene import package_text
from swept_scene import SweptScene

SWEEP_START = 10.0  # s; sweeps of 0.1 s, the lidar turning counter-clockwise from +x


def arm_crossing(azimuth, at_s, rate=3.2):
    """Joint positions of the arm swinging through `azimuth` (rad) at time at_s, then at `rate` rad/s."""
    return lambda t: {"shoulder": azimuth + rate / 4.0 * np.sin(4.0 * (t - at_s))}


def arm_scene(azimuth, at_s, **late):
    room = yaml.safe_load(package_text("config/demo_scene.yaml"))["scene"]
    return SweptScene(package_text("tests/urdf/swinging_arm.urdf"), "lidar_link", arm_crossing(azimuth, at_s), room,
                      start_s=SWEEP_START, **late)


@pytest.fixture(scope="module")
def late_joints():
    # seen 5 ms before the sweep's end, when no box shows where the hand truly is
    return arm_scene(-0.1 * np.pi, SWEEP_START + 0.095, joint_latency=0.02)


@pytest.fixture(scope="module")
def late_stamp():
    # seen 5 ms after the sweep's start, which the driver stamped 50 ms late
    return arm_scene(0.1 * np.pi, SWEEP_START + 0.005, stamp_delay=0.05)


def test_joint_states_20_ms_late_leave_a_trail_that_motion_tolerance_removes(late_joints):
    trail = late_joints.score(late_joints.removed(motion_tolerance=0.0))
    assert trail["robot"] > 300, "the lidar should see the arm"
    assert trail["robot left"] > 20, "the hand's leading side, where no box reaches"
    covered = late_joints.score(late_joints.removed(motion_tolerance=0.02))
    assert covered["robot left"] == 0
    assert covered["environment removed (%)"] <= trail["environment removed (%)"] + 0.05


def test_the_default_motion_tolerance_covers_half_of_that_lag(late_joints):
    trail = late_joints.score(late_joints.removed(motion_tolerance=0.0))["robot left"]
    assert late_joints.score(late_joints.removed())["robot left"] <= trail / 10


def test_a_cloud_stamped_50_ms_late_is_filtered_where_the_robot_was_with_stamp_offset(late_stamp):
    trail = late_stamp.score(late_stamp.removed())
    assert trail["robot"] > 300, "the lidar should see the arm"
    assert trail["robot left"] > 50
    assert trail["environment removed (%)"] > 0.2, "the body's shadow cast where the arm was not"
    moved = late_stamp.score(late_stamp.removed(stamp_offset=-0.05))
    assert moved["robot left"] == 0
    assert moved["environment removed (%)"] <= 0.01
