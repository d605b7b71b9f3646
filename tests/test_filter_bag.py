"""filter_bag without a master: a robot's bag filtered offline, everything else copied byte for byte,
the counters, and every error before anything is written."""
import json
import os

import numpy as np
import pytest
import rosbag
import yaml

from aabb_body_filter.filter_bag_cli import load_params, main
from robot_bags import START, write_robot_bag

URDF = os.path.join(os.path.dirname(__file__), "urdf", "one_leg.urdf")


def messages(path, raw=True):
    with rosbag.Bag(path) as bag:
        return [(topic, msg if not raw else msg[1], t.to_nsec()) for topic, msg, t in bag.read_messages(raw=raw)]


def connection_headers(path):
    with rosbag.Bag(path) as bag:
        return {m.topic: m.connection_header for m in bag.read_messages(return_connection_header=True)}


def test_filters_clouds_and_scans_and_copies_the_rest(tmp_path):
    bag = str(tmp_path / "in.bag")
    cloud = write_robot_bag(bag)
    out, report = str(tmp_path / "out.bag"), str(tmp_path / "report.json")
    assert main([bag, out, "--urdf", URDF, "--report", report, "--quiet"]) == 0
    before, after = messages(bag), messages(out)
    others = [m for m in before if m[0] not in ("/points", "/scan")]
    assert [m for m in after if m[0] not in ("/points", "/scan")] == others  # same bytes, same record times
    assert connection_headers(out) == connection_headers(bag)
    clouds_in = [m for m in messages(bag, raw=False) if m[0] == "/points"]
    clouds_out = {t: msg for topic, msg, t in messages(out, raw=False) if topic == "/points"}
    far = cloud.points()[0].tobytes()
    removed = 0
    for _, msg, t in clouds_in:
        if t not in clouds_out:  # the first ones, before aabb_publisher's first box
            assert t < (START + 0.5) * 1e9
            continue
        got = clouds_out[t]
        rows = np.frombuffer(got.data, np.uint8).reshape(-1, got.point_step)
        assert rows[0].tobytes() == far and got.header == msg.header and got.fields == msg.fields
        assert all(any((r == c).all() for c in cloud.points()) for r in rows)  # kept points are input points
        removed += msg.width - got.width
    assert removed > 0
    scans_out = [msg for topic, msg, _ in messages(out, raw=False) if topic == "/scan"]
    assert any(np.isnan(s.ranges).any() for s in scans_out) and all(
        np.isnan(s.ranges).sum() < len(s.ranges) for s in scans_out)
    counters = json.loads(open(report).read())["topics"]
    assert set(counters) == {"/points", "/scan"}
    points = counters["/points"]
    assert int(points["messages in"]) == len(clouds_in)
    assert int(points["messages out"]) == len(clouds_out)
    assert int(points["messages in"]) - int(points["messages out"]) == int(points["dropped: no_aabb"])
    assert not [f for f in os.listdir(tmp_path) if "partial" in f]


def test_a_transform_stamped_beyond_the_skew_is_left_out_as_aabb_publisher_does(tmp_path):
    import rospy
    from tf2_msgs.msg import TFMessage
    from robot_bags import transform
    clean, ahead = str(tmp_path / "clean.bag"), str(tmp_path / "ahead.bag")
    write_robot_bag(clean, seconds=2.0, scans=False)
    recorded = rospy.Time.from_sec(START + 1.005)  # the leg's pose 10 s ahead: kept, no new box for 10 s
    write_robot_bag(ahead, seconds=2.0, scans=False, extra=[
        ("/tf", TFMessage([transform("base_link", "leg", recorded + rospy.Duration(10.0), (0.2, 0, 0))]), recorded)])
    outputs = []
    for bag in (clean, ahead):
        out, report = bag + ".out", bag + ".json"
        assert main([bag, out, "--urdf", URDF, "--report", report, "--quiet"]) == 0
        outputs.append([m for m in messages(out) if m[0] == "/points"])
        warnings = json.loads(open(report).read())["warnings"]
    assert outputs[0] == outputs[1] and len(outputs[0]) > 10
    assert any(w.startswith("aabb_publisher: ignoring 1 transform(s) stamped more than ~max_clock_skew 2.000 s")
               for w in warnings), warnings


