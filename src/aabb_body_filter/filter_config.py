"""body_filter's parameters: names, defaults and checks (the nodelet's filter_config.h mirrors them)."""
from dataclasses import dataclass

import rospy


@dataclass
class Config:
    scan_duration: float = 0.1
    sweep_stamp: str = "start"
    tf_timeout: float = 0.1
    max_aabb_age: float = 1.0
    aabb_history: float = 5.0
    on_missing_aabb: str = "drop"
    invert: bool = False
    keep_organized: bool = True
    publish_removed: bool = False
    queue_size: int = 1
    scan_removed_value: str = "nan"
    time_field: str = ""

    @classmethod
    def from_params(cls):
        c = cls()
        for name in c.__dataclass_fields__:
            setattr(c, name, type(getattr(c, name))(rospy.get_param("~" + name, getattr(c, name))))
        if c.sweep_stamp not in ("start", "end"):
            raise ValueError("~sweep_stamp must be 'start' or 'end', got '%s'" % c.sweep_stamp)
        if c.on_missing_aabb not in ("drop", "pass"):
            raise ValueError("~on_missing_aabb must be 'drop' or 'pass', got '%s'" % c.on_missing_aabb)
        for name in ("scan_duration", "tf_timeout", "max_aabb_age", "aabb_history"):
            if not getattr(c, name) >= 0:
                raise ValueError("~%s must be >= 0 seconds" % name)
        if c.queue_size < 1:
            raise ValueError("~queue_size must be >= 1")
        if c.scan_removed_value not in ("nan", "inf"):
            raise ValueError("~scan_removed_value must be 'nan' or 'inf', got '%s'" % c.scan_removed_value)
        return c

    def describe(self):
        return ("scan_duration %.3f s (stamp at sweep %s), tf_timeout %.3f s, max_aabb_age %.3f s, "
                "aabb_history %.1f s, on_missing_aabb %s, invert %s, keep_organized %s, publish_removed %s, "
                "queue_size %d, scan_removed_value %s, time_field '%s'"
                % (self.scan_duration, self.sweep_stamp, self.tf_timeout, self.max_aabb_age, self.aabb_history,
                   self.on_missing_aabb, self.invert, self.keep_organized, self.publish_removed, self.queue_size,
                   self.scan_removed_value, self.time_field))
