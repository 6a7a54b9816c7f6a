#!/usr/bin/python3
"""tf_check.py TOPIC... [--timeout-s S] [--fixed map]: what RViz needs, checked with tf2.

Subscribes to every TOPIC (any type whose first field is a std_msgs/Header), reads each message's
frame_id, and asks a tf2 buffer fed by /tf and /tf_static whether that frame reaches the fixed
frame. Ends when every topic was seen and every frame resolved, or at the timeout. Prints one JSON
object: per topic its frame and whether it resolves; exit 0 only when all do.
Debian's python3-tf2-ros (with rospy); run by /usr/bin/python3.
"""
import json
import struct
import sys
import time

import rospy
import tf2_ros


def frame_of(raw):
    """The frame_id of a serialized message that starts with std_msgs/Header."""
    # seq (uint32), stamp (2 x uint32), frame_id (uint32 length + bytes)
    if len(raw) < 16:
        return None
    (n,) = struct.unpack_from("<I", raw, 12)
    if len(raw) < 16 + n:
        return None
    return raw[16:16 + n].decode("utf-8", "replace")


def main(argv):
    topics, timeout_s, fixed = [], 60.0, "map"
    i = 0
    while i < len(argv):
        if argv[i] == "--timeout-s":
            timeout_s, i = float(argv[i + 1]), i + 2
        elif argv[i] == "--fixed":
            fixed, i = argv[i + 1], i + 2
        else:
            topics.append(argv[i])
            i += 1
    rospy.init_node("toponav_tf_check", anonymous=True, disable_signals=True)
    buffer = tf2_ros.Buffer(cache_time=rospy.Duration(600))
    tf2_ros.TransformListener(buffer)
    frames = {}

    def on_message(msg, topic):
        f = frame_of(msg._buff)
        if f:
            frames[topic] = f

    subs = [rospy.Subscriber(t, rospy.AnyMsg, on_message, callback_args=t) for t in topics]
    resolved = {}
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for t, f in list(frames.items()):
            if not resolved.get(t):
                resolved[t] = f == fixed or buffer.can_transform(fixed, f, rospy.Time(0))
        if len(resolved) == len(topics) and all(resolved.values()):
            break
        time.sleep(0.2)
    del subs
    report = {t: {"frame": frames.get(t), "resolves_to_" + fixed: bool(resolved.get(t))}
              for t in topics}
    print(json.dumps(report, sort_keys=True))
    return 0 if all(resolved.get(t) for t in topics) else 1


if __name__ == "__main__":
    sys.exit(main(rospy.myargv(sys.argv)[1:]))