def test_suffix_keeps_the_originals(tmp_path):
    bag = str(tmp_path / "in.bag")
    write_robot_bag(bag, seconds=1.0, scans=False)
    out = str(tmp_path / "out.bag")
    assert main([bag, out, "--urdf", URDF, "--suffix", "_filtered", "--topics", "/points", "--quiet"]) == 0
    after = messages(out)
    assert [m for m in after if m[0] != "/points_filtered"] == messages(bag)
    assert len([m for m in after if m[0] == "/points_filtered"]) > 0
    with rosbag.Bag(out) as b:
        assert b.get_type_and_topic_info().topics["/points_filtered"].msg_type == "sensor_msgs/PointCloud2"


def test_recorded_boxes_are_used_when_asked(tmp_path):
    from aabb_body_filter.msg import AABB
    import rospy
    boxes = []
    for k in range(20):
        box = AABB()
        box.header.frame_id, box.header.stamp = "base_link", rospy.Time.from_sec(START + 0.05 * k)
        box.aabb_min.x = box.aabb_min.y = box.aabb_min.z = -10.0
        box.aabb_size.x = box.aabb_size.y = box.aabb_size.z = 20.0
        boxes.append(("/aabb", box, box.header.stamp))
    bag = str(tmp_path / "in.bag")
    write_robot_bag(bag, seconds=1.0, scans=False, extra=boxes)
    out = str(tmp_path / "out.bag")
    assert main([bag, out, "--use-recorded-boxes", "--quiet"]) == 0
    clouds = [msg for topic, msg, _ in messages(out, raw=False) if topic == "/points"]
    assert clouds and all(c.width == 0 for c in clouds)  # the recorded box holds everything


def test_recorded_body_shapes_win_over_recorded_boxes(tmp_path):
    from aabb_body_filter.msg import AABB, BodyShape, BodyShapes
    from shape_msgs.msg import SolidPrimitive
    import rospy
    extra = []
    for k in range(20):
        stamp = rospy.Time.from_sec(START + 0.05 * k)
        box = AABB()
        box.header.frame_id, box.header.stamp = "base_link", stamp
        box.aabb_min.x = box.aabb_min.y = box.aabb_min.z = -10.0
        box.aabb_size.x = box.aabb_size.y = box.aabb_size.z = 20.0
        ball = BodyShape(link="ball", primitive=SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[20.0]))
        ball.pose.position.x, ball.pose.orientation.w = 100.0, 1.0  # far from every point
        shapes = BodyShapes(shapes=[ball])
        shapes.header.frame_id, shapes.header.stamp = "base_link", stamp
        extra += [("/body_shapes", shapes, stamp), ("/aabb", box, stamp)]
    bag = str(tmp_path / "in.bag")
    cloud = write_robot_bag(bag, seconds=1.0, scans=False, extra=extra)
    out = str(tmp_path / "out.bag")
    assert main([bag, out, "--use-recorded-boxes", "--quiet"]) == 0
    clouds = [msg for topic, msg, _ in messages(out, raw=False) if topic == "/points"]
    assert clouds and all(c.width == cloud.width for c in clouds)  # the shapes, far away, hold nothing


