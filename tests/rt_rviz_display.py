#!/usr/bin/python3
"""rostest node: rviz (under Xvfb) draws the AABB display where tf puts the box, and nothing for an
invalid AABB or a box without transform; the AABBArray display draws each link box turned as its
link; the BodyShapes display draws each shape as itself. Screenshots are kept as PNG in ~screenshot_dir."""
import os
import subprocess
import time
import unittest

import matplotlib.image
import numpy as np
import rospy
import rostest
import tf2_ros

from geometry_msgs.msg import Point
from shape_msgs.msg import MeshTriangle, SolidPrimitive

from aabb_body_filter.msg import AABB, AABBArray, BodyShape, BodyShapes, LinkAABB
from transforms_for_tests import transform_stamped

BACKGROUND = np.array([48, 48, 48]) / 255.0
PIXELS_PER_METRE = 100  # TopDownOrtho scale in tests/rviz/aabb_test.rviz


def screenshot(path):
    xwd = subprocess.run(["xwd", "-root", "-silent", "-display", os.environ["DISPLAY"]], capture_output=True,
                         check=True).stdout
    # PNG24: ImageMagick would write a grey-only screen as a one-channel PNG
    subprocess.run(["/usr/bin/convert", "xwd:-", "png24:" + path], input=xwd, check=True)
    image = matplotlib.image.imread(path)
    return np.dstack([image] * 3) if image.ndim == 2 else image[..., :3]


def render_centre(image):
    """Centre (row, col) of the render panel: the rows and columns mostly of the background colour."""
    background = np.abs(image - BACKGROUND).max(axis=2) < 3 / 255.0
    rows = np.nonzero(background.sum(axis=1) > 0.3 * image.shape[1])[0]
    cols = np.nonzero(background.sum(axis=0) > 0.3 * image.shape[0])[0]
    if len(rows) < 100 or len(cols) < 100:
        return None
    return (rows.min() + rows.max()) // 2, (cols.min() + cols.max()) // 2


def describe(image):
    """What a screenshot without a render panel shows, for the failure message."""
    background = np.abs(image - BACKGROUND).max(axis=2) < 3 / 255.0
    return "%dx%d pixels, %.1f%% of the background colour, mean colour %s" % (
        image.shape[1], image.shape[0], 100.0 * background.mean(), np.round(image.reshape(-1, 3).mean(axis=0), 3))


def colourfulness(image, centre, dx_m, dy_m, channel, half=20):
    """Mean of one channel minus the larger other one over a square patch around a point given in
    metres from the view centre (channel 1: green, 2: blue)."""
    r = int(centre[0] - dy_m * PIXELS_PER_METRE)  # y up in the top-down view
    c = int(centre[1] + dx_m * PIXELS_PER_METRE)
    patch = image[r - half:r + half, c - half:c + half]
    others = [k for k in range(3) if k != channel]
    return float(np.mean(patch[..., channel] - np.maximum(patch[..., others[0]], patch[..., others[1]])))


def greenness(image, centre, dx_m, dy_m, half=20):
    return colourfulness(image, centre, dx_m, dy_m, 1, half)


class RvizDisplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = rospy.get_param("~screenshot_dir")
        os.makedirs(cls.folder, exist_ok=True)
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        # the box frame sits 1 m along x of the fixed frame
        cls.tf.sendTransform(transform_stamped("map", "base_link", xyz=(1.0, 0.0, 0.0)))
        cls.pub = rospy.Publisher("/aabb_test", AABB, queue_size=1, latch=True)
        cls.links_pub = rospy.Publisher("/aabb_links_test", AABBArray, queue_size=1, latch=True)
        cls.shapes_pub = rospy.Publisher("/body_shapes_test", BodyShapes, queue_size=1, latch=True)
        # rviz subscribes once its displays are loaded: a render panel is only looked for after that
        end = time.monotonic() + 120.0
        while not all(p.get_num_connections() for p in (cls.pub, cls.links_pub, cls.shapes_pub)):
            if time.monotonic() > end:
                raise AssertionError("rviz did not subscribe to the test topics in 120 s (its output is above)")
            time.sleep(0.5)

    def show_until(self, pub, msg, path, measure, shown, timeout=60.0):
        """Publishes msg until shown(values) holds for the screenshot's values = measure(image, centre),
        or the timeout passed; returns the values."""
        end = time.monotonic() + timeout
        while True:
            msg.header.stamp = rospy.Time.now()
            pub.publish(msg)
            time.sleep(1.0)
            image = screenshot(os.path.join(self.folder, path))
            centre = render_centre(image)
            if centre is not None:
                values = measure(image, centre)
                if shown(values) or time.monotonic() > end:
                    return values
            elif time.monotonic() > end:
                self.fail("no rviz render panel in the screenshot %s (%s)" % (path, describe(image)))

    def show(self, aabb, name, want_box):
        """Publishes until the screenshot shows (or still lacks) the box; returns the greenness values."""
        def measure(image, centre):
            return {"inside": greenness(image, centre, 1.0, 0.0), "origin": greenness(image, centre, 0.0, 0.0),
                    "beside": greenness(image, centre, 1.0, 1.2)}
        return self.show_until(self.pub, aabb, "rviz_%s.png" % name, measure,
                               lambda values: (values["inside"] > 0.2) == want_box)

    def aabb(self, frame="base_link"):
        msg = AABB()
        msg.header.frame_id = frame
        msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z = -0.5, -0.5, -0.5
        msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z = 1.0, 1.0, 1.0
        return msg

    def test_box_drawn_where_tf_puts_it_and_nothing_for_bad_input(self):
        shown = self.show(self.aabb(), "valid", want_box=True)
        self.assertGreater(shown["inside"], 0.2, "the box's colour is missing where the box must be")
        self.assertLess(shown["origin"], 0.05, "box drawn at the fixed frame's origin: tf not applied")
        self.assertLess(shown["beside"], 0.05, "box colour beside the box")

        invalid = self.aabb()
        invalid.aabb_size.y = float("nan")
        hidden = self.show(invalid, "invalid", want_box=False)
        self.assertLess(hidden["inside"], 0.05, "an invalid AABB was drawn")

        self.show(self.aabb(), "valid_again", want_box=True)
        lost = self.show(self.aabb(frame="nowhere"), "no_transform", want_box=False)
        self.assertLess(lost["inside"], 0.05, "a box without transform was drawn")


    def link_boxes(self, norm=1.0):
        """In base_link (1 m along x of map): a 1.0 x 0.3 box turned 45 degrees about z at (-1, 1), and
        a 0.4 x 0.4 one at (-1, -1); in map they are centred at (0, 1) and (0, -1)."""
        msg = AABBArray()
        msg.header.frame_id = "base_link"
        for y, size, yaw in ((1.0, (1.0, 0.3), np.pi / 4), (-1.0, (0.4, 0.4), 0.0)):
            b = LinkAABB(link="link%d" % len(msg.boxes))
            b.pose.position.x, b.pose.position.y = -1.0, y
            b.pose.orientation.z, b.pose.orientation.w = norm * np.sin(yaw / 2), norm * np.cos(yaw / 2)
            b.aabb_min.x, b.aabb_min.y, b.aabb_min.z = -size[0] / 2, -size[1] / 2, -0.1
            b.aabb_size.x, b.aabb_size.y, b.aabb_size.z = size[0], size[1], 0.2
            msg.boxes.append(b)
        return msg

    def show_links(self, msg, name, want_boxes):
        def measure(image, centre):
            return {where: colourfulness(image, centre, x, y, 2, half=6) for where, (x, y) in {
                "turned": (0.0, 1.0), "along": (0.3, 1.3), "across": (0.3, 0.7), "square": (0.0, -1.0),
                "between": (0.0, 0.0)}.items()}
        return self.show_until(self.links_pub, msg, "rviz_links_%s.png" % name, measure,
                               lambda values: (values["turned"] > 0.2) == want_boxes)

    def test_link_boxes_drawn_turned_at_their_poses(self):
        shown = self.show_links(self.link_boxes(), "valid", want_boxes=True)
        for where in ("turned", "along", "square"):
            self.assertGreater(shown[where], 0.2, "no link box colour at %s: %s" % (where, shown))
        # inside the turned box's axis-aligned bounds but outside the box itself
        self.assertLess(shown["across"], 0.05, "the turned box is drawn unturned: %s" % shown)
        self.assertLess(shown["between"], 0.05, "colour between the link boxes: %s" % shown)
        hidden = self.show_links(self.link_boxes(norm=2.0), "invalid", want_boxes=False)
        self.assertLess(hidden["turned"], 0.05, "link boxes with a bad quaternion were drawn")

    def body_shapes(self, radius=0.4):
        """In base_link (1 m along x of map): a cylinder (radius, 0.2 m high, about z) centred at map (-2, 0),
        a ball of 0.3 m at map (-2, 1.5), a triangular prism (a hull) at map (-2, -1.5) and a cone (0.6 m
        high, radius 0.3) lying along map x at (-3, 0.75), its tip towards +x."""
        msg = BodyShapes()
        msg.header.frame_id = "base_link"
        triangle = [(0.4, 0.0), (-0.2, 0.35), (-0.2, -0.35)]
        prism = [Point(x, y, z) for z in (-0.1, 0.1) for x, y in triangle]
        faces = [(0, 2, 1), (3, 4, 5)] + [f for k in range(3) for f in ((k, (k + 1) % 3, 3 + (k + 1) % 3),
                                                                       (k, 3 + (k + 1) % 3, 3 + k))]
        for y, primitive in ((0.0, SolidPrimitive(type=SolidPrimitive.CYLINDER, dimensions=[0.2, radius])),
                             (1.5, SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[0.3])),
                             (-1.5, SolidPrimitive(type=0))):
            s = BodyShape(link="link%d" % len(msg.shapes), primitive=primitive)
            s.pose.position.x, s.pose.position.y, s.pose.orientation.w = -3.0, y, 1.0
            if primitive.type == 0:
                s.hull.vertices = prism
                s.hull.triangles = [MeshTriangle(vertex_indices=list(f)) for f in faces]
            msg.shapes.append(s)
        cone = BodyShape(link="cone", primitive=SolidPrimitive(type=SolidPrimitive.CONE, dimensions=[0.6, 0.3]))
        cone.pose.position.x, cone.pose.position.y = -4.0, 0.75
        cone.pose.orientation.y = cone.pose.orientation.w = np.sqrt(0.5)  # its z axis along x
        msg.shapes.append(cone)
        return msg

    def show_shapes(self, msg, name, want_shapes):
        def measure(image, centre):
            return {where: colourfulness(image, centre, x, y, 0, half=5) for where, (x, y) in {
                "cylinder": (-2.0, 0.0), "cylinder's box corner": (-2.0 + 0.34, 0.34), "cylinder's rim": (-2.0 + 0.3, 0.0),
                "ball": (-2.0, 1.5), "ball's box corner": (-2.0 + 0.26, 1.5 + 0.26),
                "hull": (-2.0, -1.5), "hull's box corner": (-2.0 + 0.3, -1.5 + 0.3), "between": (-2.0, 0.75),
                # 0.1 m from its base its radius is 0.25, 0.1 m from its tip 0.05: beside both at 0.15
                "cone": (-3.1, 0.75), "beside the cone's base": (-3.2, 0.9), "beside the cone's tip": (-2.8, 0.9),
            }.items()}
        return self.show_until(self.shapes_pub, msg, "rviz_shapes_%s.png" % name, measure,
                               lambda values: (values["cylinder"] > 0.2) == want_shapes)

    def test_body_shapes_drawn_as_themselves(self):
        shown = self.show_shapes(self.body_shapes(), "valid", want_shapes=True)
        for where in ("cylinder", "cylinder's rim", "ball", "hull", "cone", "beside the cone's base"):
            self.assertGreater(shown[where], 0.2, "no shape colour at the %s: %s" % (where, shown))
        for where in ("cylinder's box corner", "ball's box corner", "hull's box corner", "between",
                      "beside the cone's tip"):
            self.assertLess(shown[where], 0.05, "shape colour at the %s (a box drawn?): %s" % (where, shown))
        hidden = self.show_shapes(self.body_shapes(radius=0.0), "invalid", want_shapes=False)
        self.assertLess(hidden["cylinder"], 0.05, "shapes with a cylinder of radius 0 were drawn")


if __name__ == "__main__":
    rospy.init_node("rviz_display_test")
    rostest.rosrun("aabb_body_filter", "rviz_display", RvizDisplayTest)
