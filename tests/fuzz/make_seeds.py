#!/usr/bin/env python3
"""Seed corpora for the fuzz targets in tests/fuzz.

  make_seeds.py --ours DIR            writes the small seeds we author (committed under corpus/)
  make_seeds.py --shared DATA --out DIR
                                      writes seeds made from ../shared/data (never committed:
                                      the recordings stay outside the project) and LCM message
                                      seeds encoded with lcm-gen's Python types

Inputs of two parts (map YAML + PGM, Moving AI map + scenarios, Ouster metadata + pcap) use the
targets' split2 format: a little-endian uint16 length of the first part, then both parts.
"""
import argparse
import importlib
import os
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def split2(first: bytes, second: bytes) -> bytes:
    first = first[:0xFFFF]
    return struct.pack("<H", len(first)) + first + second


def put(out, target, name, data):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def nmea(body: str) -> str:
    ck = 0
    for c in body:
        ck ^= ord(c)
    return "$%s*%02X\r\n" % (body, ck)


def lcm_event(num: int, t_us: int, channel: str, data: bytes) -> bytes:
    ch = channel.encode()
    return struct.pack(">IqqII", 0xEDA1DA01, num, t_us, len(ch), len(data)) + ch + data


def ours(out):
    # NMEA: one epoch of each sentence the controller uses, and a damaged one.
    epoch = [nmea("GNGGA,101530.00,3704.45200,N,11755.06620,E,4,20,0.6,12.3,M,0.0,M,1.0,0000"),
             nmea("GNRMC,101530.00,A,3704.45200,N,11755.06620,E,0.500,90.0,151226,,,R,V"),
             nmea("GNGST,101530.00,0.9,0.012,0.010,45.0,0.011,0.012,0.020"),
             nmea("GNHDT,90.25,T"),
             nmea("GNVTG,90.0,T,,M,0.500,N,0.926,K,R")]
    put(out, "nmea", "epoch.nmea", "".join(epoch))
    put(out, "nmea", "bad_checksum.nmea", epoch[0][:-4] + "00\r\n" + "$GNGGA,,,,\r\n")
    # AgileX V2 frames: id (LE uint32), DLC, payload.
    frames = b""
    for can_id, payload in [(0x221, bytes([0, 0x64, 0, 0, 0, 0, 0, 0])),
                            (0x211, bytes([0, 1, 0, 0, 0, 0, 0, 0])),
                            (0x311, bytes(8)), (0x251, bytes(8)), (0x111, bytes([0, 0x64] + [0] * 6)),
                            (0x421, bytes([1] + [0] * 7)), (0x441, bytes([0] * 8))]:
        frames += struct.pack("<IB", can_id, len(payload)) + payload
    put(out, "agilex", "frames.bin", frames)
    put(out, "agilex", "bad_dlc.bin", struct.pack("<IB", 0x221, 15) + bytes(8))
    # map_server: YAML + a 4x3 P5 and P2 image.
    yaml = (b"image: map.pgm\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
            b"occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
    put(out, "map_server", "p5.bin", split2(yaml, b"P5\n4 3\n255\n" + bytes([0, 254, 205, 100] * 3)))
    put(out, "map_server", "p2.bin", split2(yaml, b"P2\n# c\n4 3\n255\n0 254 205 100\n0 0 0 0\n1 2 3 4\n"))
    put(out, "map_server", "huge_header.bin", split2(yaml, b"P5\n30000 30000\n255\n" + bytes(64)))
    # Field YAML as orchard-vineyard writes it.
    put(out, "field_yaml", "vineyard.yaml",
        "datum: {latitude_deg: 37.0742, longitude_deg: 117.91777, height_m: 0}\nframe: enu\n"
        "row_spacing_m: 3\nheadland_m: 8\ncanopy_width_m: 0.8\n"
        "boundary: [{x: 0, y: 0}, {x: 9, y: 0}, {x: 9, y: 30}, {x: 0, y: 30}]\nrows:\n"
        "  - {name: r0, id: 0, points: [{x: 3, y: 8}, {x: 3, y: 22}]}\n"
        "  - {name: r1, id: 1, points: [{x: 6, y: 8}, {x: 6, y: 22}]}\n")
    put(out, "field_yaml", "latlon.yaml",
        "frame: latlon\ndatum: {latitude_deg: 37.0742, longitude_deg: 117.91777}\nrows:\n"
        "  - points: [{lat: 37.0742, lon: 117.91777}, {lat: 37.0743, lon: 117.91777}]\n"
        "  - points: [{lat: 37.0742, lon: 117.91787}, {lat: 37.0743, lon: 117.91787}]\n")
    # Moving AI: a 6x4 map and scenarios.
    m = b"type octile\nheight 4\nwidth 6\nmap\n......\n.@@@..\n...@..\n......\n"
    put(out, "movingai", "small.bin", split2(m, b"version 1\n0\tm.map\t6\t4\t0\t0\t5\t3\t6.24264069\n"
                                            b"0\tm.map\t6\t4\t0\t3\t5\t0\t5.82842712\n"))
    # KITTI: selector byte, then a .bin of 3 points / poses / times / sequence.yaml.
    pts = b"".join(struct.pack("<4f", *p) for p in [(1, 2, 3, 0.5), (4, 5, 6, 0.1), (-1, 0, 0.2, 1)])
    put(out, "kitti", "bin.bin", b"\x00" + pts)
    put(out, "kitti", "poses.bin", b"\x01" + b"1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.5 0 1 0 0 0 0 1 0\n")
    put(out, "kitti", "times.bin", b"\x02" + b"0.0\n0.1\n0.2\n")
    put(out, "kitti", "sequence.bin", b"\x03" + b"metadata: meta.json\nrows: 64\ncols: 1024\n"
        b"T_base_sensor: [1, 0, 0, 0.2, 0, 1, 0, 0, 0, 0, 1, 1.1]\n")
    # PCD: ASCII and binary.
    header = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
              "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n")
    put(out, "pcd", "ascii.pcd", header + "DATA ascii\n1 2 3 0.5\n4 5 6 0.1\n-1 0 0.2 1\n")
    put(out, "pcd", "binary.pcd", header.encode() + b"DATA binary\n" + pts)
    # binary_compressed: sizes, then LZF literal runs (control byte n-1 < 32, then n bytes) of
    # the fields one after the other (all x, all y, ...), as PCL stores them.
    soa = b"".join(struct.pack("<f", p[k]) for k in range(4)
                   for p in [(1, 2, 3, 0.5), (4, 5, 6, 0.1), (-1, 0, 0.2, 1)])
    lzf = b"".join(bytes([len(soa[i:i + 32]) - 1]) + soa[i:i + 32] for i in range(0, len(soa), 32))
    put(out, "pcd", "compressed.pcd", header.encode() + b"DATA binary_compressed\n" +
        struct.pack("<II", len(lzf), len(soa)) + lzf)
    # Headers PCL's readHeader mishandles (kept as regression inputs; read_pcd refuses them).
    put(out, "pcd", "size_longer_than_fields.pcd",
        header.replace("SIZE 4 4 4 4", "SIZE 4 4 4 4 4 4 4 4 4 4 4 4") + "DATA ascii\n1 2 3 4\n")
    put(out, "pcd", "width_height_overflow.pcd",
        header.replace("WIDTH 3", "WIDTH 65536").replace("HEIGHT 1", "HEIGHT 65536")
        .replace("POINTS 3", "POINTS 0") + "DATA binary\n")
    # LCM log: three events, then a cut one.
    log = lcm_event(0, 1000, "GNSS_FIX", bytes(40)) + lcm_event(1, 2000, "PATH", bytes(12))
    log += lcm_event(2, 3000, "SIM_TRUTH", bytes(30))
    put(out, "lcm_log", "three.lcm", log)
    put(out, "lcm_log", "truncated.lcm", log + lcm_event(3, 4000, "X", bytes(50))[:40])
    # Config: a little of everything the reader handles.
    put(out, "config", "mixed.yaml",
        "loop:\n  rate_hz: 50\nsafety:\n  gnss_timeout_s: .nan\na: 3\nb: true\nc: text\n"
        "origin: [1, 2, .inf]\nresolution: 0.05\nrows:\n  - {name: r0, points: [{x: 1}, {x: .nan}]}\n"
        "datum: {latitude_deg: 37.07}\ntypo: 1\n")