@pytest.mark.parametrize("make_args, message", [
    (lambda d: [d["bag"], d["out"], "--urdf", d["missing"]], "cannot read the URDF"),
    (lambda d: [d["unindexed"], d["out"], "--urdf", URDF], "not indexed"),
    (lambda d: [d["bag"], d["out"], "--urdf", URDF, "--topics", "/joint_states"], "not PointCloud2 or LaserScan"),
    (lambda d: [d["bag"], d["out"], "--urdf", URDF, "--params", d["bad_params"]],
     "~tf_timeout: got 'soon' (a string); expected a number in [0.0, 10.0] s"),
    (lambda d: [d["bag"], d["out"], "--urdf", URDF, "--params", d["unknown_params"]],
     "unknown.yaml: unknown parameters (neither aabb_publisher's nor body_filter's): ~tf_timout (did you mean "
     "~tf_timeout?)"),
    (lambda d: [d["bag"], d["out"], "--urdf", d["other_robot"]], "never name"),
    (lambda d: [d["bag"], d["out"], "--use-recorded-boxes"], "no aabb_body_filter/AABB"),
    (lambda d: [d["bag"], d["out"], "--urdf", d["mesh_robot"]], "mesh.urdf: link 'base_link': mesh file:///nowhere/gone.stl"),
    (lambda d: [d["bag"], d["out"], "--urdf", URDF, "--suffix", " filtered"], "not a legal topic name"),
])
def test_errors_come_before_any_output(tmp_path, capsys, make_args, message):
    d = {"bag": str(tmp_path / "in.bag"), "out": str(tmp_path / "out.bag"), "missing": str(tmp_path / "none.urdf"),
         "unindexed": str(tmp_path / "cut.bag"), "bad_params": str(tmp_path / "bad.yaml"),
         "unknown_params": str(tmp_path / "unknown.yaml"), "other_robot": str(tmp_path / "other.urdf"),
         "mesh_robot": str(tmp_path / "mesh.urdf")}
    write_robot_bag(d["bag"], seconds=0.5)
    data = open(d["bag"], "rb").read()
    open(d["unindexed"], "wb").write(data[:len(data) // 2])
    yaml.safe_dump({"tf_timeout": "soon"}, open(d["bad_params"], "w"))
    yaml.safe_dump({"tf_timout": 0.1}, open(d["unknown_params"], "w"))
    open(d["other_robot"], "w").write('<robot name="r"><link name="arm"><collision><geometry><box size="1 1 1"/>'
                                      '</geometry></collision></link></robot>')
    open(d["mesh_robot"], "w").write('<robot name="r"><link name="base_link"><collision><geometry>'
                                     '<mesh filename="file:///nowhere/gone.stl"/></geometry></collision></link></robot>')
    assert main(make_args(d) + ["--quiet"]) == 1
    assert message in capsys.readouterr().err
    assert sorted(os.listdir(tmp_path)) == sorted(["in.bag", "cut.bag", "bad.yaml", "unknown.yaml", "other.urdf",
                                                   "mesh.urdf"])


@pytest.mark.parametrize("where, message", [
    (lambda d: [d["bag"], d["nowhere"] + "/out.bag"], "output %(nowhere)s/out.bag: no folder %(nowhere)s"),
    (lambda d: [d["bag"], d["out"], "--report", d["nowhere"] + "/r.json"], "--report %(nowhere)s/r.json: no folder"),
    (lambda d: [d["bag"], d["out"], "--report", d["folder"]], "--report %(folder)s is a folder, not a file"),
])
def test_a_path_that_cannot_be_written_stops_it_with_one_line_before_anything_is_read(tmp_path, capsys, where, message):
    d = {"bag": str(tmp_path / "in.bag"), "out": str(tmp_path / "out.bag"), "nowhere": str(tmp_path / "nowhere"),
         "folder": str(tmp_path)}
    write_robot_bag(d["bag"], seconds=0.5)
    assert main(where(d) + ["--urdf", URDF, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("filter_bag: error: " + message % d) and len(err.splitlines()) == 1, err
    assert sorted(os.listdir(tmp_path)) == ["in.bag"]


def test_parameters_keyed_by_node_as_robots_keep_them(tmp_path):
    path = tmp_path / "robot.yaml"
    yaml.safe_dump({"body_filter": {"invert": True, "min_range": 0.2}, "/aabb_publisher": {"shape_padding": 0.01},
                    "tf_timeout": 0.3}, open(path, "w"))
    publisher, filtering, _ = load_params([str(path)])
    assert (filtering.invert, filtering.min_range, filtering.tf_timeout, publisher.shape_padding) == (True, 0.2, 0.3, 0.01)


def run_cli(args, stderr_tty):
    """filter_bag in a child process, its stderr a terminal or a pipe; returns (exit code, stderr)."""
    import pty
    import subprocess
    import sys
    command = [sys.executable, "-c", "import sys; from aabb_body_filter.filter_bag_cli import load_params, main; sys.exit(main())"]
    if not stderr_tty:
        p = subprocess.run(command + args, capture_output=True, timeout=60)
        return p.returncode, p.stderr
    master, slave = pty.openpty()
    p = subprocess.Popen(command + args, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    err = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        err += chunk
    os.close(master)
    return p.wait(timeout=60), err


def test_progress_bar_on_a_terminal_only(tmp_path):
    bag = str(tmp_path / "in.bag")
    write_robot_bag(bag, seconds=1.0)
    args = [bag, str(tmp_path / "out.bag"), "--urdf", URDF]
    code, err = run_cli(args, stderr_tty=True)
    assert code == 0 and b"msg/s" in err and b"MB/s" in err and b"100%" in err
    code, err = run_cli(args, stderr_tty=False)
    assert code == 0 and err == b""


@pytest.mark.parametrize("link", [None, "symlink", "hardlink"])
def test_an_output_that_is_the_input_is_refused_before_anything_is_written(tmp_path, capsys, link):
    bag = str(tmp_path / "in.bag")
    write_robot_bag(bag, seconds=0.5)
    before = open(bag, "rb").read()
    out = bag
    if link == "symlink":
        out = str(tmp_path / "alias.bag")
        os.symlink(bag, out)
    elif link == "hardlink":
        out = str(tmp_path / "same.bag")
        os.link(bag, out)
    with pytest.raises(SystemExit) as exited:
        main([bag, out, "--urdf", URDF, "--quiet"])
    assert exited.value.code == 2
    assert "is the input" in capsys.readouterr().err
    assert open(bag, "rb").read() == before
    assert sorted(os.listdir(tmp_path)) == sorted({"in.bag", os.path.basename(out)})


def test_recorded_attached_shapes_join_the_urdf_s_body(tmp_path):
    import rospy
    from aabb_body_filter.msg import BodyShape, BodyShapes

    def attached(link, t):
        shape = BodyShape(link=link)
        shape.pose.orientation.w = 1.0
        shape.primitive.type, shape.primitive.dimensions = 2, [10.0]  # a sphere holding everything recorded
        return "/robot/attached_shapes", BodyShapes(shapes=[shape]), rospy.Time.from_sec(START + t)

    bag, out, report = (str(tmp_path / name) for name in ("in.bag", "out.bag", "report.json"))
    write_robot_bag(bag, seconds=2.0, scans=False, extra=[attached("nowhere", 0.2), attached("foot", 1.0)])
    assert main([bag, out, "--urdf", URDF, "--report", report, "--quiet"]) == 0
    clouds = [(t, msg) for topic, msg, t in messages(out, raw=False) if topic == "/points"]
    before = [msg.width for t, msg in clouds if t < (START + 1.0) * 1e9]
    after = [msg.width for t, msg in clouds if t > (START + 1.2) * 1e9]
    assert before and min(before) > 0  # the far point at least: the refused set attached nothing
    assert after and max(after) == 0
    warnings = json.loads(open(report).read())["warnings"]
    assert any("attached_shapes refused" in w and "no link 'nowhere'" in w for w in warnings)


def test_extra_shapes_from_the_parameters_join_the_body(tmp_path):
    bag, out, params = (str(tmp_path / name) for name in ("in.bag", "out.bag", "params.yaml"))
    write_robot_bag(bag, seconds=1.0, scans=False)
    yaml.safe_dump({"extra_shapes": [{"link": "foot", "type": "sphere", "dimensions": [10.0]}]}, open(params, "w"))
    assert main([bag, out, "--urdf", URDF, "--params", params, "--quiet"]) == 0
    clouds = [msg for topic, msg, _ in messages(out, raw=False) if topic == "/points"]
    assert clouds and all(c.width == 0 for c in clouds)
    yaml.safe_dump({"extra_shapes": [{"link": "nowhere", "type": "sphere", "dimensions": [1.0]}]}, open(params, "w"))
    assert main([bag, str(tmp_path / "out2.bag"), "--urdf", URDF, "--params", params, "--quiet"]) != 0
