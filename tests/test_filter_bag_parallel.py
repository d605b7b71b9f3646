"""Many bags through GNU parallel, as docs/filter_bag.md gives the commands: every good bag's output is
what one run of filter_bag writes, and a bag that fails fails the batch, named in parallel's job log."""
import csv
import os
import shutil
import subprocess

import pytest
import rosbag

from aabb_body_filter.filter_bag_cli import main
from robot_bags import write_robot_bag

URDF = os.path.join(os.path.dirname(__file__), "urdf", "one_leg.urdf")
pytestmark = pytest.mark.skipif(shutil.which("parallel") is None, reason="GNU parallel (Debian's parallel) is missing")


def raw_messages(path):
    with rosbag.Bag(path) as bag:
        return [(topic, msg[1], t.to_nsec()) for topic, msg, t in bag.read_messages(raw=True)]


def folder_of_bags(tmp_path):
    """bags/a.bag, bags/b.bag (robots' recordings of different lengths) and bags/broken.bag (not a bag);
    the good ones' outputs of one run each, for comparison."""
    bags = tmp_path / "bags"
    bags.mkdir()
    expected = {}
    for name, seconds in (("a", 2.0), ("b", 3.0)):
        path = str(bags / (name + ".bag"))
        write_robot_bag(path, seconds=seconds)
        single = str(tmp_path / (name + "_single.bag"))
        assert main([path, single, "--urdf", URDF, "--quiet"]) == 0
        expected[name] = raw_messages(single)
    (bags / "broken.bag").write_text("not a bag")
    return expected


def failed_jobs(joblog):
    with open(joblog) as log:
        return sorted(row["Command"] for row in csv.DictReader(log, delimiter="\t") if row["Exitval"] != "0")


def test_a_folder_of_bags_on_one_machine(tmp_path):
    expected = folder_of_bags(tmp_path)
    (tmp_path / "filtered").mkdir()
    done = subprocess.run(
        "parallel --jobs 50%% --joblog filtered/jobs.log rosrun aabb_body_filter filter_bag {} filtered/{/} "
        "--urdf %s --quiet ::: bags/*.bag" % URDF, shell=True, cwd=str(tmp_path), capture_output=True, text=True,
        timeout=600)
    assert done.returncode == 1, done.stderr  # GNU parallel's exit status: how many jobs failed
    assert "filter_bag: error: cannot read bags/broken.bag" in done.stderr
    failed = failed_jobs(str(tmp_path / "filtered" / "jobs.log"))
    assert len(failed) == 1 and "bags/broken.bag" in failed[0], failed
    for name, messages in expected.items():
        assert raw_messages(str(tmp_path / "filtered" / (name + ".bag"))) == messages, name
    assert not (tmp_path / "filtered" / "broken.bag").exists()


def test_the_many_machines_command_runs_here_with_this_machine_as_its_host(tmp_path):
    """The --sshlogin form with ":" (GNU parallel's name for this machine): the files it would send and
    bring back are where the command expects them."""
    expected = folder_of_bags(tmp_path)
    done = subprocess.run(
        "parallel --sshlogin 2/: --joblog jobs.log --basefile %s --transferfile {} --return {.}_filtered.bag "
        "--cleanup 'rosrun aabb_body_filter filter_bag {} {.}_filtered.bag --urdf %s --quiet' ::: bags/*.bag"
        % (URDF, URDF), shell=True, cwd=str(tmp_path), capture_output=True, text=True, timeout=600)
    assert done.returncode == 1, done.stderr
    assert [c for c in failed_jobs(str(tmp_path / "jobs.log")) if "bags/broken.bag" in c]
    for name, messages in expected.items():
        assert raw_messages(str(tmp_path / "bags" / (name + "_filtered.bag"))) == messages, name
