"""The body-filter policy in the core (FilterSession): box selection, transforms asked for, pass or
drop with its reason, throttled warnings and the diagnostics report, for clouds and scans."""
import numpy as np
import pytest

from aabb_body_filter import _core
from clouds import Cloud
from aabb_body_filter.transforms import pose
from transforms_for_tests import as_found

S = 10 ** 9
BOX_MIN, BOX_SIZE = np.array([-1.0, -1.0, -1.0]), np.array([2.0, 2.0, 2.0])
POINTS = [[0.0, 0.0, 0.0], [5.0, 0.0, 0.0], [0.5, 0.5, 0.5]]


def session(**params):
    """A session testing containment alone unless asked (the ray test has its own tests)."""
    return _core.FilterSession(_core.FilterConfig.from_params(dict({"shadow_test": False}, **params)))


def cloud(points=POINTS, layout="velodyne"):
    c = Cloud(layout, len(points), 1, np.random.default_rng(0), xyz=points)
    return c, _core.CloudLayout(fields=c.fields, width=c.width, height=c.height, point_step=c.point_step,
                                row_step=c.row_step), c.buffer.tobytes()


def values(report):
    return dict(report[2])


def test_a_cloud_is_filtered_with_the_transform_it_asks_for():
    s = session()
    assert s.add_aabb(10 * S, "base_link", BOX_MIN, BOX_SIZE).verdict == _core.Verdict.OK
    c, layout, data = cloud()
    plan = s.plan_cloud(10 * S, "lidar", layout, data)
    assert plan.outcome.verdict == _core.Verdict.OK
    assert [(q.target_frame, q.source_frame, q.stamp_ns) for q in plan.queries] == [("base_link", "lidar", 10 * S)]
    # base <- lidar with the lidar at x = -4.5: lidar (5, 0, 0) is base (0.5, 0, 0), inside the box; the
    # other two points lie near base x = -4.5, outside. An identity transform would keep only the second.
    outcome, r = s.filter_cloud(plan, [as_found(pose(translation=(-4.5, 0, 0)))], layout, data)
    assert outcome.verdict == _core.Verdict.OK and r["width"] == 2
    assert r["data"] == c.points()[[0, 2]].tobytes()


def test_boxes_of_a_moving_sweep_are_posed_at_their_own_times():
    s = session(scan_duration=0.1)
    for dt in (-0.05, 0.02, 0.06, 0.2):
        s.add_aabb(int((10 + dt) * S), "base_link", BOX_MIN, BOX_SIZE)
    _, layout, data = cloud()
    plan = s.plan_cloud(10 * S, "lidar", layout, data)
    # the box before the sweep at its start, the two inside at their stamps, none after
    assert [q.stamp_ns for q in plan.queries] == [10 * S, int(10.02 * S), int(10.06 * S)]


def test_a_delayed_driver_s_stamp_is_moved_by_stamp_offset_before_boxes_and_transforms_are_found():
    """The cloud says 10.5 s; its sweep began at 10.0 s, when the only box (max_aabb_age 0.1) was made."""
    _, layout, data = cloud()
    for offset, verdict, stamps in ((0.0, _core.Verdict.DROP, []), (-0.5, _core.Verdict.OK, [10 * S])):
        s = session(scan_duration=0.0, max_aabb_age=0.1, stamp_offset=offset)
        s.add_aabb(10 * S, "base_link", BOX_MIN, BOX_SIZE)
        plan = s.plan_cloud(int(10.5 * S), "lidar", layout, data)
        assert plan.outcome.verdict == verdict
        assert [q.stamp_ns for q in plan.queries] == stamps
    scan = _core.ScanInfo(stamp_ns=int(10.5 * S), frame_id="laser", ranges=3, intensities=0, angle_min=0.0,
                          angle_increment=0.01, time_increment=0.0, range_min=0.1, range_max=10.0)
    s = session(scan_duration=0.0, max_aabb_age=0.1, stamp_offset=-0.5)
    s.add_aabb(10 * S, "base_link", BOX_MIN, BOX_SIZE)
    plan = s.plan_scan(scan)
    assert plan.outcome.verdict == _core.Verdict.OK and {q.stamp_ns for q in plan.queries} == {10 * S}


