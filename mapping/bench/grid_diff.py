#!/usr/bin/env python3
"""Where a mapped 2D grid differs from the vineyard's true grid, and why.

    grid_diff.py ESTIMATE.yaml WORLD_DIR [--every N] [--json OUT]

ESTIMATE.yaml: the mapper's grid (map_server). WORLD_DIR: an orchard-vineyard output folder
(grid/truth_grid.yaml and kitti/ with velodyne, point_info and poses.txt).

Scores on the truth lattice as mapping/grid compare_obstacles() does (each estimate obstacle
cell marks the truth cell under its centre). Each true obstacle cell is labelled with the
materials of the simulator's returns that fall into it (every N-th sweep, true poses, the
material byte of kitti/point_info), so the recall is reported per class: posts, trunks, wires,
foliage, others, and cells no return ever reached. Missed cells are split by what the estimate
says there (free / unknown / outside) and by their distance to the nearest estimate obstacle;
extra cells by their distance to the nearest true obstacle (1 cell = a dilation mismatch), and
the extra cells beyond 2 cells by the materials of the returns inside them (grass, ground, an
obstacle's material, or no return at all: a cell filled by the builder).
Pure Python (no numpy): a figure for studying the grid builder, not a test.
"""
import argparse
import json
import math
import os
import struct
import sys

MATERIALS = ["ground", "grass", "post", "wire", "trunk", "foliage", "bin", "tractor", "building",
             "tree_trunk", "tree_crown"]


def read_map_server(yaml_path):
    meta = {}
    with open(yaml_path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if ":" not in line:
                continue
            k, v = line.split(":", 1)
            meta[k.strip()] = v.strip()
    image = meta["image"]
    if not os.path.isabs(image):
        image = os.path.join(os.path.dirname(yaml_path), image)
    res = float(meta["resolution"])
    origin = [float(x) for x in meta["origin"].strip("[]").split(",")]
    negate = int(meta.get("negate", "0"))
    occ_t = float(meta["occupied_thresh"])
    free_t = float(meta["free_thresh"])
    with open(image, "rb") as f:
        data = f.read()
    # P5 header: magic, width, height, maxval, each separated by whitespace (comments allowed).
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while data[pos:pos + 1] != b"\n":
                pos += 1
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos].decode())
    pos += 1
    if fields[0] != "P5":
        sys.exit(f"{image}: only binary PGM (P5) is read here, got {fields[0]}")
    w, h, maxval = int(fields[1]), int(fields[2]), int(fields[3])
    pix = data[pos:pos + w * h]
    # state[y][x] with y = 0 the bottom row (the PGM's first row is the top).
    state = [[0] * w for _ in range(h)]
    for row in range(h):
        y = h - 1 - row
        for x in range(w):
            v = pix[row * w + x] / maxval
            p = v if negate else 1.0 - v
            state[y][x] = 1 if p > occ_t else (0 if p < free_t else -1)
    return {"w": w, "h": h, "res": res, "ox": origin[0], "oy": origin[1], "s": state}


def read_poses(path):
    poses = []
    with open(path) as f:
        for line in f:
            v = [float(x) for x in line.split()]
            if len(v) == 12:
                poses.append(v)
    return poses


