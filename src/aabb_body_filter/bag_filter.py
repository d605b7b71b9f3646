"""filter_bag's pipeline: a recorded bag through the live nodes' code, in record-time order.

Boxes come from aabb_publisher's BoxMaker on a tf2 buffer filled with the bag's /tf and /tf_static,
one turn every 1 / ~rate of bag time as the node's loop (or from the bag's own box messages); clouds
and scans go through one FilterSession per topic, each message handled as body_filter handles it on
arrival: boxes chosen from those published before it, transforms waited for up to ~tf_timeout of bag
time. Every other message is copied as it was read, raw."""
import collections
from concurrent.futures import Future, ThreadPoolExecutor

from aabb_body_filter import _core, _tf
from aabb_body_filter.msg import BodyShapes

from .attached_shapes import AttachError
from .cloud_bytes import parse_cloud
from .robot_boxes import BoxMaker, add_robot_boxes
from .ros_conversions import (AABB_TYPE, LINKS_TYPE, SHAPES_TYPE, add_body_message, attached_of_message,
                              current_definition, scan_info, scan_like)

TF_TOPICS = {"/tf": False, "/tf_static": True}
ATTACHED = "attached_shapes"  # what aabb_publisher subscribes: a topic of that name, in any namespace
CLOUD, SCAN = "sensor_msgs/PointCloud2", "sensor_msgs/LaserScan"
PUBLISHER = "/aabb_publisher"  # the publisher the session sees for computed boxes
# A message as rosbag's read_messages(raw=True) gives it (and Bag.write(raw=True) takes it).
RawMessage = collections.namedtuple("RawMessage", "datatype data md5sum position pytype")


class Pending:
    """A message planned on arrival and waiting for its transforms until `deadline_ns` of bag time;
    msg: a CloudBytes (info its layout) or a LaserScan (info its ScanInfo)."""

    def __init__(self, topic, raw, msg, info, plan, connection, record_time, deadline_ns):
        self.topic, self.raw, self.msg, self.info, self.plan = topic, raw, msg, info, plan
        self.connection, self.record_time, self.deadline_ns = connection, record_time, deadline_ns


class InOrder:
    """Writes messages in the order they are handed over, the filtered ones from a worker thread:
    the core lets go of the GIL while it filters, so the next cloud is filtered on the second core
    while this thread reads and writes the bag. A message waits behind the filtering before it; at
    most `depth` filterings wait at once (each holds a cloud in and out)."""

    def __init__(self, write, log, depth=2):
        self.write, self.log, self.depth = write, log, depth
        self.queue = collections.deque()  # (topic, raw, t, connection) or a Future of (outcome, that or None)
        self.filterings = 0
        self.worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="filter_bag")

    def put(self, topic, raw, t, connection):
        self.queue.append((topic, raw, t, connection))
        self._flush(wait=False)

    def filter_later(self, job):
        """job() -> (outcome, (topic, raw, t, connection) or None), run on the worker thread."""
        self.queue.append(self.worker.submit(job))
        self.filterings += 1
        self._flush(wait=False)

    def flush(self):
        self._flush(wait=True)

    def shutdown(self):
        self.worker.shutdown()

    def _flush(self, wait):
        while self.queue:
            head = self.queue[0]
            if isinstance(head, Future):
                if not (head.done() or wait or self.filterings > self.depth):
                    return
                outcome, message = head.result()
                self.filterings -= 1
                self.log(outcome)
            else:
                message = head
            self.queue.popleft()
            if message is not None:
                self.write(*message)


