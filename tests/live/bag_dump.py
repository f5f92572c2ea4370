#!/usr/bin/python3
"""Prints a ROS 1 bag as one JSON object, read with Debian's python3-rosbag:
{"topics": {name: {"type", "count"}}, "messages": [{"topic", "t_ns", "msg": {field: value}}]}
Message classes come from the definitions stored in the bag (kinova_msgs is not installed).
Usage: bag_dump.py FILE.bag   (exit 3 when the rosbag module is missing)"""
import json
import sys

try:
    import genpy
    import rosbag
except ImportError as e:
    print(f"bag_dump.py: {e}", file=sys.stderr)
    sys.exit(3)


def plain(value):
    if isinstance(value, (genpy.Time, genpy.Duration)):
        return value.to_nsec()
    if hasattr(value, "__slots__"):
        return {name: plain(getattr(value, name)) for name in value.__slots__}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return value


def main():
    with rosbag.Bag(sys.argv[1]) as bag:
        info = bag.get_type_and_topic_info()
        out = {
            "topics": {name: {"type": t.msg_type, "count": t.message_count}
                       for name, t in info.topics.items()},
            "messages": [{"topic": topic, "t_ns": t.to_nsec(), "msg": plain(msg)}
                         for topic, msg, t in bag.read_messages()],
        }
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
