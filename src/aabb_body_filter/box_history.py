"""Which AABBs cover a cloud's time span (ROS-free; stamps in integer nanoseconds).

For a sweep over [start, end] the boxes used are every box stamped inside the span and the
last box stamped at or before `start` (the robot's shape when the sweep began), so a limb that
moves during the sweep stays covered. A box older than `max_age` before `start`, or newer than
`max_age` after `end`, is never used.
"""
import bisect
from dataclasses import dataclass


@dataclass
class Selection:
    boxes: list  # the chosen payloads, oldest first
    problem: str = None  # "no_aabb" or "stale_aabb" when nothing can be used


class BoxHistory:
    def __init__(self, keep_ns):
        self.keep_ns = keep_ns
        self._stamps = []
        self._boxes = []

    def __len__(self):
        return len(self._stamps)

    def add(self, stamp_ns, box):
        """Stores a box; out-of-order stamps are inserted in place, a repeated stamp replaces."""
        i = bisect.bisect_left(self._stamps, stamp_ns)
        if i < len(self._stamps) and self._stamps[i] == stamp_ns:
            self._boxes[i] = box
        else:
            self._stamps.insert(i, stamp_ns)
            self._boxes.insert(i, box)
        cut = bisect.bisect_left(self._stamps, self._stamps[-1] - self.keep_ns)
        del self._stamps[:cut], self._boxes[:cut]

    def select(self, start_ns, end_ns, max_age_ns):
        if not self._stamps:
            return Selection([], "no_aabb")
        first_in = bisect.bisect_left(self._stamps, start_ns)
        after = bisect.bisect_right(self._stamps, end_ns)
        lo = bisect.bisect_right(self._stamps, start_ns) - 1  # the last box at or before start
        if lo < 0 or start_ns - self._stamps[lo] > max_age_ns:
            lo = first_in  # none, or too old to describe the start of this sweep
        chosen = self._boxes[lo:after]
        if chosen:
            return Selection(chosen)
        if after < len(self._stamps) and self._stamps[after] - end_ns <= max_age_ns:
            return Selection([self._boxes[after]])  # only a box just after the sweep: the nearest
        return Selection([], "stale_aabb")