def lcm_types(gen_dir):
    files = [os.path.join(ROOT, "lcm_types", f) for f in sorted(os.listdir(os.path.join(ROOT, "lcm_types")))
             if f.endswith(".lcm")]
    subprocess.run(["lcm-gen", "--python", "--ppath", gen_dir] + files, check=True)
    sys.path.insert(0, gen_dir)
    return importlib.import_module("orchard")


def messages(out):
    """LCM message seeds (selector byte = the fuzz target's message index)."""
    with tempfile.TemporaryDirectory() as gen:
        try:
            o = lcm_types(gen)
        except (OSError, subprocess.CalledProcessError) as e:
            print("no lcm-gen --python (%s): no LCM message seeds" % e)
            return
        p = o.path_t()
        p.frame = "map"
        p.num_samples = 3
        p.x_m, p.y_m, p.yaw_rad = [0.0, 0.05, 0.1], [0.0] * 3, [0.0] * 3
        p.curvature_radpm, p.speed_mps, p.s_m, p.segment_kind = [0.0] * 3, [1.0] * 3, [0.0, 0.05, 0.1], [0] * 3
        put(out, "lcm_messages", "path.bin", b"\x00" + p.encode())
        g = o.grid_map_t()
        for k, v in dict(width=3, height=2, resolution_m=0.1, num_cells=6, cells=[0, 100, -1, 0, 0, 100]).items():
            if hasattr(g, k):
                setattr(g, k, v)
        try:
            put(out, "lcm_messages", "grid.bin", b"\x01" + g.encode())
        except Exception as e:  # field names differ: the seed is skipped, not wrong
            print("grid_map_t seed skipped:", e)
        for i, name in enumerate(["point_cloud_t", "gnss_fix_t", "chassis_state_t", "control_request_t",
                                  "controller_status_t", "drive_cmd_t", "mapper_status_t", "plan_request_t",
                                  "planner_status_t", "robot_pose_t", "tracking_t"], start=2):
            try:
                put(out, "lcm_messages", name + ".bin", bytes([i]) + getattr(o, name)().encode())
            except Exception as e:
                print(name, "seed skipped:", e)


