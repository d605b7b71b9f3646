"""The boxes chosen for a sweep: those in its span and the last one before it, never stale ones."""
from aabb_body_filter.box_history import BoxHistory

MS = 1_000_000


def history(*stamps_ms):
    h = BoxHistory(keep_ns=10_000 * MS)
    for s in stamps_ms:
        h.add(s * MS, "box@%d" % s)
    return h


def select(h, start_ms, end_ms, max_age_ms=500):
    return h.select(start_ms * MS, end_ms * MS, max_age_ms * MS)


def test_last_before_and_all_in_span():
    h = history(900, 950, 1000 - 1, 1020, 1070, 1100, 1150)
    assert select(h, 1000, 1100).boxes == ["box@999", "box@1020", "box@1070", "box@1100"]


def test_box_exactly_at_start_replaces_the_one_before():
    h = history(950, 1000, 1050)
    assert select(h, 1000, 1100).boxes == ["box@1000", "box@1050"]


def test_only_older_box_is_used_when_fresh_enough():
    h = history(700, 800)
    assert select(h, 1000, 1100).boxes == ["box@800"]
    assert select(h, 1000, 1100, max_age_ms=100).problem == "stale_aabb"


def test_old_box_before_span_is_dropped_but_span_boxes_kept():
    h = history(100, 1050)
    assert select(h, 1000, 1100, max_age_ms=500).boxes == ["box@1050"]


def test_future_box_only_when_close():
    h = history(1200)
    assert select(h, 1000, 1100, max_age_ms=150).boxes == ["box@1200"]
    assert select(h, 1000, 1100, max_age_ms=50).problem == "stale_aabb"


def test_empty_history():
    assert select(history(), 0, 100).problem == "no_aabb"


def test_out_of_order_and_repeated_stamps():
    h = history(1050, 990, 1020)
    h.add(1020 * MS, "box@1020b")
    assert select(h, 1000, 1100).boxes == ["box@990", "box@1020b", "box@1050"]


def test_old_boxes_are_forgotten():
    h = BoxHistory(keep_ns=1000 * MS)
    for s in range(0, 5000, 100):
        h.add(s * MS, s)
    assert len(h) == 11  # 3900 .. 4900
    assert select(h, 3000, 3100, max_age_ms=10_000).boxes == [3900]  # forgotten: nearest after
