#!/usr/bin/python3
"""A plain copy of a bag with rosbag's API (raw read, raw write): bench_filter_bag's baseline, a process
of its own as filter_bag is. Usage: copy_bag.py IN OUT"""
import sys

import rosbag


def copy_bag(src, dst):
    with rosbag.Bag(src) as bag, rosbag.Bag(dst, "w") as out:
        for topic, raw, t, connection in bag.read_messages(raw=True, return_connection_header=True):
            out.write(topic, raw, t, raw=True, connection_header=connection)


if __name__ == "__main__":
    copy_bag(sys.argv[1], sys.argv[2])
