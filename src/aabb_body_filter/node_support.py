"""What the rospy nodes share: parameters checked by the core, diagnostics through time jumps."""
import sys
import threading
import time

import diagnostic_updater
import rospy
from dynamic_reconfigure.server import Server as ReconfigureServer

from aabb_body_filter import _core

CLOUD_BUFF_SIZE = 2 ** 26  # bytes: above the largest cloud, or rospy cannot drop old clouds (queue_size) in time


KIND_NAMES = {_core.ParamKind.DOUBLE: "double", _core.ParamKind.INT: "int", _core.ParamKind.BOOL: "bool",
              _core.ParamKind.STRING: "string", _core.ParamKind.CHOICE: "string", _core.ParamKind.DOUBLES: "double[3]",
              _core.ParamKind.STRINGS: "string list", _core.ParamKind.NUMBER_MAP: "dict link: double"}


def exit_on_help(node, summary, topics, table, extra=()):
    """With -h or --help among the arguments: prints what the node does, its topics and its parameters
    (the rows of a core table, or of `declared` ones: type, default, unit, range, doc; `extra` lines after
    them) and exits 0, before any master is asked for anything."""
    if not {"-h", "--help"} & set(sys.argv[1:]):
        return
    print("usage: rosrun aabb_body_filter %s [__name:=NAME] [_PARAM:=VALUE ...] [TOPIC:=REMAPPED ...]\n" % node)
    print(summary + "\n\ntopics:")
    for line in topics:
        print("  " + line)
    tunable = any(row["tunable"] for row in table)
    print("\nparameters (private%s):" % ("; tunable: changed while it runs by dynamic_reconfigure" if tunable else ""))
    for row in table:
        print("  " + parameter_line(row))
    for line in extra:
        print("  " + line)
    sys.exit(0)


def parameter_line(row):
    """One parameter of a core table as --help prints it: ~name (type, default, unit, range) doc."""
    kind = _core.ParamKind(row["kind"])
    facts = [KIND_NAMES[kind], repr(row["default"]) if kind in (_core.ParamKind.STRING, _core.ParamKind.CHOICE)
             else str(row["default"]).lower() if kind == _core.ParamKind.BOOL else str(row["default"])]
    if row["unit"]:
        facts.append(row["unit"])
    if kind == _core.ParamKind.INT:
        facts.append("%d to %d" % (row["lo"], row["hi"]))
    elif kind in (_core.ParamKind.DOUBLE, _core.ParamKind.DOUBLES):
        facts.append("%g to %g" % (row["lo"], row["hi"]))
    if row["choices"]:
        facts.append(" | ".join(row["choices"]))
    if row["tunable"]:
        facts.append("tunable")
    return "~%s (%s): %s" % (row["name"], ", ".join(facts), row["doc"])


def load_config(config_class, node, extra=()):
    """The node's checked parameters; a bad one stops the node with one line naming it. Private
    parameters neither its table nor `extra` names are warned of, with the name meant if it was mistyped."""
    given = private_given(node, config_class.known_names() + list(extra))
    try:
        return config_class.from_params(given)
    except ValueError as exc:
        rospy.logfatal("%s: %s" % (node, exc))
        sys.exit(1)


def private_given(node, known):
    """The node's private parameters {name: value}, with one warning naming those `known` lacks (and the
    name meant, when one was mistyped)."""
    given = rospy.get_param("~", {})
    unknown = _core.unknown_parameters(known, sorted(given))
    if unknown:
        rospy.logwarn("%s: %s" % (node, _core.unknown_parameters_line(unknown)))
    return given


def private_params():
    """The node's private parameters, to be read with the core's checks (_core.ParamReader)."""
    return _core.ParamReader(rospy.get_param("~", {}))


def declared(name, kind, default, doc, lo=None, hi=None, unit=""):
    """A parameter of a node with no core table (the demo's), as a row of the core's tables: one
    declaration for its reading, its checks and its --help line."""
    return {"name": name, "kind": int(kind), "default": default, "lo": lo, "hi": hi, "unit": unit, "choices": [],
            "tunable": False, "doc": doc}


def read_declared(node, rows, extra=()):
    """{name: value} of the private parameters `rows` declare, each read with the core's checks (a
    ValueError names the bad one); names neither `rows` nor `extra` has are warned of, as load_config does."""
    p = _core.ParamReader(private_given(node, [r["name"] for r in rows] + list(extra)))
    read = {_core.ParamKind.DOUBLE: lambda r: p.number(r["name"], r["default"], r["lo"], r["hi"], r["unit"]),
            _core.ParamKind.INT: lambda r: p.integer(r["name"], r["default"], r["lo"], r["hi"]),
            _core.ParamKind.BOOL: lambda r: p.boolean(r["name"], r["default"]),
            _core.ParamKind.STRING: lambda r: p.text(r["name"], r["default"], allow_empty=False),
            _core.ParamKind.STRINGS: lambda r: p.texts(r["name"], r["default"])}
    return {r["name"]: read[_core.ParamKind(r["kind"])](r) for r in rows}


def start_diagnostics(task, report):
    """Publishes report() -> (level, summary, [(key, value)]) as the diagnostics task `task`."""
    def fill(status):
        level, summary, values = report()
        status.summary(level, summary)
        for key, value in values:
            status.add(key, value)
        return status
    updater = diagnostic_updater.Updater()
    updater.setHardwareID("aabb_body_filter")
    updater.add(task, fill)
    _publish_through_time_jumps(updater)


def _publish_through_time_jumps(updater):
    """Publishes every DIAGNOSTICS_PERIOD s of wall time: rospy.Timer and Updater.update stop when ROS
    time jumps back, and diagnostics must go on through it."""
    def loop():
        while not rospy.is_shutdown():
            time.sleep(_core.DIAGNOSTICS_PERIOD)
            try:
                updater.force_update()
            except rospy.ROSException:  # closing at shutdown
                return
    threading.Thread(target=loop, name="diagnostics", daemon=True).start()


def serve_reconfigure(config_type, node, reconfigure):
    """dynamic_reconfigure of a node's tunable parameters, started after they passed the core's checks.
    reconfigure(requested) is the core's (FilterSession or a Tuning): it checks the request as at
    start-up and answers (values in force, line to log, refused); the answer is what is in force."""
    def on_request(config, _level):
        values, line, refused = reconfigure(dict(config))
        if refused:
            rospy.logerr("%s: %s" % (node, line))
        elif line:
            rospy.loginfo("%s: %s" % (node, line))
        config.update(values)
        return config
    return ReconfigureServer(config_type, on_request)