def test_no_box_stale_box_and_pass_through():
    _, layout, data = cloud()
    s = session()
    plan = s.plan_cloud(S, "lidar", layout, data)
    assert (plan.outcome.verdict, plan.outcome.reason, plan.queries) == (_core.Verdict.DROP, _core.Reason.NO_AABB, [])
    assert "no AABB received yet" in plan.outcome.warning
    s.add_aabb(S, "base_link", BOX_MIN, BOX_SIZE)
    plan = s.plan_cloud(5 * S, "lidar", layout, data)
    assert (plan.outcome.verdict, plan.outcome.reason) == (_core.Verdict.DROP, _core.Reason.STALE_AABB)
    assert values(s.report())["dropped: stale_aabb"] == "1"

    passing = session(on_missing_aabb="pass")
    plan = passing.plan_cloud(S, "lidar", layout, data)
    assert (plan.outcome.verdict, plan.outcome.reason) == (_core.Verdict.PASS, _core.Reason.NO_AABB)
    assert "UNFILTERED" in plan.outcome.warning
    assert values(passing.report())["messages passed unfiltered"] == "1"
    with pytest.raises(RuntimeError):
        passing.filter_cloud(plan, [], layout, data)


def test_invalid_boxes_are_dropped_and_counted():
    s = session()
    for frame, lo, size, why in [("", BOX_MIN, BOX_SIZE, "frame_id"),
                                 ("base_link", [np.nan, 0, 0], BOX_SIZE, "non-finite"),
                                 ("base_link", BOX_MIN, [1, -1, 1], "negative"),
                                 ("base_link", [1e308, 0, 0], [1.7e308, 1, 1], "overflows")]:
        outcome = s.add_aabb(S, frame, lo, size)
        assert (outcome.verdict, outcome.reason) == (_core.Verdict.DROP, _core.Reason.INVALID_AABB)
        assert why in session().add_aabb(S, frame, lo, size).warning  # a fresh session: not throttled
    assert values(s.report())["dropped: invalid_aabb"] == "4"
    _, layout, data = cloud()
    assert s.plan_cloud(S, "lidar", layout, data).outcome.reason == _core.Reason.NO_AABB


def test_a_missing_or_broken_transform_drops_the_cloud():
    s = session()
    s.add_aabb(S, "base_link", BOX_MIN, BOX_SIZE)
    _, layout, data = cloud()
    plan = s.plan_cloud(S, "lidar", layout, data)
    outcome, r = s.filter_cloud(plan, ["lookup would require extrapolation"], layout, data)
    assert (outcome.verdict, outcome.reason, r) == (_core.Verdict.DROP, _core.Reason.TF, None)
    assert "base_link <- lidar at 1.000" in outcome.warning and "extrapolation" in outcome.warning
    outcome, _ = s.filter_cloud(plan, [(0, 0, 0, 0, 0, 0, 0)], layout, data)  # a quaternion without direction
    assert outcome.reason == _core.Reason.TF
    outcome, _ = s.filter_cloud(plan, [], layout, data)
    assert outcome.reason == _core.Reason.TF
    assert outcome.warning == "", "the second warning of a kind within 5 s is throttled"
    assert values(s.report())["dropped: tf"] == "3"


def test_a_malformed_cloud_is_dropped_before_any_transform_is_asked_for():
    s = session()
    s.add_aabb(S, "base_link", BOX_MIN, BOX_SIZE)
    _, layout, data = cloud()
    plan = s.plan_cloud(S, "lidar", layout, data[:-1])
    assert (plan.outcome.verdict, plan.outcome.reason, plan.queries) == (_core.Verdict.DROP, _core.Reason.MALFORMED_CLOUD, [])
    assert "data length" in plan.outcome.warning


def test_the_time_field_gives_the_sweep():
    s = session(time_field="t")
    for dt in (0.0, 0.06, 0.3):
        s.add_aabb(int((10 + dt) * S), "base_link", BOX_MIN, BOX_SIZE)
    c = Cloud("ouster", 3, 1, np.random.default_rng(0), xyz=POINTS)
    c.set_field("t", [0, 20_000_000, 40_000_000])  # 0..40 ms
    layout = _core.CloudLayout(fields=c.fields, width=3, height=1, point_step=48, row_step=144)
    data = c.buffer.tobytes()
    plan = s.plan_cloud(10 * S, "lidar", layout, data)
    assert [q.stamp_ns for q in plan.queries] == [10 * S]  # 10.06 is after the 40 ms sweep and its 10 ms ~motion_tolerance
    plan = session(time_field="nope").plan_cloud(10 * S, "lidar", layout, data)
    assert "has no 'nope' field; using ~scan_duration" in plan.outcome.warning
    assert "no AABB received yet" in plan.outcome.warning, "the drop is logged too"


