"""The boxes chosen for a sweep (the core's BoxHistory, shared by the node and the nodelet)."""
from aabb_body_filter._core import BoxHistory, StampedBox

MS = 1_000_000


def history(*stamps_ms, keep_ms=10_000):
    h = BoxHistory(keep_ns=keep_ms * MS)
    for s in stamps_ms:
        h.add(StampedBox(stamp_ns=s * MS, frame_id="base_link", min=[0, 0, 0], max=[s, s, s]))
    return h


def select(h, start_ms, end_ms, max_age_ms=500):
    boxes, problem = h.select(start_ms * MS, end_ms * MS, max_age_ms * MS)
    return [b.stamp_ns // MS for b in boxes], problem


def test_last_before_and_all_in_span():
    h = history(900, 950, 999, 1020, 1070, 1100, 1150)
    assert select(h, 1000, 1100) == ([999, 1020, 1070, 1100], None)


def test_box_exactly_at_start_replaces_the_one_before():
    assert select(history(950, 1000, 1050), 1000, 1100) == ([1000, 1050], None)


def test_only_older_box_is_used_when_fresh_enough():
    h = history(700, 800)
    assert select(h, 1000, 1100) == ([800], None)
    assert select(h, 1000, 1100, max_age_ms=100) == ([], "stale_aabb")


def test_old_box_before_span_is_dropped_but_span_boxes_kept():
    assert select(history(100, 1050), 1000, 1100) == ([1050], None)


def test_future_box_only_when_close():
    h = history(1200)
    assert select(h, 1000, 1100, max_age_ms=150) == ([1200], None)
    assert select(h, 1000, 1100, max_age_ms=50) == ([], "stale_aabb")


def test_empty_history():
    assert select(history(), 0, 100) == ([], "no_aabb")


def test_out_of_order_and_repeated_stamps_keep_the_newest_copy():
    h = history(1050, 990, 1020)
    h.add(StampedBox(stamp_ns=1020 * MS, frame_id="other", min=[0, 0, 0], max=[1, 1, 1]))
    boxes, _ = h.select(1000 * MS, 1100 * MS, 500 * MS)
    assert [b.stamp_ns // MS for b in boxes] == [990, 1020, 1050]
    assert boxes[1].frame_id == "other" and list(boxes[1].max) == [1, 1, 1]


def test_old_boxes_are_forgotten():
    h = history(*range(0, 5000, 100), keep_ms=1000)
    assert len(h) == 11  # 3900 .. 4900
    assert select(h, 3000, 3100, max_age_ms=10_000) == ([3900], None)  # forgotten: nearest after
