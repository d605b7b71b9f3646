"""How often aabb_publisher may make a box: at most ~rate on average, a second one within a period
allowed (robot states jitter around the rate; a state that came a little early must not wait a
whole period). The generic cell rate algorithm, in ROS time (ns)."""


class BoxPace:
    def __init__(self, rate):
        self.period_ns = int(round(1e9 / rate))
        self.reset()

    def reset(self):
        """Forgets the boxes made so far (ROS time jumped back)."""
        self._due_ns = None  # when the next box is due at the rate; None: at once

    def allows(self, now_ns):
        """Whether a box may be made at now_ns."""
        next_ns = self.next_ns()
        return next_ns is None or now_ns >= next_ns

    def next_ns(self):
        """When the next box may be made (ROS time ns; None: now)."""
        return None if self._due_ns is None else self._due_ns - self.period_ns

    def made(self, now_ns):
        """A box was made at now_ns."""
        due = now_ns if self._due_ns is None or now_ns > self._due_ns else self._due_ns
        self._due_ns = due + self.period_ns
