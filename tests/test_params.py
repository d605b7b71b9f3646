"""Parameters are checked once, in the core: a wrong type or range is one line naming it, never coerced."""
import math

import pytest

from aabb_body_filter import _core

FILTER_CASES = [
    ({"invert": "false"}, "~invert: got 'false' (a string); expected true or false (a bool)"),
    ({"keep_organized": 1}, "~keep_organized: got 1 (an integer); expected true or false (a bool)"),
    ({"queue_size": 2.7}, "~queue_size: got 2.7 (a double); expected an integer in [1, 100]"),
    ({"queue_size": 0}, "~queue_size: got 0 (an integer); expected an integer in [1, 100]"),
    ({"queue_size": True}, "~queue_size: got true (a bool); expected an integer in [1, 100]"),
    ({"scan_duration": -0.1}, "~scan_duration: got -0.1 (a double); expected a number in [0.0, 60.0] s"),
    ({"scan_duration": math.inf}, "~scan_duration: got .inf (a double); expected a number in [0.0, 60.0] s"),
    ({"tf_timeout": 1e10}, "~tf_timeout: got 10000000000.0 (a double); expected a number in [0.0, 10.0] s"),
    ({"max_aabb_age": math.nan}, "~max_aabb_age: got .nan (a double); expected a number in [0.0, 3600.0] s"),
    ({"max_clock_skew": -1}, "~max_clock_skew: got -1 (an integer); expected a number in [0.0, 3600.0] s"),
    ({"aabb_history": "5"}, "~aabb_history: got '5' (a string); expected a number in [0.0, 3600.0] s"),
    ({"sweep_stamp": "middle"}, "~sweep_stamp: got 'middle' (a string); expected one of 'start', 'end'"),
    ({"on_missing_aabb": True}, "~on_missing_aabb: got true (a bool); expected one of 'drop', 'pass'"),
    ({"scan_removed_value": [1]}, "~scan_removed_value: got [1] (a list); expected one of 'nan', 'inf'"),
    ({"time_field": 5}, "~time_field: got 5 (an integer); expected a string"),
]


@pytest.mark.parametrize("given, line", FILTER_CASES)
def test_filter_parameter_errors_name_parameter_value_and_expectation(given, line):
    with pytest.raises(ValueError) as error:
        _core.FilterConfig.from_params(given)
    assert str(error.value) == line


def test_filter_defaults_and_accepted_values():
    c = _core.FilterConfig.from_params({})
    assert (c.scan_duration, c.sweep_stamp, c.tf_timeout, c.max_aabb_age, c.aabb_history, c.max_clock_skew,
            c.on_missing_aabb, c.invert, c.keep_organized, c.publish_removed, c.queue_size, c.scan_removed_value,
            c.time_field) == (0.1, _core.Sweep.START, 0.1, 1.0, 5.0, 2.0, _core.OnMissing.DROP, False, True, False, 1,
                              _core.ScanRemoved.NAN, "")
    c = _core.FilterConfig.from_params({"max_aabb_age": 2, "invert": True, "queue_size": 3, "sweep_stamp": "end"})
    assert (c.max_aabb_age, c.invert, c.queue_size, c.sweep_stamp) == (2.0, True, 3, _core.Sweep.END)
    assert set(_core.FilterConfig.parameter_names()) == {
        "scan_duration", "sweep_stamp", "time_field", "tf_timeout", "stamp_offset", "motion_tolerance", "max_aabb_age", "aabb_history",
        "max_clock_skew", "on_missing_aabb", "invert", "keep_organized", "publish_removed", "queue_size", "scan_removed_value",
        "shadow_test", "max_shadow_distance", "range_tolerance", "sensor_frame", "min_range", "beam_divergence",
        "ray_padding", "crop_engine"}
    assert c.crop_engine == _core.CropEngine.NATIVE
    assert "max_aabb_age 2.000 s" in c.describe()


