"""filter_bag: removes the robot from the clouds and scans of a recorded bag, offline, with the live
nodes' policy (aabb_publisher's boxes, body_filter's filtering). See docs/filter_bag.md."""
import argparse
import itertools
import json
import os
import sys
import time

import rosbag
import rosgraph.names
import rospkg
import yaml

from aabb_body_filter import _core

from .attached_shapes import AttachError, extra_shapes_of
from .bag_filter import CLOUD, SCAN, TF_TOPICS, BagFilter
from .ros_conversions import AABB_TYPE, LINKS_TYPE, SHAPES_TYPE
from .malloc_tuning import keep_freed_memory
from .robot_boxes import BodyModel
from .urdf_model import UrdfError


class FilterBagError(Exception):
    pass


def parse_args(argv):
    p = argparse.ArgumentParser(prog="filter_bag", description=" ".join(__doc__.split("\n\n")[0].split()))
    p.add_argument("input", help="the recorded bag")
    p.add_argument("output", help="the bag to write (written under a temporary name, renamed at the end)")
    p.add_argument("--topics", nargs="+", metavar="TOPIC",
                   help="PointCloud2 and LaserScan topics to filter (default: every one in the bag)")
    p.add_argument("--urdf", metavar="FILE", help="the robot description (default: the robot_description "
                                                  "parameter of a running master)")
    p.add_argument("--params", nargs="+", default=[], metavar="YAML",
                   help="aabb_publisher and body_filter parameters, the nodes' names and defaults (e.g. "
                        "config/aabb_publisher.yaml config/body_filter.yaml)")
    p.add_argument("--suffix", default="", metavar="SUFFIX",
                   help="write filtered messages to <topic>SUFFIX beside the originals (e.g. _filtered) "
                        "instead of replacing them")
    p.add_argument("--use-recorded-boxes", action="store_true",
                   help="filter with the bag's own AABB / AABBArray messages instead of computing boxes")
    p.add_argument("--report", metavar="FILE", help="also write the counters as JSON")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary")
    args = p.parse_args(argv)
    if os.path.exists(args.output) and os.path.exists(args.input) and os.path.samefile(args.input, args.output):
        p.error("the output %s is the input %s: writing it would replace the recording; name another file"
                % (args.output, args.input))
    return args


NODES = ("aabb_publisher", "body_filter")  # the names a node-keyed YAML file files parameters under


def path_problem(args):
    """Why an output path cannot be written (one line), before anything is read or written; None if none."""
    for what, path in (("output", args.output), ("--report", args.report)):
        if path is None:
            continue
        folder = os.path.dirname(os.path.abspath(path))
        if os.path.isdir(path):
            return "%s %s is a folder, not a file" % (what, path)
        if not os.path.isdir(folder):
            return "%s %s: no folder %s" % (what, path, folder)
        if not os.access(folder, os.W_OK):
            return "%s %s: the folder %s is not writable" % (what, path, folder)
    return None


def load_params(paths):
    """(PublisherConfig, FilterConfig, ~extra_shapes' Attached shapes) from YAML files of the nodes'
    private parameters, each either flat or keyed by node (aabb_publisher: {...}, body_filter: {...})."""
    given, source = {}, {}
    for path in paths:
        try:
            with open(path) as f:
                values = yaml.safe_load(f) or {}
        except (OSError, yaml.YAMLError) as exc:
            raise FilterBagError("cannot read parameters %s: %s" % (path, exc)) from None
        if not isinstance(values, dict):
            raise FilterBagError("parameters %s: not a mapping of names to values" % path)
        for key in list(values):
            if str(key).strip("/") in NODES and isinstance(values[key], dict):
                values.update(values.pop(key))
        given.update(values)
        source.update({name: path for name in values})
    try:
        extra_shapes = extra_shapes_of(given.pop("extra_shapes", []))  # aabb_publisher's, read in Python
    except AttachError as exc:
        raise FilterBagError(str(exc)) from None
    publisher_names = set(_core.PublisherConfig.parameter_names())
    filter_names = set(_core.FilterConfig.parameter_names())
    names = sorted(given)
    unknown = _core.unknown_parameters(sorted(publisher_names | filter_names), names)
    if unknown:
        files = sorted({source[n] for n in names if n not in publisher_names | filter_names})
        raise FilterBagError("%s: unknown parameters (neither aabb_publisher's nor body_filter's): %s"
                             % (", ".join(files), ", ".join(unknown)))
    try:
        return (_core.PublisherConfig.from_params({k: v for k, v in given.items() if k in publisher_names}),
                _core.FilterConfig.from_params({k: v for k, v in given.items() if k in filter_names}), extra_shapes)
    except ValueError as exc:
        raise FilterBagError(str(exc)) from None


