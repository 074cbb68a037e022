#!/usr/bin/env python3
"""Reads an MCAP file written by `orchard-replay export-mcap` with the official `mcap` reader
and checks it against the LCM log it came from: every LCM channel is a topic with the same
number of messages and the same log times (lcm-logger's receive times, in ns), the schemas are
Foxglove's well-known ones where the export promises them, every JSON message parses, the
summary's statistics agree, and a time-window query through the index returns exactly the
messages in the window.

    mcap_readback.py LOG.lcmlog OUT.mcap
"""
import base64
import collections
import inspect
import json
import struct
import sys

from mcap.reader import make_reader

EXPECTED_SCHEMAS = {
    "LIDAR_POINTS": "foxglove.PointCloud",
    "GRID_MAP": "foxglove.Grid",
    "GNSS_FIX": "foxglove.LocationFix",
    "ROBOT_POSE": "foxglove.PoseInFrame",
    "SIM_TRUTH": "foxglove.PoseInFrame",
    "/tf": "foxglove.FrameTransform",
    "PATH": "foxglove.SceneUpdate",
    "TRACKING": "orchard.tracking_t",
    "TRACKING/markers": "foxglove.SceneUpdate",
    "CONTROLLER_STATUS": "orchard.controller_status_t",
}


def read_lcm_log(path):
    """lcm-logger events: (channel, timestamp_us), big-endian 28-byte headers."""
    events = []
    data = open(path, "rb").read()
    pos = 0
    while pos + 28 <= len(data):
        sync, _num, t_us, clen, dlen = struct.unpack_from(">IqqII", data, pos)
        if sync != 0xEDA1DA01:
            sys.exit(f"FAIL: bad LCM sync word at byte {pos}")
        channel = data[pos + 28:pos + 28 + clen].decode()
        events.append((channel, t_us))
        pos += 28 + clen + dlen
    return events


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def main(log_path, mcap_path):
    events = read_lcm_log(log_path)
    lcm_times = collections.defaultdict(list)
    for channel, t_us in events:
        lcm_times[channel].append(t_us * 1000)

    with open(mcap_path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        if summary is None:
            fail("no summary section")
        if not summary.chunk_indexes:
            fail("no chunk indexes (Foxglove could not seek)")
        mcap_times = collections.defaultdict(list)
        schema_of = {}
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            mcap_times[channel.topic].append(message.log_time)
            schema_of[channel.topic] = schema.name if schema else ""
            if channel.message_encoding == "json":
                doc = json.loads(message.data)
                if schema and schema.name == "foxglove.PointCloud":
                    raw = base64.b64decode(doc["data"])
                    if len(raw) % doc["point_stride"]:
                        fail("PointCloud data is not a whole number of points")
                if schema and schema.name == "foxglove.Grid":
                    raw = base64.b64decode(doc["data"])
                    if len(raw) != doc["row_stride"] * (len(raw) // max(1, doc["row_stride"])):
                        fail("Grid data is not whole rows")
        stats = summary.statistics

    for channel, times in sorted(lcm_times.items()):
        got = mcap_times.get(channel, [])
        if len(got) != len(times):
            fail(f"{channel}: {len(got)} MCAP messages, {len(times)} LCM events")
        if sorted(got) != sorted(times):
            fail(f"{channel}: MCAP log times differ from the LCM receive times")
        print(f"  {channel:<24} {len(got):>7} messages  schema {schema_of.get(channel) or '(none)'}")
    for topic, name in EXPECTED_SCHEMAS.items():
        source = topic.split("/")[0] if topic != "/tf" else "ROBOT_POSE"
        if source in lcm_times and schema_of.get(topic) != name:
            fail(f"{topic}: schema {schema_of.get(topic)!r}, expected {name}")
    total = sum(len(v) for v in mcap_times.values())
    if stats.message_count != total:
        fail(f"statistics say {stats.message_count} messages, the file holds {total}")
    for cid, n in stats.channel_message_counts.items():
        if len(mcap_times[summary.channels[cid].topic]) != n:
            fail(f"statistics count of channel {cid} is wrong")

    # Seeking: a window in the middle, read through the chunk and message indexes.
    all_times = sorted(t for v in mcap_times.values() for t in v)
    t0, t1 = all_times[len(all_times) // 3], all_times[2 * len(all_times) // 3]
    want = sum(1 for t in all_times if t0 <= t < t1)
    with open(mcap_path, "rb") as f:
        reader = make_reader(f)
        params = inspect.signature(reader.iter_messages).parameters
        window = ({"starting_at": t0, "ending_before": t1} if "starting_at" in params
                  else {"start_time": t0, "end_time": t1})  # names of mcap < 1.2
        got = sum(1 for _ in reader.iter_messages(**window))
    if got != want:
        fail(f"time window [{t0}, {t1}): {got} messages through the index, {want} expected")
    print(f"mcap readback: ok ({total} messages on {len(mcap_times)} topics, "
          f"{len(summary.chunk_indexes)} chunks, window query {got} messages)")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