def label_cells(world, truth, every):
    """cell (x, y) -> set of material ids of returns landing in it (true poses), for obstacle
    materials and, apart, for ground and grass (what the clutter is made of)."""
    kitti = os.path.join(world, "kitti")
    poses = read_poses(os.path.join(kitti, "poses.txt"))
    labels, low = {}, {}
    res, ox, oy = truth["res"], truth["ox"], truth["oy"]
    for i in range(0, len(poses), every):
        name = f"{i:06d}.bin"
        try:
            with open(os.path.join(kitti, "velodyne", name), "rb") as f:
                xyz = f.read()
            with open(os.path.join(kitti, "point_info", name), "rb") as f:
                info = f.read()
        except FileNotFoundError:
            continue
        p = poses[i]
        n = len(xyz) // 16
        for k, (x, y, z, _) in enumerate(struct.iter_unpack("<4f", xyz)):
            if k >= n:
                break
            mat = info[12 * k + 8]
            mx = p[0] * x + p[1] * y + p[2] * z + p[3]
            my = p[4] * x + p[5] * y + p[6] * z + p[7]
            cx, cy = int(math.floor((mx - ox) / res)), int(math.floor((my - oy) / res))
            if 0 <= cx < truth["w"] and 0 <= cy < truth["h"]:
                # ground and grass are never obstacles
                (low if mat <= 1 else labels).setdefault((cx, cy), set()).add(mat)
    return labels, low


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("estimate")
    ap.add_argument("world")
    ap.add_argument("--every", type=int, default=20, help="label from every N-th sweep")
    ap.add_argument("--json", help="write the figures here too")
    a = ap.parse_args()
    est = read_map_server(a.estimate)
    truth = read_map_server(os.path.join(a.world, "grid", "truth_grid.yaml"))
    tw, th, tr = truth["w"], truth["h"], truth["res"]
    # Estimate obstacles on the truth lattice; estimate state per truth cell (centre lookup).
    est_occ = [[False] * tw for _ in range(th)]
    est_state = [[None] * tw for _ in range(th)]
    for y in range(th):
        wy = truth["oy"] + (y + 0.5) * tr
        ey = int(math.floor((wy - est["oy"]) / est["res"]))
        for x in range(tw):
            wx = truth["ox"] + (x + 0.5) * tr
            ex = int(math.floor((wx - est["ox"]) / est["res"]))
            if 0 <= ex < est["w"] and 0 <= ey < est["h"]:
                est_state[y][x] = est["s"][ey][ex]
    for ey in range(est["h"]):
        wy = est["oy"] + (ey + 0.5) * est["res"]
        y = int(math.floor((wy - truth["oy"]) / tr))
        for ex in range(est["w"]):
            if est["s"][ey][ex] != 1:
                continue
            wx = est["ox"] + (ex + 0.5) * est["res"]
            x = int(math.floor((wx - truth["ox"]) / tr))
            if 0 <= x < tw and 0 <= y < th and truth["s"][y][x] != -1:
                est_occ[y][x] = True

    def near(grid_pred, x, y, r):
        for dy in range(-r, r + 1):
            for dx in range(-r, r + 1):
                xx, yy = x + dx, y + dy
                if 0 <= xx < tw and 0 <= yy < th and grid_pred(xx, yy):
                    return True
        return False

    labels, low = label_cells(a.world, truth, a.every)

    def extra_kind(cell):
        """What returned from an extra cell: obstacle materials, else grass, ground, nothing."""
        if cell in labels:
            return "+".join(sorted(MATERIALS[m] for m in labels[cell]))
        if cell in low:
            return "+".join(sorted(MATERIALS[m] for m in low[cell]))
        return "no return"

    def klass(cell):
        m = labels.get(cell)
        if not m:
            return "unseen"
        for name in ("post", "trunk", "wire", "foliage"):
            if MATERIALS.index(name) in m:
                return name
        return "other"

    tp = fp = fn = 0
    per_class = {}
    miss_state = {"free": 0, "unknown": 0, "outside": 0}
    miss_dist = {"1": 0, "2": 0, ">2": 0}
    extra_dist = {"1": 0, "2": 0, ">2": 0}
    extra_far_kind = {}
    truth_occ = lambda x, y: truth["s"][y][x] == 1
    estim_occ = lambda x, y: est_occ[y][x]
    for y in range(th):
        for x in range(tw):
            t = truth["s"][y][x] == 1
            e = est_occ[y][x]
            if t:
                c = per_class.setdefault(klass((x, y)), [0, 0])
                c[1] += 1
                if e:
                    c[0] += 1
            if t and e:
                tp += 1
            elif t:
                fn += 1
                s = est_state[y][x]
                miss_state["outside" if s is None else ("free" if s == 0 else "unknown")] += 1
                miss_dist["1" if near(estim_occ, x, y, 1) else "2" if near(estim_occ, x, y, 2) else ">2"] += 1
            elif e:
                fp += 1
                d = "1" if near(truth_occ, x, y, 1) else "2" if near(truth_occ, x, y, 2) else ">2"
                extra_dist[d] += 1
                if d == ">2":
                    k = extra_kind((x, y))
                    extra_far_kind[k] = extra_far_kind.get(k, 0) + 1
    out = {
        "iou": tp / max(1, tp + fp + fn), "precision": tp / max(1, tp + fp),
        "recall": tp / max(1, tp + fn), "tp": tp, "fp": fp, "fn": fn,
        "recall_by_class": {k: {"recall": v[0] / max(1, v[1]), "cells": v[1]} for k, v in sorted(per_class.items())},
        "missed_by_estimate_state": miss_state, "missed_by_distance_to_estimate_cells": miss_dist,
        "extra_by_distance_to_truth_cells": extra_dist,
        "extra_beyond_2_cells_by_returns_in_them": dict(sorted(extra_far_kind.items(), key=lambda kv: -kv[1])),
    }
    print(json.dumps(out, indent=1))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
