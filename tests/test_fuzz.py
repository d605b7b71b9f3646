"""Fuzzing the core with whatever a wire can carry: random layouts, fields, sizes, bytes and boxes.
Each input either raises ValueError or gives exactly what a numpy reading of the same bytes gives;
FilterSession's message paths never raise and account for every message."""
import numpy as np
from hypothesis import given, settings, strategies as st

from aabb_body_filter import _core
from aabb_body_filter.lidar_layouts import numpy_type
from aabb_body_filter.transforms import pose
from clouds import inside_reference
from transforms_for_tests import as_found

names = st.sampled_from(["x", "y", "z", "intensity", "t", "timestamp", "time", "ring", ""])
fields = st.lists(st.tuples(names, st.integers(0, 40), st.integers(0, 9), st.integers(0, 3)), max_size=7)
corners = st.tuples(*[st.floats(-3, 3)] * 3)


XYZ = {7: [("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)], 8: [("x", 0, 8, 1), ("y", 8, 8, 1), ("z", 16, 8, 1)]}


@st.composite
def clouds(draw):
    """A layout that is often nearly right, and bytes whose length is often nearly right."""
    kind = draw(st.integers(0, 3))  # 0: random fields; 1, 2: FLOAT32 x, y, z; 3: FLOAT64
    if kind == 0:
        layout_fields, point_step = draw(fields), draw(st.integers(0, 48))
    else:
        extra = draw(fields)[:1] if draw(st.integers(0, 2)) == 0 else []
        layout_fields, point_step = XYZ[8 if kind == 3 else 7] + extra, draw(st.integers(12 * (kind == 3) + 12, 48))
    layout = dict(fields=layout_fields, width=draw(st.integers(0, 12)), height=draw(st.integers(0, 3)),
                  point_step=point_step, is_bigendian=draw(st.integers(0, 9)) == 9)
    pad = draw(st.integers(0, 6))
    layout["row_step"] = max(layout["width"] * layout["point_step"] + (pad if pad < 6 else -1), 0)
    miss = draw(st.integers(0, 5))
    size = max(layout["row_step"] * layout["height"] + (0, 0, 0, 0, -1, 7)[miss], 0)
    return layout, draw(st.binary(min_size=size, max_size=size))


@st.composite
def boxes(draw):
    a, b = np.array(draw(corners)), np.array(draw(corners))
    m = pose(roll=draw(st.floats(-3, 3)), pitch=draw(st.floats(-3, 3)), yaw=draw(st.floats(-3, 3)),
             translation=draw(corners))
    return _core.Box(min=np.minimum(a, b), max=np.maximum(a, b), box_from_cloud=m)


def read_xyz(layout, data):
    """The points' x, y, z as the layout says, read by numpy (the reference)."""
    f = {n: (o, d) for n, o, d, _ in layout["fields"]}
    dtype = np.dtype(numpy_type(f["x"][1]))
    rows = []
    for r in range(layout["height"]):
        for c in range(layout["width"]):
            base = r * layout["row_step"] + c * layout["point_step"]
            rows.append([np.frombuffer(data, dtype, 1, base + f[a][0])[0] for a in "xyz"])
    return np.array(rows, dtype=dtype).reshape(-1, 3)


SIZES = {1: 1, 2: 1, 3: 2, 4: 2, 5: 4, 6: 4, 7: 4, 8: 8}


def layout_problem(layout, size):
    """Whether the layout cannot be read, worked out here from PointCloud2's rules (the reference for
    which inputs must be refused): not the core's own check."""
    f, names = layout["fields"], [n for n, *_ in layout["fields"]]
    if layout["is_bigendian"] or size != layout["row_step"] * layout["height"]:
        return True
    if (layout["row_step"] == 0 and layout["height"] > 1) or layout["width"] * layout["point_step"] > layout["row_step"]:
        return True
    if len(set(names)) != len(names) or any(d not in SIZES or o + SIZES[d] * c > layout["point_step"]
                                            for _, o, d, c in f):
        return True
    xyz = {n: (d, c) for n, _, d, c in f if n in "xyz" and n}
    return len(xyz) != 3 or len(set(xyz.values())) != 1 or xyz["x"] not in ((7, 1), (8, 1))


def point_bytes(layout, data, mask):
    step, out = layout["point_step"], []
    for i in np.flatnonzero(mask):
        r, c = divmod(int(i), layout["width"])
        base = r * layout["row_step"] + c * step
        out.append(data[base:base + step])
    return b"".join(out)


@settings(max_examples=400, deadline=None)
@given(cloud=clouds(), box_list=st.lists(boxes(), max_size=2), invert=st.booleans())
def test_crop_is_a_value_error_or_the_reference(cloud, box_list, invert):
    layout, data = cloud
    try:
        r = _core.crop(data=data, **layout, boxes=box_list, invert=invert, keep_organized=False, return_removed=True)
    except ValueError:
        assert layout_problem(layout, len(data)), "a readable cloud was refused"
        return
    assert not layout_problem(layout, len(data)), "an unreadable cloud was cropped"
    xyz = read_xyz(layout, data)
    remove = inside_reference(xyz, box_list) != invert
    assert r["removed_count"] == remove.sum()
    assert r["data"] == point_bytes(layout, data, ~remove)
    assert r["removed_data"] == point_bytes(layout, data, remove)


@settings(max_examples=300, deadline=None)
@given(cloud=clouds(), time_field=st.sampled_from(["", "t", "timestamp", "x"]), stamp=st.integers(0, 2 ** 62),
       box_stamp=st.integers(-2 ** 40, 2 ** 62), now=st.integers(0, 2 ** 62), seq=st.integers(0, 2 ** 32 - 1),
       box=boxes())
def test_the_cloud_path_never_raises_and_counts_every_cloud(cloud, time_field, stamp, box_stamp, now, seq, box):
    layout, data = cloud
    # containment alone: compared with _core.crop below
    s = _core.FilterSession(_core.FilterConfig.from_params({"time_field": time_field, "max_aabb_age": 3600,
                                                            "shadow_test": False}))
    lo, size = np.asarray(box.min), np.asarray(box.max) - np.asarray(box.min)
    s.add_aabb(box_stamp, "base_link", lo, size, arrival=_core.Arrival(now_ns=now))
    cl = _core.CloudLayout(**layout)
    arrival = _core.Arrival(now_ns=now, publisher="/lidar", seq=seq)
    plan = s.plan_cloud(stamp, "lidar", cl, data, arrival=arrival)
    assert plan.outcome.verdict in (_core.Verdict.OK, _core.Verdict.DROP)
    if plan.outcome.verdict == _core.Verdict.OK:
        outcome, r = s.filter_cloud(plan, [as_found(np.eye(4))] * len(plan.queries), cl, data)
        assert outcome.verdict == _core.Verdict.OK, outcome.warning
        stored = _core.Box(min=lo, max=lo + size)  # the message's min and size, as the session keeps them
        assert r["data"] == _core.crop(data=data, **layout, boxes=[stored], keep_organized=True)["data"]
    v = dict(s.report()[2])
    drops = sum(int(n) for k, n in v.items() if k.startswith("dropped: ") and k not in
                ("dropped: invalid_aabb", "dropped: future_aabb"))
    assert (v["messages in"], int(v["messages out"]) + drops) == ("1", 1)


@settings(max_examples=300, deadline=None)
@given(n=st.integers(0, 50), intensities=st.integers(0, 51),
       numbers=st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=5, max_size=5),
       stamp=st.integers(0, 2 ** 62), box=boxes())
def test_the_scan_path_never_raises(n, intensities, numbers, stamp, box):
    s = _core.FilterSession(_core.FilterConfig.from_params({"max_aabb_age": 3600}))
    s.add_aabb(stamp, "base_link", np.asarray(box.min), np.asarray(box.max) - np.asarray(box.min))
    angle_min, angle_increment, time_increment, range_min, range_max = numbers
    info = _core.ScanInfo(stamp_ns=stamp, frame_id="laser", ranges=n, intensities=intensities, angle_min=angle_min,
                          angle_increment=angle_increment, time_increment=time_increment, range_min=range_min,
                          range_max=range_max)
    plan = s.plan_scan(info)
    assert plan.outcome.verdict in (_core.Verdict.OK, _core.Verdict.DROP)
    if plan.outcome.verdict == _core.Verdict.OK:
        ranges = np.random.default_rng(n).uniform(-1, 5, n).astype(np.float32)
        outcome, out, _ = s.filter_scan(plan, [as_found(np.eye(4))] * len(plan.queries), info, ranges)
        assert outcome.verdict in (_core.Verdict.OK, _core.Verdict.DROP)
        if outcome.verdict == _core.Verdict.OK:
            assert out.shape == (n,)
            kept = ~np.isnan(out)
            np.testing.assert_array_equal(out[kept], ranges[kept])
