"""tf2 from /tf and /tf_static for a node that needs many frames' poses at once: the raw
TFMessages go straight into a C++ tf2::BufferCore (aabb_body_filter._tf), and a jump back of ROS
time clears it, as tf2_ros's listener does."""
import threading

import rospy

from aabb_body_filter import _core, _tf


class TfFeed:
    def __init__(self, node):
        self.node = node
        self.buffer = _tf.TransformBuffer(_core.TF_CACHE_SECONDS)
        self._clock = _core.TimeJumpWatch()
        self._lock = threading.Lock()
        self._on_jump = []
        # queue_size None: no transform is dropped, as with tf2_ros.TransformListener
        self._subs = [rospy.Subscriber("/tf", rospy.AnyMsg, self._on_tf, callback_args=False),
                      rospy.Subscriber("/tf_static", rospy.AnyMsg, self._on_tf, callback_args=True)]

    def on_jump(self, hook):
        """hook(seconds back) runs once per jump back of ROS time, after the buffer was cleared."""
        self._on_jump.append(hook)

    def check_clock(self):
        """Clears the buffer and tells the hooks when ROS time jumped back since the last check."""
        with self._lock:
            back = self._clock.observe(rospy.get_rostime().to_nsec())
            if not back:
                return
            self.buffer.clear()
        rospy.logwarn("%s: ROS time jumped back %.3f s; cleared the tf buffer and starting afresh"
                      % (self.node, back * 1e-9))
        for hook in self._on_jump:
            hook(back * 1e-9)

    def _on_tf(self, msg, is_static):
        self.check_clock()
        try:
            self.buffer.add_message(msg._buff, msg._connection_header.get("callerid", ""), is_static)
        except ValueError as exc:
            rospy.logerr_throttle(5.0, "%s: ignoring a tf message: %s" % (self.node, exc))