def derived(shared, out):
    nmea_dir = os.path.join(shared, "nmea")
    if os.path.isdir(nmea_dir):
        for f in sorted(os.listdir(nmea_dir)):
            if f.endswith(".log"):
                with open(os.path.join(nmea_dir, f), "rb") as fh:
                    put(out, "nmea", f, fh.read(16384))
    mai = os.path.join(shared, "movingai")
    for name in ["maze-100-1.map", "room-100-10.map"]:
        mp = os.path.join(mai, name)
        if os.path.exists(mp) and os.path.exists(mp + ".scen"):
            with open(mp, "rb") as a, open(mp + ".scen", "rb") as b:
                put(out, "movingai", name + ".bin", split2(a.read(), b.read(4096)))
    kitti = os.path.join(shared, "lidar", "kitti00")
    if os.path.exists(os.path.join(kitti, "000000.bin")):
        with open(os.path.join(kitti, "000000.bin"), "rb") as f:
            put(out, "kitti", "000000_head.bin", b"\x00" + f.read(16 * 512))
        with open(os.path.join(kitti, "poses_kitti_gt.txt"), "rb") as f:
            put(out, "kitti", "poses_gt.bin", b"\x01" + f.read())
    ouster = os.path.join(shared, "lidar", "ouster")
    for meta, cap in [("OS-1-64_sensor_config_reduced.json", "OS-1-64_1024x10_fw20.pcap"),
                      ("OS-1-32-G_v2.1.1_1024x10.json", "OS-1-32-G_v2.1.1_1024x10.pcap")]:
        mp, cp = os.path.join(ouster, meta), os.path.join(ouster, cap)
        if os.path.exists(mp) and os.path.exists(cp):
            with open(mp, "rb") as a, open(cp, "rb") as b:
                m = a.read()
                if len(m) <= 0xFFFF:
                    put(out, "ouster", cap + ".bin", split2(m, b.read(3 * 16384)))
    messages(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ours", help="write the committed seeds here (tests/fuzz/corpus)")
    ap.add_argument("--shared", help="../shared/data")
    ap.add_argument("--out", help="where seeds derived from --shared go")
    a = ap.parse_args()
    if a.ours:
        ours(a.ours)
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        derived(a.shared or "", a.out)
    if not a.ours and not a.out:
        ap.error("give --ours DIR and/or --shared DATA --out DIR")


if __name__ == "__main__":
    main()
