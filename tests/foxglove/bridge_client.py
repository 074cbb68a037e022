#!/usr/bin/env python3
"""A Foxglove WebSocket client written on the standard library only (RFC 6455 handshake and
framing), used to test orchard-foxglove-bridge: it checks serverInfo and advertise, subscribes
to a few topics, checks that the bridge refuses a client advertise (publishing), starts the LCM
log player, and decodes every Message Data frame (opcode 0x01, uint32 subscription id, uint64
timestamp, JSON payload).

    bridge_client.py HOST PORT MIN_MESSAGES -- LOGPLAYER_COMMAND...
"""
import base64
import collections
import json
import os
import socket
import struct
import subprocess
import sys
import time


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


class Client:
    def __init__(self, host, port, protocol="foxglove.websocket.v1"):
        self.sock = socket.create_connection((host, port), timeout=10)
        key = base64.b64encode(os.urandom(16)).decode()
        req = (f"GET / HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
               f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
               f"Sec-WebSocket-Version: 13\r\n")
        if protocol:
            req += f"Sec-WebSocket-Protocol: {protocol}\r\n"
        self.sock.sendall((req + "\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise ConnectionError("closed during the handshake")
            head += chunk
        self.status_line = head.split(b"\r\n")[0].decode()
        self.headers = head.split(b"\r\n\r\n")[0].decode().lower()
        self.buf = head.split(b"\r\n\r\n", 1)[1]

    def _read(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                raise ConnectionError("closed")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self):
        """(opcode, payload) of the next complete message (fragments joined)."""
        data, first_op = b"", None
        while True:
            b0, b1 = self._read(2)
            op, fin = b0 & 0x0F, b0 & 0x80
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            if b1 & 0x80:
                fail("server frames must not be masked")
            payload = self._read(n)
            if op == 0x9:  # ping
                self.send(payload, 0xA)
                continue
            if op in (0x1, 0x2, 0x8):
                first_op = op
            data += payload
            if fin:
                return first_op, data

    def send(self, payload, op=0x1):
        if isinstance(payload, str):
            payload = payload.encode()
        mask = os.urandom(4)
        head = bytes([0x80 | op])
        n = len(payload)
        if n < 126:
            head += bytes([0x80 | n])
        elif n < 65536:
            head += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            head += bytes([0x80 | 127]) + struct.pack(">Q", n)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(head + mask + masked)

    def recv_json(self):
        op, data = self.recv()
        if op != 0x1:
            fail(f"expected a text frame, got opcode {op}")
        return json.loads(data)


def main():
    host, port, min_messages = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    player = sys.argv[sys.argv.index("--") + 1:]

    # Without the subprotocol the handshake is refused.
    try:
        bad = Client(host, port, protocol=None)
        if " 101 " in bad.status_line + " ":
            fail("bridge accepted a client without the foxglove.websocket.v1 subprotocol")
    except ConnectionError:
        pass

    c = Client(host, port)
    if "101" not in c.status_line or "sec-websocket-protocol: foxglove.websocket.v1" not in c.headers:
        fail(f"handshake: {c.status_line}")
    info = c.recv_json()
    if info.get("op") != "serverInfo" or info.get("capabilities"):
        fail(f"serverInfo: {info}")
    adv = c.recv_json()
    if adv.get("op") != "advertise":
        fail(f"expected advertise, got {adv.get('op')}")
    by_topic = {ch["topic"]: ch for ch in adv["channels"]}
    want = {"TRACKING": "orchard.tracking_t", "/tf": "foxglove.FrameTransform",
            "GRID_MAP": "foxglove.Grid", "CONTROLLER_STATUS": "orchard.controller_status_t",
            "PATH": "foxglove.SceneUpdate", "LIDAR_POINTS": "foxglove.PointCloud"}
    for topic, schema in want.items():
        if by_topic.get(topic, {}).get("schemaName") != schema:
            fail(f"{topic} advertised as {by_topic.get(topic)}")
        json.loads(by_topic[topic]["schema"])  # the JSON Schema parses
    print(f"advertised {len(by_topic)} topics")

    subs = {i + 1: topic for i, topic in enumerate(want)}
    c.send(json.dumps({"op": "subscribe", "subscriptions":
                       [{"id": i, "channelId": by_topic[t]["id"]} for i, t in subs.items()]}))
    # Publishing is refused: the bridge never forwards anything to the robot.
    c.send(json.dumps({"op": "advertise", "channels": [
        {"id": 1, "topic": "DRIVE_CMD", "encoding": "json", "schemaName": "x"}]}))
    c.send(b"\x01\x01\x00\x00\x00{}", 0x2)

    proc = subprocess.Popen(player)
    counts, statuses = collections.Counter(), []
    deadline = time.time() + 60
    c.sock.settimeout(5)
    try:
        while time.time() < deadline:
            try:
                op, data = c.recv()
            except socket.timeout:
                if proc.poll() is not None:
                    break
                continue
            if op == 0x1:
                statuses.append(json.loads(data))
                continue
            if op != 0x2 or data[0] != 0x01:
                fail(f"unexpected frame opcode {op}")
            sub, t_ns = struct.unpack_from("<IQ", data, 1)
            topic = subs.get(sub)
            if topic is None:
                fail(f"message for unknown subscription {sub}")
            msg = json.loads(data[13:])
            if t_ns <= 0:
                fail("zero timestamp")
            if topic == "TRACKING" and "lateral_error_m" not in msg:
                fail("TRACKING without lateral_error_m")
            if topic == "/tf" and msg["parent_frame_id"] != "map":
                fail(f"/tf parent {msg['parent_frame_id']}")
            if topic == "GRID_MAP":
                cells = base64.b64decode(msg["data"])
                if len(cells) % msg["column_count"]:
                    fail("grid cells are not whole rows")
            if topic == "LIDAR_POINTS" and len(base64.b64decode(msg["data"])) % msg["point_stride"]:
                fail("point cloud is not whole points")
            counts[topic] += 1
    finally:
        if proc.poll() is None:
            proc.terminate()
        proc.wait()
    refused = [s for s in statuses if s.get("op") == "status" and s.get("level") == 2]
    if len(refused) < 2:
        fail(f"the bridge did not refuse the client's advertise and binary publish: {statuses}")
    print("messages per topic:", dict(counts))
    for topic in ("TRACKING", "/tf", "GRID_MAP", "CONTROLLER_STATUS", "PATH", "LIDAR_POINTS"):
        if counts[topic] == 0:
            fail(f"no {topic} message received")
    if sum(counts.values()) < min_messages:
        fail(f"only {sum(counts.values())} messages")
    print(f"bridge client: ok ({sum(counts.values())} messages decoded, "
          f"{len(refused)} refusals)")


if __name__ == "__main__":
    main()
