"""tf2 from /tf and /tf_static for a node that needs many frames' poses at once: the raw
TFMessages go straight into a C++ tf2::BufferCore (aabb_body_filter._tf), and a jump back of ROS
time clears it, as tf2_ros's listener does. Transforms stamped more than max_clock_skew after ROS
time now are left out: /tf and /clock come on different connections, so a transform sent before a
jump back can arrive after it, and would then be every frame's newest pose until time caught up."""
import threading

import rospy

from aabb_body_filter import _core, _tf


class TfFeed:
    def __init__(self, node, max_clock_skew_ns):
        self.node = node
        self.buffer = _tf.TransformBuffer(_core.TF_CACHE_SECONDS)
        self.max_clock_skew_ns = max_clock_skew_ns
        self._clock = _core.TimeJumpWatch()
        self._lock = threading.Lock()  # a jump's clear and the adds around it happen in turn
        self._on_jump = []
        self._on_ahead = []
        # queue_size None: no transform is dropped, as with tf2_ros.TransformListener
        self._subs = [rospy.Subscriber("/tf", rospy.AnyMsg, self._on_tf, callback_args=False),
                      rospy.Subscriber("/tf_static", rospy.AnyMsg, self._on_tf, callback_args=True)]

    def on_jump(self, hook):
        """hook(seconds back) runs once per jump back of ROS time, after the buffer was cleared."""
        self._on_jump.append(hook)

    def on_ahead(self, hook):
        """hook(count) runs for the transforms of a message left out for being stamped too far ahead."""
        self._on_ahead.append(hook)

    def check_clock(self):
        """Clears the buffer and tells the hooks when ROS time jumped back since the last check."""
        with self._lock:
            back = self._observe(rospy.get_rostime().to_nsec())
        self._tell_jump(back)

    def _observe(self, now_ns):
        back = self._clock.observe(now_ns)
        if back:
            self.buffer.clear()
        return back

    def _tell_jump(self, back):
        if not back:
            return
        rospy.logwarn("%s: ROS time jumped back %.3f s; cleared the tf buffer and starting afresh"
                      % (self.node, back * 1e-9))
        for hook in self._on_jump:
            hook(back * 1e-9)

    def _on_tf(self, msg, is_static):
        ahead = 0
        with self._lock:
            now = rospy.get_rostime().to_nsec()
            back = self._observe(now)
            try:
                _, ahead = self.buffer.add_message(msg._buff, msg._connection_header.get("callerid", ""), is_static,
                                                   newest_ns=now + self.max_clock_skew_ns if now else 0)
            except ValueError as exc:
                rospy.logerr_throttle(5.0, "%s: ignoring a tf message: %s" % (self.node, exc))
        self._tell_jump(back)
        if ahead:
            rospy.logwarn_throttle(5.0, "%s: ignoring %d transform(s) stamped more than ~max_clock_skew %.3f s after "
                                   "ROS time now (sent before ROS time jumped back, or by a clock ahead)"
                                   % (self.node, ahead, self.max_clock_skew_ns * 1e-9))
            for hook in self._on_ahead:
                hook(ahead)
