"""Counters of a filter node, and their rates between two reports (ROS-free)."""
import threading
import time
from collections import Counter

DROP_REASONS = ("no_aabb", "stale_aabb", "invalid_aabb", "tf", "malformed_cloud", "malformed_scan")


class FilterStats:
    def __init__(self, clock=time.monotonic):
        self._clock = clock
        self._lock = threading.Lock()
        self.clouds_in = self.clouds_out = self.points_in = self.points_out = 0
        self.passed_unfiltered = 0
        self.drops = Counter({reason: 0 for reason in DROP_REASONS})
        self.seconds_total = self.seconds_max = 0.0
        self._last = (self._clock(), 0, 0)

    def cloud_in(self):
        with self._lock:
            self.clouds_in += 1

    def filtered(self, points_in, points_out, seconds):
        with self._lock:
            self.clouds_out += 1
            self.points_in += points_in
            self.points_out += points_out
            self.seconds_total += seconds
            self.seconds_max = max(self.seconds_max, seconds)

    def passed(self):
        with self._lock:
            self.clouds_out += 1
            self.passed_unfiltered += 1

    def dropped(self, reason):
        with self._lock:
            self.drops[reason] += 1

    def report(self):
        """A dict of every counter plus input/output rates (Hz) since the previous report."""
        with self._lock:
            now = self._clock()
            then, last_in, last_out = self._last
            span = max(now - then, 1e-9)
            self._last = (now, self.clouds_in, self.clouds_out)
            filtered = self.clouds_out - self.passed_unfiltered
            values = {
                "input rate (Hz)": (self.clouds_in - last_in) / span,
                "output rate (Hz)": (self.clouds_out - last_out) / span,
                "clouds in": self.clouds_in,
                "clouds out": self.clouds_out,
                "clouds passed unfiltered": self.passed_unfiltered,
                "points in": self.points_in,
                "points out": self.points_out,
                "mean processing time (ms)": 1e3 * self.seconds_total / filtered if filtered else 0.0,
                "max processing time (ms)": 1e3 * self.seconds_max,
            }
            values.update({"dropped: %s" % reason: count for reason, count in self.drops.items()})
            return values
