"""--help of the rospy nodes (the filters' and the demo's lidar): what each does, its topics and every parameter of its table, printed with
no master to reach, exit status 0."""
import os
import subprocess

import pytest

from aabb_body_filter import _core
from aabb_body_filter.demo.lidar_sim_node import PARAMETERS as LIDAR_PARAMETERS

HERE = os.path.dirname(os.path.abspath(__file__))


@pytest.mark.parametrize("script, table, example", [
    ("body_filter", _core.FilterConfig.table(), "~max_aabb_age (double, 1.0, s, 0 to 3600, tunable)"),
    ("aabb_publisher", _core.PublisherConfig.table(), "~rate (double, 20.0, Hz, 0.1 to 1000)"),
    ("simulated_lidar", LIDAR_PARAMETERS, "~beam_divergence (double, 0.0031, rad, 0 to 0.1)")])
def test_help_lists_every_parameter_without_a_master(script, table, example):
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:1")  # nothing listens there
    out = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "..", "scripts", script), "--help"], env=env,
                         capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    assert "usage: rosrun aabb_body_filter %s" % script in out.stdout
    for row in table:
        line = next(l for l in out.stdout.splitlines() if l.strip().startswith("~%s (" % row["name"]))
        assert row["doc"] in line
        if row["unit"]:
            assert row["unit"] in line
    assert example in out.stdout