def half_circle_scan(s, time_increment):
    """A 181-beam scan of returns at 2 m through session s, with a box [1, 3] x [-0.5, 0.5] in front
    of it: (plan, outcome, ranges out, removed ranges, the beams whose return is in the box)."""
    s.add_aabb(S, "base_link", [1.0, -0.5, -0.1], [2.0, 1.0, 0.2])
    n = 181
    ranges = np.full(n, 2.0, np.float32)
    info = _core.ScanInfo(stamp_ns=S, frame_id="laser", ranges=n, intensities=0, angle_min=-np.pi / 2,
                          angle_increment=np.pi / (n - 1), time_increment=time_increment, range_min=0.1,
                          range_max=30.0)
    plan = s.plan_scan(info)
    outcome, out, removed = s.filter_scan(plan, [as_found(np.eye(4))] * len(plan.queries), info, ranges,
                                          return_removed=True)
    angles = -np.pi / 2 + np.arange(n) * np.pi / (n - 1)
    return plan, outcome, out, removed, np.abs(2.0 * np.sin(angles)) <= 0.5


def test_scans_ask_for_the_first_and_last_beam_and_are_filtered():
    plan, outcome, out, removed, inside = half_circle_scan(session(publish_removed=True), 1e-4)
    ranges = np.full(len(out), 2.0, np.float32)
    assert [q.stamp_ns for q in plan.queries] == [S, S + 18_000_000]
    assert outcome.verdict == _core.Verdict.OK
    np.testing.assert_array_equal(np.isnan(out), inside)
    np.testing.assert_array_equal(removed[inside], ranges[inside])
    assert np.isnan(removed[~inside]).all()


@pytest.mark.parametrize("change, why", [
    (dict(intensities=3), "different lengths"),
    (dict(angle_increment=float("inf")), "angle_min or angle_increment"),
    (dict(time_increment=1e30), "time_increment"),
])
def test_malformed_scans(change, why):
    s = session()
    s.add_aabb(S, "base_link", BOX_MIN, BOX_SIZE)
    fields = dict(stamp_ns=S, frame_id="laser", ranges=10, intensities=10, angle_min=0.0, angle_increment=0.1,
                  time_increment=0.0, range_min=0.0, range_max=10.0)
    fields.update(change)
    plan = s.plan_scan(_core.ScanInfo(**fields))
    assert (plan.outcome.verdict, plan.outcome.reason) == (_core.Verdict.DROP, _core.Reason.MALFORMED_SCAN)
    assert why in plan.outcome.warning