def robot_description(path):
    if path:
        try:
            with open(path) as f:
                return f.read()
        except OSError as exc:
            raise FilterBagError("cannot read the URDF %s: %s" % (path, exc)) from None
    try:
        import rosgraph
        return rosgraph.Master("/filter_bag").getParam("/robot_description")
    except Exception:  # no master, or no such parameter: both mean the same to the user
        raise FilterBagError("no robot description: give --urdf FILE (or run a master with robot_description, "
                             "or --use-recorded-boxes)") from None


def open_bag(path):
    try:
        return rosbag.Bag(path)
    except rosbag.ROSBagUnindexedException:
        raise FilterBagError("%s is not indexed (a recording cut short?): run 'rosbag reindex %s' first"
                             % (path, path)) from None
    except (rosbag.ROSBagException, OSError, ValueError) as exc:
        raise FilterBagError("cannot read %s: %s" % (path, exc)) from None


def topics_to_filter(bag, wanted, suffix):
    types = {topic: info.msg_type for topic, info in bag.get_type_and_topic_info().topics.items()}
    if wanted:
        wrong = [t for t in wanted if types.get(t) not in (CLOUD, SCAN)]
        if wrong:
            raise FilterBagError("not PointCloud2 or LaserScan topics of the bag: %s" % ", ".join(
                "%s (%s)" % (t, types.get(t, "absent")) for t in wrong))
        found = {t: types[t] for t in wanted}
    else:
        found = {t: ty for t, ty in types.items() if ty in (CLOUD, SCAN)}
    if not found:
        raise FilterBagError("the bag has no PointCloud2 or LaserScan topic")
    illegal = [t + suffix for t in found if not rosgraph.names.is_legal_name(t + suffix)]
    if illegal:
        raise FilterBagError("--suffix '%s': %s is not a legal topic name" % (suffix, ", ".join(illegal)))
    return found


def frames_missing_from_tf(bag, frames):
    """Those of `frames` that the bag's /tf and /tf_static never name; read only as far as the last of
    them first appears (a recording's first messages name every frame it has)."""
    missing = set(frames)
    for _, msg, _ in bag.read_messages(topics=list(TF_TOPICS)):
        for t in msg.transforms:
            missing.difference_update((t.header.frame_id.lstrip("/"), t.child_frame_id.lstrip("/")))
        if not missing:
            break
    return sorted(missing)


def check_sources(bag, args, publisher_config, extra_shapes):
    """The box source: a BodyModel, or None with --use-recorded-boxes; any fault before output."""
    types = {info.msg_type for info in bag.get_type_and_topic_info().topics.values()}
    if args.use_recorded_boxes:
        if not types & {AABB_TYPE, LINKS_TYPE, SHAPES_TYPE}:
            raise FilterBagError("--use-recorded-boxes: the bag has no %s, %s or %s messages" % (AABB_TYPE, LINKS_TYPE, SHAPES_TYPE))
        return None
    try:
        model = BodyModel(publisher_config, robot_description(args.urdf), rospkg.RosPack().get_path, extra_shapes)
    except UrdfError as exc:
        raise FilterBagError("%s%s" % ("the URDF %s: " % args.urdf if args.urdf else "", exc)) from None
    missing = frames_missing_from_tf(bag, [publisher_config.base_frame] + list(model.frames))
    if missing:
        raise FilterBagError("the bag's /tf and /tf_static never name %s: no box could be made (frames the "
                             "box counts, and ~base_frame)" % ", ".join(missing))
    return model


