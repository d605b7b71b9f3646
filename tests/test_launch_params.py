"""The shipped launch files give each node what the user's YAML files say, unless an arg says
otherwise, and no arg reads as required (roslaunch --dump-params and --ros-args, no master needed)."""
import subprocess

import pytest
import yaml

LAUNCHES = ["body_filter.launch", "body_filter_nodelet.launch"]
FILTER_YAML = {"time_field": "t", "sweep_stamp": "end", "sensor_frame": "os_sensor", "min_range": 0.3,
               "beam_divergence": 0.004}
PUBLISHER_YAML = {"base_frame": "odom", "boxes": "links", "ignore_links": ["os_sensor"]}


def roslaunch(*args):
    out = subprocess.run(["roslaunch", *args], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return out.stdout


def dumped(launch, *args):
    return yaml.safe_load(roslaunch("--dump-params", "aabb_body_filter", launch, *args))


@pytest.fixture
def user_files(tmp_path):
    filter_yaml, publisher_yaml = tmp_path / "filter.yaml", tmp_path / "publisher.yaml"
    yaml.safe_dump(FILTER_YAML, open(filter_yaml, "w"))
    yaml.safe_dump(PUBLISHER_YAML, open(publisher_yaml, "w"))
    return ["filter_config:=%s" % filter_yaml, "aabb_config:=%s" % publisher_yaml]


@pytest.mark.parametrize("launch", LAUNCHES)
def test_the_user_s_yaml_is_what_the_nodes_get(launch, user_files):
    params = dumped(launch, *user_files)
    for name, value in FILTER_YAML.items():
        assert params["/body_filter/" + name] == value, name
    for name, value in PUBLISHER_YAML.items():
        assert params["/aabb_publisher/" + name] == value, name


@pytest.mark.parametrize("launch", LAUNCHES)
def test_an_arg_given_wins_over_the_yaml(launch, user_files):
    params = dumped(launch, *user_files, "time_field:=time", "sweep_stamp:=start", "sensor_frame:=lidar",
                    "min_range:=1", "beam_divergence:=0.003", "base_frame:=base_link", "boxes:=shapes", "ignore_links:=[a, b]")
    assert [params["/body_filter/" + n] for n in ("time_field", "sweep_stamp", "sensor_frame", "min_range",
                                                     "beam_divergence")] == ["time", "start", "lidar", 1.0, 0.003]
    assert [params["/aabb_publisher/" + n] for n in ("base_frame", "boxes", "ignore_links")] == \
        ["base_link", "shapes", ["a", "b"]]


@pytest.mark.parametrize("launch", LAUNCHES + ["aabb_publisher.launch", "demo.launch"])
def test_no_arg_reads_as_required(launch):
    assert "Required Arguments" not in roslaunch("--ros-args", "aabb_body_filter", launch)