PUBLISHER_CASES = [
    ({"tolerance": 0.05}, "~tolerance: got 0.05 (a double); expected a list of 3 numbers in [0.0, 10.0] m"),
    ({"tolerance": [0.1, 0.1]}, "~tolerance: got [0.1, 0.1] (a list); expected a list of 3 numbers in [0.0, 10.0] m"),
    ({"tolerance": [0.1, "a", 0.1]},
     "~tolerance: got [0.1, 'a', 0.1] (a list); expected a list of 3 numbers in [0.0, 10.0] m"),
    ({"base_frame": 123}, "~base_frame: got 123 (an integer); expected a non-empty string"),
    ({"base_frame": ""}, "~base_frame: got '' (a string); expected a non-empty string"),
    ({"rate": math.inf}, "~rate: got .inf (a double); expected a number in [0.1, 1000.0] Hz"),
    ({"rate": 0}, "~rate: got 0 (an integer); expected a number in [0.1, 1000.0] Hz"),
    ({"publish_marker": "false"}, "~publish_marker: got 'false' (a string); expected true or false (a bool)"),
    ({"links": "base_link"}, "~links: got 'base_link' (a string); expected a list of non-empty strings"),
    ({"padding": {"leg": "x"}},
     "~padding: got {leg: 'x'} (a dict); expected a dict of names to numbers in [0.0, 10.0] m"),
    ({"padding": [0.1]}, "~padding: got [0.1] (a list); expected a dict of names to numbers in [0.0, 10.0] m"),
    ({"max_clock_skew": "2"}, "~max_clock_skew: got '2' (a string); expected a number in [0.0, 3600.0] s"),
    ({"mode": "points"},
     "~frames: got [] (a list); expected at least one frame in ~mode 'points' (the frames the box encloses)"),
]


@pytest.mark.parametrize("given, line", PUBLISHER_CASES)
def test_publisher_parameter_errors(given, line):
    with pytest.raises(ValueError) as error:
        _core.PublisherConfig.from_params(given)
    assert str(error.value) == line


def test_publisher_accepted_values():
    c = _core.PublisherConfig.from_params({"tolerance": [0, 1, 0.5], "padding": {"leg": 0.02}, "mode": "points",
                                           "frames": ["foot"], "rate": 50, "max_clock_skew": 0.5})
    assert (c.tolerance, c.padding, c.mode, c.frames, c.rate) == ([0.0, 1.0, 0.5], {"leg": 0.02}, _core.Source.POINTS,
                                                                  ["foot"], 50.0)
    assert (c.max_clock_skew, c.max_clock_skew_ns) == (0.5, 500_000_000)


def test_any_node_reads_its_parameters_with_the_same_checks():
    p = _core.ParamReader({"width": 512, "rate": 5, "frame": "lidar", "links": ["a", "b"], "bad": "7"})
    assert (p.integer("width", 1024, 1, 4096), p.number("rate", 10.0, 0.1, 100.0, "Hz")) == (512, 5.0)
    assert (p.text("frame", "x"), p.texts("links", []), p.boolean("absent", True)) == ("lidar", ["a", "b"], True)
    with pytest.raises(ValueError, match=r"^~bad: got '7' \(a string\); expected an integer in \[1, 10\]$"):
        p.integer("bad", 1, 1, 10)
    with pytest.raises(ValueError, match=r"^~width: got 512 \(an integer\); expected a number in \[0.0, 1.0\] m$"):
        p.number("width", 0.5, 0.0, 1.0, "m")


def test_retuned_changes_only_what_is_tunable_with_the_start_up_checks():
    config = _core.FilterConfig.from_params({"queue_size": 3, "time_field": "t"})
    tuned = config.retuned({"invert": True, "max_aabb_age": 0.25, "on_missing_aabb": "pass"})
    assert (tuned.invert, tuned.max_aabb_age, tuned.on_missing_aabb) == (True, 0.25, _core.OnMissing.PASS)
    assert (tuned.queue_size, tuned.time_field) == (3, "t")  # the rest as started
    assert not config.invert  # a new configuration; the old one is unchanged
    for changes, line in [({"invert": "yes"}, "~invert: got 'yes' (a string); expected true or false (a bool)"),
                          ({"max_aabb_age": -0.5}, "~max_aabb_age: got -0.5 (a double); expected a number in "
                                                   "[0.0, 3600.0] s"),
                          ({"queue_size": 2}, "~queue_size: got 2 (an integer); expected no change while the node "
                                              "runs (tunable: stamp_offset, motion_tolerance, max_aabb_age, on_missing_aabb, invert, shadow_test, "
                                              "max_shadow_distance, range_tolerance, min_range, beam_divergence, ray_padding)")]:
        with pytest.raises(ValueError) as err:
            config.retuned(changes)
        assert str(err.value) == line


def test_publisher_retuned_keeps_the_padding_and_scales_it():
    config = _core.PublisherConfig.from_params({"padding": {"head": 0.1}, "rate": 50})
    tuned = config.retuned({"tolerance": [0.1, 0.2, 0.3], "padding_scale": 2})
    assert (tuned.tolerance, tuned.padding_scale, tuned.padding, tuned.rate) == ([0.1, 0.2, 0.3], 2.0, {"head": 0.1}, 50)
    for changes in ({"tolerance": 0.1}, {"padding_scale": 11.0}, {"padding": {}}):
        with pytest.raises(ValueError):
            config.retuned(changes)