class Progress:
    """A tqdm bar on a terminal (messages done, MB/s, time left); nothing in a pipe."""

    def __init__(self, total, enabled):
        self.bar = None
        if enabled and sys.stderr.isatty():
            from tqdm import tqdm
            self.bar = tqdm(total=total, unit="msg", file=sys.stderr, dynamic_ncols=True)
        self.bytes, self.started = 0, time.monotonic()

    def update(self, size):
        self.bytes += size
        if self.bar is not None:
            self.bar.update(1)
            self.bar.set_postfix_str("%.0f MB/s" % (self.bytes / 1e6 / max(time.monotonic() - self.started, 1e-6)),
                                     refresh=False)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def filter_bag(args):
    bag = open_bag(args.input)
    with bag:
        publisher_config, filter_config, extra_shapes = load_params(args.params)
        filtered = topics_to_filter(bag, args.topics, args.suffix)
        model = check_sources(bag, args, publisher_config, extra_shapes)
        pipeline = BagFilter(publisher_config, filter_config, model, filtered, args.suffix)
        partial = partial_name(args.output)
        progress = Progress(bag.get_message_count(), not args.quiet)
        started = time.monotonic()
        try:
            with rosbag.Bag(partial, "w", compression=bag_compression(bag)) as out:
                def write(topic, msg, t, connection):
                    if topic != connection.get("topic", topic):
                        connection = dict(connection, topic=topic)
                    if isinstance(msg, tuple):
                        out.write(topic, msg, t, raw=True, connection_header=connection)
                    else:
                        out.write(topic, msg, t, connection_header=connection)

                def read():
                    for item in bag.read_messages(raw=True, return_connection_header=True):
                        progress.update(len(item[1][1]))
                        yield item
                try:
                    pipeline.run(read(), write)
                except ValueError as exc:  # a message whose bytes are not what its connection says
                    raise FilterBagError("%s: %s" % (args.input, exc)) from None
            os.replace(partial, args.output)
        except BaseException:
            if os.path.exists(partial):
                os.unlink(partial)
            raise
        finally:
            progress.close()
        seconds = time.monotonic() - started
        duration = bag.get_end_time() - bag.get_start_time() if bag.get_message_count() else 0.0
    return summary(pipeline, filtered, seconds, duration, progress.bytes)


def partial_name(output):
    """A name beside `output` that no file has: created by rosbag itself, as truncating an existing
    file makes ext4 write the whole bag out to disk when it is closed."""
    folder, name = os.path.split(os.path.abspath(output))
    for k in itertools.count():
        partial = os.path.join(folder, ".%s.%d.%d.partial" % (name, os.getpid(), k))
        if not os.path.exists(partial):
            return partial


def bag_compression(bag):
    compression = bag.get_compression_info().compression
    return compression if compression in (rosbag.Compression.BZ2, rosbag.Compression.LZ4) else rosbag.Compression.NONE


def summary(pipeline, filtered, seconds, duration, size):
    topics = {}
    for topic, (level, text, values) in pipeline.reports().items():
        topics[topic] = dict(values, type=filtered[topic], status=text)
        for key in ("input rate (Hz)", "output rate (Hz)", "mean processing time (ms)", "max processing time (ms)",
                    "ROS time jumps back"):
            topics[topic].pop(key, None)
    return {"topics": topics, "seconds": round(seconds, 3), "bag seconds": round(duration, 3),
            "MB read": round(size / 1e6, 1), "warnings": dict(pipeline.warnings)}


def print_summary(report, out):
    print("filter_bag: %.1f s for %.1f s of recording (%.1fx real time), %.0f MB read"
          % (report["seconds"], report["bag seconds"], report["bag seconds"] / max(report["seconds"], 1e-9),
             report["MB read"]), file=out)
    for topic, values in report["topics"].items():
        kind, points = ("scans", "beams") if values["type"] == SCAN else ("clouds", "points")
        drops = ", ".join("%s %s" % (k[len("dropped: "):], v) for k, v in values.items()
                          if k.startswith("dropped: ") and v != "0") or "none"
        print("  %s: %s in %s, out %s (unfiltered %s), %s in %s, out %s; dropped: %s"
              % (topic, kind, values["messages in"], values["messages out"], values["messages passed unfiltered"],
                 points, values["points or beams in"], values["points or beams out"], drops), file=out)
    for line, count in report["warnings"].items():
        print("  %s%s" % (line.replace("\n", "\n  "), " (x%d)" % count if count > 1 else ""), file=out)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    problem = path_problem(args)
    if problem:
        print("filter_bag: error: %s" % problem, file=sys.stderr)
        return 2
    keep_freed_memory()
    try:
        report = filter_bag(args)
    except FilterBagError as exc:
        print("filter_bag: error: %s" % exc, file=sys.stderr)
        return 1
    if args.report:
        with open(args.report, "w") as f:
            json.dump(report, f, indent=2)
    if not args.quiet:
        print_summary(report, sys.stdout)
    return 0
