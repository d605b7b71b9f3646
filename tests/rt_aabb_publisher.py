#!/usr/bin/python3
"""rostest node: robot_state_publisher + aabb_publisher follow a moving joint; bad URDFs exit non-zero."""
import math
import socket
import struct
import subprocess
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
from rosgraph.network import encode_ros_handshake_header
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import JointState

from aabb_body_filter.msg import AABB, BodyShapes
from filter_test_helpers import Diagnostics

TOLERANCE = (0.02, 0.04, 0.06)  # as in aabb_publisher.test


def expected_max_x(hip):
    """one_leg.urdf by hand: the cylinder's centre and half-extent along x, or the body's edge."""
    axis_x = math.sin(hip)
    centre_x = 0.2 - 0.15 * math.sin(hip)
    half_x = abs(axis_x) * 0.15 + 0.02 * math.sqrt(1 - axis_x ** 2)
    return max(0.2, centre_x + half_x)


def stalled_subscriber(topic, msg_cls, publisher="/aabb_publisher"):
    """A TCPROS connection to publisher's topic, its handshake done, that then reads nothing: a
    stopped node. Its receive buffer is small, so the publisher's side fills within seconds."""
    caller = rospy.get_name() + "_stalled"
    master, end = rosgraph.Master(caller), rospy.Time.now() + rospy.Duration(20.0)
    while True:  # the tests may start before the node registered, or before it advertised the topic
        try:
            code, why, protocol = xmlrpc.client.ServerProxy(master.lookupNode(publisher)).requestTopic(
                caller, topic, [["TCPROS"]])
        except rosgraph.MasterError as exc:
            code, why = 0, str(exc)
        if code == 1:
            break
        assert rospy.Time.now() < end, why
        rospy.sleep(0.2)
    _, host, port = protocol
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 2048)
    sock.connect((host, port))
    sock.sendall(encode_ros_handshake_header({"callerid": caller, "topic": topic, "md5sum": msg_cls._md5sum,
                                              "type": msg_cls._type, "tcp_nodelay": "0"}))
    read_exactly(sock, struct.unpack("<I", read_exactly(sock, 4))[0])  # the publisher's header
    return sock


def read_exactly(sock, n):
    data = b""
    while len(data) < n:
        chunk = sock.recv(n - len(data))
        if not chunk:
            raise EOFError("the publisher closed the connection")
        data += chunk
    return data


