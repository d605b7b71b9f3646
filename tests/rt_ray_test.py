#!/usr/bin/python3
"""rostest node: the ray test (~shadow_test) on the moving arm's exact body, through both filters.
Seen from the sensor (~sensor_frame, inside the base's box), around the hand as the arm swings: a
point straight behind it within ~max_shadow_distance is removed, one beyond that distance or beside
the hand is kept, one just in front within ~range_tolerance is removed, one farther in front is kept,
and the base that holds the sensor is left out (a point behind its face is kept). Every test point
lies outside the padded shapes, so the containment alone would keep them all. The truth is the
URDF's geometry written in rt_body_shapes.py, sampled along each ray here, and tf; the nodelet
publishes byte for byte what the rospy node does."""
import unittest

import numpy as np
import rospy
import rostest

from aabb_body_filter.msg import BodyShapes
from aabb_body_filter.ros_conversions import transform_matrix
from aabb_body_filter.transforms import apply
from arm_scene import ArmScene
from filter_test_helpers import Topic
from rt_body_shapes import PAD, SHAPES
from transforms_for_tests import transform_stamped

HAND_RADIUS = 0.06
STEP = 0.0005  # m between the samples of a ray
MARGIN = 0.005  # m: a point counts only when the truth holds this much either way


class RayTestTest(unittest.TestCase):
    def setUp(self):
        self.sensor_frame = rospy.get_param("~sensor_frame")
        # the sensor's origin inside the base's box
        self.scene = ArmScene(static_frames=[transform_stamped("base_link", self.sensor_frame, xyz=(0.02, 0.01, 0.0))])
        self.tf = self.scene.tf
        self.shapes = Topic("/body_shapes", BodyShapes)
        self.max_shadow = rospy.get_param("~max_shadow_distance")
        self.tolerance = rospy.get_param("~range_tolerance")

    def tearDown(self):
        self.scene.stop()

    def pose(self, frame, stamp):
        return transform_matrix(self.tf.lookup_transform("base_link", frame, stamp, rospy.Duration(1.0)).transform)

    def shadowed(self, poses, o, p, grow, links):
        """Whether the ray o -> p, extended by ~range_tolerance, meets one of the links' shapes (grown by
        `grow`) no more than ~max_shadow_distance in front of p, sampled every STEP."""
        length = np.linalg.norm(p - o)
        u = (p - o) / length
        t = np.arange(0.0, length + self.tolerance, STEP)
        samples = o + t[:, None] * u
        for name in links:
            inside, _ = SHAPES[name]
            hit = inside(apply(np.linalg.inv(poses[name]), samples), grow)
            if hit.any() and length - t[np.argmax(hit)] <= self.max_shadow + grow:
                return True
        return False

    def in_padded_shape(self, poses, p):
        return any(inside(apply(np.linalg.inv(poses[name]), p[None]), PAD + MARGIN)[0]
                   for name, (inside, _) in SHAPES.items())

    def test_behind_in_front_beside_and_the_mount_left_out(self):
        moving = [name for name in SHAPES if name != "base_link"]
        checked = {kind: 0 for kind in ("behind", "beyond", "beside", "in front", "farther in front", "mount")}
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        rounds = 0
        while min(checked.values()) < 2 and rospy.Time.now() < deadline:
            rospy.sleep(0.7)
            stamp = self.shapes.messages[-1].header.stamp
            poses = {name: self.pose(name, stamp) for name in SHAPES}
            o = self.pose(self.sensor_frame, stamp)[:3, 3]
            c = poses["hand"][:3, 3]
            distance = np.linalg.norm(c - o)
            u = (c - o) / distance
            side = np.cross(u, [0.0, 0.0, 1.0])
            side /= np.linalg.norm(side)
            turn = np.arcsin((HAND_RADIUS + 0.03) / distance)  # the ray passes 3 cm beside the hand
            beside = np.cos(turn) * u + np.sin(turn) * side
            near = distance - HAND_RADIUS  # where the ray enters the hand
            wanted = {  # kind: (point, removed)
                "behind": (o + u * (near + self.max_shadow - 0.08), True),
                "beyond": (o + u * (near + self.max_shadow + 0.08), False),
                "beside": (o + beside * (distance + 0.3), False),
                "mount": (o + np.array([0.0, 0.0, -0.4]), False),
            }
            # in front: along rays that meet the hand off its centre, on each side (the forearm comes in on one)
            for w in (np.cos(0.35 * turn) * u + np.sin(0.35 * turn) * v for v in (side, -side, np.cross(u, side), -np.cross(u, side))):
                along = w.dot(c - o)
                entry = along - np.sqrt(HAND_RADIUS ** 2 - (distance ** 2 - along ** 2))
                wanted["in front %d" % len(wanted)] = (o + w * (entry - self.tolerance + 0.01), True)
                wanted["farther in front %d" % len(wanted)] = (o + w * (entry - self.tolerance - 0.03), False)
            removed, kept = [], []
            for kind, (p, remove) in wanted.items():
                if self.in_padded_shape(poses, p):
                    continue  # the containment would remove it: no test of the ray test
                # the truth, by sampling, with a margin both ways; the base holds the sensor
                sure = self.shadowed(poses, o, p, -MARGIN, moving) if remove else \
                    not self.shadowed(poses, o, p, MARGIN, moving)
                if not sure:
                    continue  # another link in the way at this pose of the arm
                if kind == "mount":  # behind the base's face, seen from inside it
                    self.assertTrue(self.shadowed(poses, o, p, -MARGIN, ["base_link"]))
                (removed if remove else kept).append(p)
                checked[kind.rstrip(" 0123456789")] += 1
            far = np.array([[3.0, 0.0, 0.0], [0.0, -4.0, 1.0]])
            self.scene.check_filters(self, np.array(removed).reshape(-1, 3), np.concatenate([np.array(kept).reshape(-1, 3), far]),
                                     stamp, seed=rounds)
            rounds += 1
        self.assertGreaterEqual(min(checked.values()), 2, "kinds of points checked fewer than twice: %s" % checked)


if __name__ == "__main__":
    rospy.init_node("ray_test_test")
    rostest.rosrun("aabb_body_filter", "ray_test", RayTestTest)
