"""Bags as a robot records them, for the offline tool's tests: the one-leg robot (tests/urdf/one_leg.urdf)
swinging its leg (tf at 50 Hz), a lidar turning on a mast (tf), clouds and scans at 10 Hz, between
two tf updates."""
import numpy as np
import rosbag
import rospy
from sensor_msgs.msg import JointState, LaserScan
from tf2_msgs.msg import TFMessage

from filter_test_helpers import cloud_message, make_cloud
from transforms_for_tests import transform_stamped

START = 1000.0
TF_PERIOD, SENSOR_PERIOD, SENSOR_OFFSET = 0.02, 0.1, 0.01
# lidar frame points: far away (always kept), and a fan towards the robot below the mast
CLOUD_POINTS = [[5.0, 0.0, 0.0]] + [[r, y, 0.0] for r in (0.2, 0.3, 0.4, 0.5) for y in (-0.3, -0.1, 0.0, 0.1, 0.3)]
BEAMS, SCAN_SECONDS = 181, 0.05
LIDAR_PITCH = 1.0  # rad, looking down at the robot from the mast


def transform(parent, child, stamp, xyz=(0, 0, 0), pitch=0.0, yaw=0.0):
    return transform_stamped(parent, child, stamp, xyz, pitch=pitch, yaw=yaw)


def leg_pitch(t):
    return 0.8 * np.sin(2.0 * t)


def lidar_yaw(t):
    return 0.6 * np.sin(1.5 * t)


def write_robot_bag(path, seconds=4.0, scans=True, clouds=True, extra=None):
    """Writes the bag; returns the cloud (clouds.Cloud) every /points message carries."""
    cloud = make_cloud("velodyne", CLOUD_POINTS)
    with rosbag.Bag(path, "w") as bag:
        t0 = rospy.Time.from_sec(START)
        bag.write("/tf_static", TFMessage([transform("base_link", "head", t0, (0, 0, 0.1)),
                                           transform("leg", "foot", t0, (0, 0, -0.3)),
                                           transform("base_link", "mast", t0, (0, 0, 0.3))]), t0)
        for k in range(int(round(seconds / TF_PERIOD))):
            s = TF_PERIOD * k
            t = rospy.Time.from_sec(START + s)
            bag.write("/tf", TFMessage([transform("base_link", "leg", t, (0.2, 0, 0), pitch=leg_pitch(s)),
                                        transform("mast", "lidar_link", t, pitch=LIDAR_PITCH, yaw=lidar_yaw(s))]), t)
            bag.write("/joint_states", JointState(header=rospy.Header(stamp=t), name=["hip"], position=[leg_pitch(s)]), t)
        for k in range(int(round(seconds / SENSOR_PERIOD))):
            t = rospy.Time.from_sec(START + SENSOR_PERIOD * k + SENSOR_OFFSET)
            if clouds:
                bag.write("/points", cloud_message(cloud, "lidar_link", t), t)
            if scans:
                bag.write("/scan", scan_message(t), t)
        for topic, msg, t in extra or []:
            bag.write(topic, msg, t)
    return cloud


def scan_message(stamp):
    """A scan in lidar_link seeing the body below the mast and the walls around."""
    scan = LaserScan()
    scan.header.frame_id, scan.header.stamp = "lidar_link", stamp
    scan.angle_min, scan.angle_max = -np.pi / 2, np.pi / 2
    scan.angle_increment = np.pi / (BEAMS - 1)
    scan.time_increment = SCAN_SECONDS / (BEAMS - 1)
    scan.range_min, scan.range_max = 0.05, 20.0
    scan.ranges = [0.3 if abs(i - BEAMS // 2) < 20 else 3.0 for i in range(BEAMS)]  # the body top, the walls
    return scan