class AabbPublisherTest(unittest.TestCase):
    def setUp(self):
        self.boxes = []
        self.lock = threading.Lock()
        rospy.Subscriber("aabb", AABB, self.on_aabb)
        self.joints = rospy.Publisher("joint_states", JointState, queue_size=50)

    def on_aabb(self, msg):
        with self.lock:
            self.boxes.append(msg)

    def publish_hip(self, angle, seconds, sent):
        rate = rospy.Rate(50)
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            js = JointState(name=["hip"], position=[angle])
            js.header.stamp = rospy.Time.now()
            sent[js.header.stamp] = angle
            self.joints.publish(js)
            rate.sleep()

    def test_box_follows_the_joint_with_its_stamp(self):
        sent = {}
        self.publish_hip(0.0, 2.0, sent)
        self.publish_hip(-math.pi / 2, 2.0, sent)
        rospy.sleep(0.5)
        with self.lock:
            boxes = list(self.boxes)
        self.assertGreater(len(boxes), 20, "too few AABBs published")
        seen, max_x = set(), {}
        for box in boxes:
            self.assertEqual(box.header.frame_id, "base_link")
            # tf2 carries stamps through a double: allow its rounding, far below one joint-state period.
            nearest = min(sent, key=lambda t: abs((t - box.header.stamp).to_nsec()))
            self.assertLess(abs((nearest - box.header.stamp).to_nsec()), 1000,
                            "AABB stamp %s is not the time of a joint state" % box.header.stamp)
            hip = sent[nearest]
            seen.add(hip)
            self.assertAlmostEqual(box.aabb_min.x + box.aabb_size.x, expected_max_x(hip) + TOLERANCE[0] / 2, 6)
            self.assertAlmostEqual(box.aabb_min.x, -0.2 - TOLERANCE[0] / 2, 6)
            self.assertAlmostEqual(box.aabb_size.y, 0.2 + TOLERANCE[1], 6)
            low_z = -0.3 if hip == 0.0 else -0.05
            self.assertAlmostEqual(box.aabb_min.z, low_z - TOLERANCE[2] / 2, 6)
            max_x.setdefault(hip, box.aabb_min.x + box.aabb_size.x)
        self.assertEqual(seen, {0.0, -math.pi / 2}, "the box did not follow both leg poses")
        self.assertAlmostEqual(max_x[-math.pi / 2] - max_x[0.0], 0.5 - 0.22, 6)  # grew by the stretched leg

    def test_every_robot_state_gets_a_box_when_the_states_come_at_the_rate(self):
        """Joint states at ~rate (50 Hz) in pairs, the second 0.6 of a period after the first: turns
        at a fixed rate alone box one of a pair that falls between two turns (a fifth of the states
        on average), and the turn after a turn that found no new state makes its box."""
        states = []
        rospy.Subscriber("/tf", rospy.AnyMsg, states.append)  # the robot states there are to box
        rospy.sleep(0.5)
        with self.lock:
            boxes_before = len(self.boxes)
        states_before = len(states)
        period = 1.0 / 50
        end = time.monotonic() + 4.0
        k = 0
        while time.monotonic() < end and not rospy.is_shutdown():
            for pause in (0.6 * period, 1.4 * period):
                k += 1
                js = JointState(name=["hip"], position=[0.2 + 1e-4 * k])
                js.header.stamp = rospy.Time.now()
                self.joints.publish(js)
                time.sleep(pause)
        rospy.sleep(0.3)
        with self.lock:
            boxes = len(self.boxes) - boxes_before
        states = len(states) - states_before
        self.assertGreater(states, 150)
        self.assertGreater(boxes, 0.9 * states, "%d boxes for %d robot states" % (boxes, states))

    def test_states_faster_than_the_rate_get_the_rate_and_the_last_state_its_box(self):
        """Joint states at 150 Hz to a node at ~rate 50 Hz: about 50 boxes a second, and the last
        state, which most often comes too soon after a box, boxed when the rate allows."""
        states = []
        rospy.Subscriber("/tf", rospy.AnyMsg, states.append)
        rospy.sleep(0.5)
        with self.lock:
            boxes_before = len(self.boxes)
        took, last = self.publish_hips_fast(3.0)
        rospy.sleep(0.5)
        with self.lock:
            got = self.boxes[boxes_before:]
        self.assertGreater(len(states), 300, "too few robot states on /tf")
        self.assertLessEqual(len(got), 50 * took + 3, "%d boxes in %.2f s at ~rate 50 Hz" % (len(got), took))
        self.assertGreater(len(got), 0.9 * 50 * took, "%d boxes in %.2f s at ~rate 50 Hz" % (len(got), took))
        self.assertLess(abs((got[-1].header.stamp - last).to_nsec()), 1000, "the last robot state got no box")

    def publish_hips_fast(self, seconds):
        """Joint states at 150 Hz for `seconds`: (how long it took, the last state's stamp)."""
        start, k, last = time.monotonic(), 0, None
        while time.monotonic() < start + seconds and not rospy.is_shutdown():
            k += 1
            js = JointState(name=["hip"], position=[0.3 + 1e-4 * k])
            js.header.stamp = last = rospy.Time.now()
            self.joints.publish(js)
            time.sleep(1.0 / 150)
        return time.monotonic() - start, last

    def test_a_body_of_static_frames_gets_no_more_than_the_rate_while_other_frames_move(self):
        """The static body's node hears the moving leg's tf at 150 Hz: its boxes on those messages
        and its own turns at the period share one pace, ~rate (50 Hz)."""
        boxes = []
        rospy.Subscriber("/static/aabb", AABB, boxes.append)
        rospy.sleep(0.5)
        first = len(boxes)
        took, _ = self.publish_hips_fast(3.0)
        got = len(boxes) - first
        self.assertGreater(got, 0.9 * 50 * took, "%d boxes in %.2f s at ~rate 50 Hz" % (got, took))
        self.assertLessEqual(got, 50 * took + 3, "%d boxes in %.2f s at ~rate 50 Hz" % (got, took))

    def test_a_body_of_static_frames_gets_a_box_at_every_turn(self):
        """Links on fixed joints alone: tf says nothing after /tf_static, and each turn's box holds
        then (stamped now), at ~rate (50 Hz)."""
        boxes = []
        rospy.Subscriber("/static/aabb", AABB, boxes.append)
        rospy.sleep(0.5)  # connected; no joint state is sent meanwhile
        first = len(boxes)
        rospy.sleep(2.0)
        got = boxes[first:]
        self.assertGreater(len(got), 60, "%d boxes in 2 s at ~rate 50 Hz" % len(got))
        stamps = [b.header.stamp for b in got]
        self.assertEqual(stamps, sorted(set(stamps)), "a static body's boxes are stamped at each turn")

    def test_a_subscriber_that_stops_reading_holds_up_no_box(self):
        """A stopped subscriber of body_shapes: the other subscribers still get a box for most robot
        states, the boxes it missed are counted, and what it is sent stays whole messages."""
        diagnostics = Diagnostics("/aabb_publisher", "aabb_publisher")
        shapes, states = [], []
        rospy.Subscriber("body_shapes", BodyShapes, shapes.append)
        rospy.Subscriber("/tf", rospy.AnyMsg, states.append)  # the robot states there are to box
        stalled = stalled_subscriber("/body_shapes", BodyShapes)
        rospy.sleep(1.0)
        with self.lock:
            before = len(self.boxes)
        shapes_before, states_before = len(shapes), len(states)
        self.publish_hip(0.0, 3.0, {})
        self.publish_hip(0.3, 3.0, {})
        rospy.sleep(0.2)
        with self.lock:
            boxes = len(self.boxes) - before
        states = len(states) - states_before
        # 6 s of states at up to 50 Hz: a writer waiting for the stopped subscriber would stop
        # within the first second, once its socket is full
        self.assertGreater(states, 100)
        self.assertGreater(boxes, 0.6 * states, "a stopped subscriber held up the AABBs")
        self.assertGreater(len(shapes) - shapes_before, 0.6 * states, "a subscriber that reads lost boxes")
        dropped = diagnostics.wait_until("messages dropped for subscribers reading too slowly", lambda v: v >= 1, 10.0)
        self.assertGreaterEqual(dropped, 1, "no box counted as dropped for the stopped subscriber")
        stalled.settimeout(1.0)
        seqs = []
        try:
            while True:
                size = struct.unpack("<I", read_exactly(stalled, 4))[0]
                seqs.append(BodyShapes().deserialize(read_exactly(stalled, size)).header.seq)
        except (socket.timeout, EOFError):
            pass
        stalled.close()
        self.assertGreater(len(seqs), 1, "the stopped subscriber got nothing once it read again")
        self.assertEqual(seqs, sorted(set(seqs)), "what the stopped subscriber got is not whole messages in order")

    def test_missing_transform_warns_naming_links_and_publishes_nothing(self):
        lost, logs = [], []
        rospy.Subscriber("/lost/aabb", AABB, lost.append)
        rospy.Subscriber("/rosout", Log, logs.append)  # what the node itself publishes
        rospy.sleep(6.0)  # longer than the warning's 5 s throttle
        self.assertEqual(lost, [], "an AABB was published without every link's transform")
        warnings = [m.msg for m in logs if m.name == "/lost/lost_aabb_publisher" and m.level == Log.WARN]
        self.assertTrue(any("no transform nowhere <- " in w and "leg" in w and "base_link" in w for w in warnings),
                        "no warning naming the missing links: %s" % warnings)

    def run_publisher(self, ns, urdf):
        if urdf is None:
            rospy.delete_param("/%s/robot_description" % ns) if rospy.has_param("/%s/robot_description" % ns) else None
        else:
            rospy.set_param("/%s/robot_description" % ns, urdf)
        proc = subprocess.run(["rosrun", "aabb_body_filter", "aabb_publisher", "__ns:=" + ns, "__name:=pub"],
                              capture_output=True, text=True, timeout=30)
        return proc.returncode, proc.stdout + proc.stderr

    def test_broken_urdf_exits_with_a_clear_error(self):
        code, out = self.run_publisher("broken", "<robot><link")
        self.assertNotEqual(code, 0)
        self.assertIn("not valid XML", out)

    def test_missing_robot_description_exits_with_a_clear_error(self):
        code, out = self.run_publisher("empty", None)
        self.assertNotEqual(code, 0)
        self.assertIn("no robot_description", out)

    def test_missing_mesh_names_the_link(self):
        urdf = ('<robot name="r"><link name="base_link"><collision><geometry>'
                '<mesh filename="package://aabb_body_filter/no/such.stl"/></geometry></collision></link></robot>')
        code, out = self.run_publisher("mesh", urdf)
        self.assertNotEqual(code, 0)
        self.assertIn("link 'base_link'", out)
        self.assertIn("no/such.stl", out)


if __name__ == "__main__":
    rospy.init_node("aabb_publisher_test")
    rostest.rosrun("aabb_body_filter", "aabb_publisher", AabbPublisherTest)