def test_a_box_from_the_future_is_dropped_and_does_not_poison_the_history():
    s = session(max_clock_skew=2.0)
    now = _core.Arrival(now_ns=100 * S)
    outcome = s.add_aabb(3700 * S, "base_link", BOX_MIN, BOX_SIZE, arrival=now)
    assert (outcome.verdict, outcome.reason) == (_core.Verdict.DROP, _core.Reason.FUTURE_AABB)
    assert "3600.000 s after ROS time now" in outcome.warning
    assert s.add_aabb(int(101.5 * S), "base_link", BOX_MIN, BOX_SIZE, arrival=now).verdict == _core.Verdict.OK
    _, layout, data = cloud()
    # The boxes after it still count: 20 Hz for a second, then a cloud at the last one.
    for k in range(20):
        t = 100 * S + k * S // 20
        assert s.add_aabb(t, "base_link", BOX_MIN, BOX_SIZE, arrival=_core.Arrival(now_ns=t)).verdict == _core.Verdict.OK
    plan = s.plan_cloud(100 * S + 19 * S // 20, "lidar", layout, data, arrival=_core.Arrival(now_ns=101 * S))
    assert plan.outcome.verdict == _core.Verdict.OK
    assert values(s.report())["dropped: future_aabb"] == "1"


def test_a_jump_back_of_ros_time_forgets_the_boxes_with_one_warning():
    s = session(aabb_history=60.0, max_aabb_age=100.0)
    _, layout, data = cloud()
    for t in (100, 101, 102):
        s.add_aabb(t * S, "base_link", BOX_MIN, BOX_SIZE, arrival=_core.Arrival(now_ns=t * S))
    # Time jumps back 30 s: the old boxes are not used, though max_aabb_age would allow them.
    plan = s.plan_cloud(72 * S, "lidar", layout, data, arrival=_core.Arrival(now_ns=72 * S))
    assert (plan.outcome.verdict, plan.outcome.reason) == (_core.Verdict.DROP, _core.Reason.NO_AABB)
    assert "ROS time jumped back 30.000 s" in plan.outcome.warning and "forgetting 3 stored AABB(s)" in plan.outcome.warning
    assert "no AABB received yet" in plan.outcome.warning, "throttles are forgotten too"
    outcome = s.add_aabb(72 * S, "base_link", BOX_MIN, BOX_SIZE, arrival=_core.Arrival(now_ns=72 * S))
    assert outcome.verdict == _core.Verdict.OK and outcome.warning == "", "one warning per jump"
    plan = s.plan_cloud(72 * S, "lidar", layout, data, arrival=_core.Arrival(now_ns=72 * S + S // 10))
    assert plan.outcome.verdict == _core.Verdict.OK and [q.stamp_ns for q in plan.queries] == [72 * S]
    assert values(s.report())["ROS time jumps back"] == "1"
    # Threads reading the clock in turn step back a little: no jump.
    s.plan_cloud(72 * S, "lidar", layout, data, arrival=_core.Arrival(now_ns=72 * S + S // 20))
    assert values(s.report())["ROS time jumps back"] == "1"


def test_transforms_left_out_of_tf_for_being_ahead_are_counted_with_one_warning_per_period():
    s = session(max_clock_skew=0.5)
    assert s.config.max_clock_skew_ns == 500_000_000
    first = s.transforms_ahead(2)
    assert first == ("body_filter: ignoring 2 transform(s) stamped more than ~max_clock_skew 0.500 s after ROS time "
                     "now (sent before ROS time jumped back, or by a clock ahead)")
    assert s.transforms_ahead(1) == "", "throttled"
    assert values(s.report())["transforms stamped beyond ~max_clock_skew"] == "3"
    c = _core.PublisherCounters(rate_hz=20.0)
    c.transforms_ahead(4)
    assert dict(c.report()[2])["transforms stamped beyond ~max_clock_skew"] == "4"
    c.dropped_for_slow_subscriber()
    c.dropped_for_slow_subscriber()
    assert dict(c.report()[2])["messages dropped for subscribers reading too slowly"] == "2"
    assert _core.transforms_ahead_warning("aabb_publisher", 4, 2.0).startswith(
        "aabb_publisher: ignoring 4 transform(s) stamped more than ~max_clock_skew 2.000 s")


def test_gaps_in_header_seq_are_counted_as_lost_to_the_queue():
    s = session()
    _, layout, data = cloud()
    warnings = [s.plan_cloud(S, "lidar", layout, data, arrival=_core.Arrival(now_ns=S, publisher="/os_cloud",
                                                                              seq=seq)).outcome.warning
                for seq in (5, 6, 9, 10)]
    assert "2 cloud(s) from /os_cloud lost before the filter (header.seq 6 -> 9)" in warnings[2]
    v = values(s.report())
    assert (v["messages in"], v["dropped: queue"], v["dropped: no_aabb"]) == ("6", "2", "4")
    # another publisher, a restarted one (seq back to 0) and a constant seq count nothing
    for publisher, seq in [("/other", 100), ("/os_cloud", 0), ("/os_cloud", 0), ("/os_cloud", 1)]:
        s.plan_cloud(S, "lidar", layout, data, arrival=_core.Arrival(now_ns=S, publisher=publisher, seq=seq))
    assert values(s.report())["dropped: queue"] == "2"


@pytest.mark.parametrize("layout, field, values_of", [
    ("ouster", "t", lambda stamp_s, dt: np.array(dt) * 1e9),                  # ns from the stamp
    ("velodyne", "time", lambda stamp_s, dt: np.array(dt)),                   # s from the stamp
    ("hesai", "timestamp", lambda stamp_s, dt: stamp_s + np.array(dt)),       # absolute s
    ("livox", "timestamp", lambda stamp_s, dt: (stamp_s + np.array(dt)) * 1e9),  # absolute ns
])
@pytest.mark.parametrize("stamp_s", [1.7e9, 30.0])
def test_per_point_times_from_the_stamp_or_absolute(layout, field, values_of, stamp_s):
    stamp = int(stamp_s * S)
    s = session(time_field=field)
    for dt in (-0.2, 0.05, 0.3):
        s.add_aabb(stamp + int(dt * S), "base_link", BOX_MIN, BOX_SIZE)
    c = Cloud(layout, 3, 1, np.random.default_rng(0), xyz=POINTS)
    c.set_field(field, values_of(stamp_s, [0.0, 0.04, 0.08]))
    lay = _core.CloudLayout(fields=c.fields, width=3, height=1, point_step=c.point_step, row_step=c.row_step)
    plan = s.plan_cloud(stamp, "lidar", lay, c.buffer.tobytes())
    # the box before the sweep at its start, the one at +50 ms; not the one at +300 ms
    stamps = [q.stamp_ns for q in plan.queries]
    assert len(stamps) == 2 and abs(stamps[0] - stamp) < 1000 and abs(stamps[1] - (stamp + S // 20)) < 1000


def test_absolute_times_far_from_the_stamp_are_a_malformed_cloud():
    s = session(time_field="timestamp")
    s.add_aabb(S, "base_link", BOX_MIN, BOX_SIZE)
    c = Cloud("hesai", 3, 1, np.random.default_rng(0), xyz=POINTS)
    c.set_field("timestamp", [1.7e9, 1.7e9, 1.7e9])
    lay = _core.CloudLayout(fields=c.fields, width=3, height=1, point_step=c.point_step, row_step=c.row_step)
    plan = s.plan_cloud(10 ** 6 * S, "lidar", lay, c.buffer.tobytes())
    assert plan.outcome.reason == _core.Reason.MALFORMED_CLOUD and "neither times from the stamp" in plan.outcome.warning


def test_claimed_rows_without_bytes_are_rejected_at_once():
    s = session()
    s.add_aabb(S, "base_link", BOX_MIN, BOX_SIZE)
    c, _, _ = cloud()
    lay = _core.CloudLayout(fields=c.fields, width=0, height=4_000_000_000, point_step=c.point_step, row_step=0)
    plan = s.plan_cloud(S, "lidar", lay, b"")
    assert plan.outcome.reason == _core.Reason.MALFORMED_CLOUD and "row_step 0" in plan.outcome.warning


def test_aabb_publisher_diagnostics():
    c = _core.PublisherCounters(rate_hz=20.0, window_s=5.0, start_s=0.0)
    c.missing(["leg", "head"])
    level, summary, kv = c.report(1.0)
    assert (level, summary) == (2, "no AABB in the last 1.0 s: no transform to the base frame for leg, head")
    assert dict(kv)["frames missing"] == "leg, head"
    for t in range(2, 8):  # 20 turns a second, every box on time
        for _ in range(20):
            c.turn(0.01)
            c.published(0.002, 0.01)
        level, summary, kv = c.report(float(t))
    assert (level, summary) == (0, "publishing"), "the missing links at start-up are forgotten"
    assert dict(kv)["AABB rate (Hz)"] == "20.000" and dict(kv)["frames missing"] == "none"
    for t in range(8, 14):  # turns of 80 ms at 20 Hz: 12.5 boxes a second at most
        for _ in range(12):
            c.turn(0.08)
            c.published(0.08, 0.01)
        level, summary, _ = c.report(float(t))
    assert level == 1 and summary.startswith("cannot keep ~rate 20.0 Hz: 12.0 AABB/s, 60 of 60 turns late")
    level, summary, _ = c.report(30.0)
    assert (level, summary) == (1, "no AABB in the last 17.0 s: the robot state (tf) did not change")


def test_session_retune_takes_effect_on_the_next_cloud_and_keeps_a_rejected_change_out():
    layout = _core.CloudLayout([("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)], 2, 1, 12, 24)
    data = np.array([[0, 0, 0], [5, 0, 0]], np.float32).tobytes()
    session = _core.FilterSession(_core.FilterConfig.from_params({"shadow_test": False}))
    session.add_aabb(1000, "base_link", [-1, -1, -1], [2, 2, 2])
    identity = (0, 0, 0, 0, 0, 0, 1)

    def kept():
        plan = session.plan_cloud(1000, "base_link", layout, data)
        outcome, result = session.filter_cloud(plan, [identity] * len(plan.queries), layout, data)
        return np.frombuffer(result["data"], np.float32).reshape(-1, 3)[:, 0].tolist()

    assert kept() == [5.0]
    assert session.retune({"invert": True}).invert
    assert kept() == [0.0]
    with pytest.raises(ValueError):
        session.retune({"invert": False, "on_missing_aabb": "sometimes"})
    assert session.config.invert and kept() == [0.0]  # nothing of the rejected change was applied



def test_invert_applies_to_scans_too():
    _, outcome, out, _, inside = half_circle_scan(session(invert=True), 0.0)
    assert outcome.verdict == _core.Verdict.OK and 0 < inside.sum() < len(out)
    np.testing.assert_array_equal(np.isnan(out), ~inside)  # only the beams in the box are kept