class BagFilter:
    """filtered: {topic: message type} to filter; suffix: '' replaces them, else the filtered messages
    go to topic + suffix beside the originals. model None: boxes from the bag's box topics."""

    def __init__(self, publisher_config, filter_config, model, filtered, suffix=""):
        self.publisher_config = publisher_config
        self.filter_config = filter_config
        self.filtered = dict(filtered)
        self.suffix = suffix
        self.sessions = {topic: _core.FilterSession(filter_config) for topic in self.filtered}
        self.buffer = _tf.TransformBuffer(_core.TF_CACHE_SECONDS, publisher_config.max_clock_skew_ns)
        self.model = model  # the URDF's, without what is attached
        self.maker = BoxMaker(model) if model is not None else None
        self.period_ns = int(round(1e9 / publisher_config.rate))
        self.next_turn_ns = None
        self.box_seq = 0
        self.pending = collections.deque()
        self.warnings = collections.Counter()  # the lines the live nodes would log, and how often
        self._log_line(filter_config.startup_note())

    def run(self, messages, write):
        """messages: (topic, (datatype, data, md5sum, position, pytype), record time, connection
        header) in record-time order, as rosbag's read_messages(raw=True, return_connection_header=True)
        gives them; write(topic, raw, record time, connection header) is called for every output message,
        in order."""
        out = InOrder(write, self._log)
        try:
            self._run(messages, out)
            out.flush()
        finally:
            out.shutdown()

    def _run(self, messages, out):
        write = out.put
        for topic, raw, t, connection in messages:
            raw = RawMessage(*raw)
            now = t.to_nsec()
            self._turn_until(now)
            self._settle(now, out, tf_changed=False)  # the waits that ended before this message
            if topic in TF_TOPICS:
                self._add_tf(raw, connection, TF_TOPICS[topic], now)
                self._settle(now, out)
            elif self.maker is None and raw.datatype in (AABB_TYPE, LINKS_TYPE, SHAPES_TYPE):
                self._add_recorded_boxes(raw, connection, now)
            elif self.maker is not None and raw.datatype == SHAPES_TYPE and topic.rsplit("/", 1)[-1] == ATTACHED:
                self._attach(raw)
            if topic in self.filtered:
                if self.suffix:
                    write(topic, raw, t, connection)
                self._arrive(topic, raw, t, connection, now, out)
            else:
                write(topic, raw, t, connection)
        self._settle(None, out)

    def reports(self):
        """{topic: (level, summary, [(key, value)])} as each topic's diagnostics would say."""
        return {topic: session.report() for topic, session in self.sessions.items()}

    # aabb_publisher's loop: one turn every 1 / ~rate of bag time, from the first message on.
    def _turn_until(self, now_ns):
        if self.maker is None:
            return
        if self.next_turn_ns is None:
            self.next_turn_ns = now_ns
        while self.next_turn_ns <= now_ns:
            self._turn(self.next_turn_ns)
            self.next_turn_ns += self.period_ns

    def _turn(self, turn_ns):
        config = self.publisher_config
        boxes, missing = self.maker.make(config, self.buffer, turn_ns)
        if boxes is None:
            return
        self.box_seq += 1
        arrival = _core.Arrival(now_ns=turn_ns, publisher=PUBLISHER, seq=self.box_seq)
        for session in self.sessions.values():
            for outcome in add_robot_boxes(session, boxes, config.base_frame, self.maker.model.frames, arrival):
                self._log(outcome)

    def _add_tf(self, raw, connection, is_static, now_ns):
        """As aabb_publisher's tf feed when boxes are made here (transforms stamped beyond its
        ~max_clock_skew left out); unchecked with recorded boxes."""
        _, _, ahead = self.buffer.add_message(raw.data, connection.get("callerid", ""), is_static,
                                              now_ns=now_ns if self.maker is not None else 0)
        if ahead:
            self._log_line(_core.transforms_ahead_warning("aabb_publisher", ahead,
                                                          self.publisher_config.max_clock_skew))

    def _attach(self, raw):
        """As aabb_publisher's attached_shapes: the recorded set replaces the last on the URDF's model."""
        msg = BodyShapes()
        msg.deserialize(current_definition(raw.datatype, raw.data, raw.md5sum, raw.pytype))
        try:
            extents = self.model.attachment(attached_of_message(msg))
        except AttachError as exc:
            self._log_line(str(exc))
            return
        self.maker = BoxMaker(self.model.with_attached(extents))

    def _add_recorded_boxes(self, raw, connection, now_ns):
        data = current_definition(raw.datatype, raw.data, raw.md5sum, raw.pytype)
        for session in self.sessions.values():
            self._log(add_body_message(session, raw.datatype, data, now_ns, connection.get("callerid", "")))

    # body_filter's callback, split where the live node waits for tf.
    def _arrive(self, topic, raw, t, connection, now_ns, out):
        session = self.sessions[topic]
        callerid = connection.get("callerid", "")
        if raw.datatype == CLOUD:
            msg = parse_cloud(raw.data)  # clouds are big: their bytes go to the core as they are
            info = msg.layout
            plan = session.plan_cloud(msg.stamp_ns, msg.frame_id, info, msg.data,
                                      arrival=_core.Arrival(now_ns=now_ns, publisher=callerid, seq=msg.seq))
        else:
            msg = raw.pytype()
            msg.deserialize(raw.data)
            info = scan_info(msg)
            plan = session.plan_scan(info, arrival=_core.Arrival(now_ns=now_ns, publisher=callerid, seq=msg.header.seq))
        self._log(plan.outcome)
        if plan.outcome.verdict == _core.Verdict.PASS:
            out.put(topic + self.suffix, raw, t, connection)
        elif plan.outcome.verdict == _core.Verdict.OK:
            deadline = now_ns + self.filter_config.tf_timeout_ns
            self.pending.append(Pending(topic, raw, msg, info, plan, connection, t, deadline))
            self._settle(now_ns, out)

    def _settle(self, now_ns, out, tf_changed=True):
        """Filters the pending messages whose transforms are all there, or whose wait is over (now_ns
        None: the bag ended), in arrival order, as the node's single callback thread does. Without
        tf_changed, the first message is only looked at again when its wait is over."""
        while self.pending:
            item = self.pending[0]
            over = now_ns is None or now_ns >= item.deadline_ns
            if not (tf_changed or over):
                return
            found = _core.look_up_in_order(item.plan.queries,
                                           lambda q: self.buffer.lookup(q.target_frame, q.source_frame, q.stamp_ns))
            ready = not found or not isinstance(found[-1], str)
            if not (ready or over):
                return
            self.pending.popleft()
            tf_changed = True  # the next one was not looked at with this buffer yet
            out.filter_later(lambda item=item, found=found: self._filter(item, found))

    def _filter(self, item, found):
        """On InOrder's worker thread: (outcome, the message to write or None)."""
        session = self.sessions[item.topic]
        msg = item.msg
        if item.raw.datatype == CLOUD:
            outcome, data = session.filter_serialized_cloud(item.plan, found, item.info, msg.raw, msg.shape_at,
                                                            msg.steps_at)
            filtered = None if data is None else item.raw._replace(data=data, position=None)
        else:
            outcome, ranges, _ = session.filter_scan(item.plan, found, item.info, msg.ranges)
            filtered = None if ranges is None else scan_like(msg, ranges.tolist())
        return outcome, None if filtered is None else (item.topic + self.suffix, filtered, item.record_time,
                                                       item.connection)

    def _log(self, outcome):
        self._log_line(outcome.warning)

    def _log_line(self, line):
        if line:
            self.warnings[line] += 1
