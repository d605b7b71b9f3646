"""rospy publishers that write each message to every subscriber's socket from the publishing
thread, and never wait for a subscriber.

rospy's queue_size starts a thread per subscriber and wakes it for every message: at 100 boxes a
second that costs aabb_publisher more than making the boxes. Without a queue size rospy writes
from the publishing thread, but blocks while a subscriber does not read (a stopped rviz would
hold every filter's boxes). Here a write takes what the socket can take now; the rest of the
message goes first at the next publish, and a message that finds one still unsent is dropped
for that subscriber alone, and counted. Each socket's send buffer holds about QUEUED_MESSAGES
messages, as rospy's queue_size 10 would: a subscriber further behind gets fresh boxes, not a backlog
of seconds (the kernel would let it grow to megabytes)."""
import socket

import rospy
from rospy.exceptions import TransportTerminated

QUEUED_MESSAGES = 10
# bytes asked for; Linux doubles it (64 KB) for its bookkeeping, which also counts each message's own
# overhead, a few hundred bytes to 1 KB
MIN_SEND_BUFFER = 32 * 1024


class UnblockedConnection:
    """One subscriber's rospy transport whose writes never block."""

    def __init__(self, connection, on_drop):
        self._connection = connection
        self._on_drop = on_drop
        self._unsent = None  # memoryview: the rest of a message the socket could not take yet
        self._buffer_for = 0  # the message size the socket's send buffer was sized for (bytes)

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        return getattr(self._connection, name)

    def write_data(self, data):
        if len(data) > self._buffer_for:
            self._size_buffer(len(data))
        if self._unsent is not None:
            self._unsent = self._send(self._unsent)
            if self._unsent is not None:
                self._on_drop()
                return True
        self._unsent = self._send(memoryview(data))
        return True

    def _size_buffer(self, message_size):
        """Room for about QUEUED_MESSAGES messages of this size in the socket."""
        if self._connection.socket is not None:
            self._buffer_for = message_size
            self._connection.socket.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF,
                                               max(MIN_SEND_BUFFER, QUEUED_MESSAGES * message_size))

    def _send(self, view):
        """What of view is left unsent (None when all of it went)."""
        c = self._connection
        if c.done or c.socket is None:
            raise TransportTerminated("connection closed")
        try:
            sent = c.socket.send(view, socket.MSG_DONTWAIT)
        except BlockingIOError:
            return view
        except OSError as exc:  # the subscriber went away: rospy removes the connection
            c.close()
            raise TransportTerminated(str(exc)) from None
        c.stat_bytes += sent
        if sent < len(view):
            return view[sent:]
        c.stat_num_msg += 1
        return None


def unblocked_publisher(topic, msg_cls, on_drop):
    """A rospy.Publisher of msg_cls on topic whose subscribers are UnblockedConnections;
    on_drop() runs for each message dropped for a subscriber that did not read the last one."""
    pub = rospy.Publisher(topic, msg_cls, queue_size=None)
    impl = pub.impl
    add = type(impl).add_connection

    def add_connection(connection):
        return add(impl, UnblockedConnection(connection, on_drop))

    impl.add_connection = add_connection
    with impl.c_lock:  # a subscriber that connected before the line above
        impl.connections = [c if isinstance(c, UnblockedConnection) else UnblockedConnection(c, on_drop)
                            for c in impl.connections]
    return pub
