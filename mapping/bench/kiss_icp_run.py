#!/usr/bin/env python3
"""Runs KISS-ICP (pip kiss-icp) over a KITTI-style folder and prints one JSON line.

Reads velodyne/NNNNNN.bin (float32 x, y, z, intensity, sensor frame) and, when present,
orchard-vineyard's point_info/NNNNNN.bin (float32 time after sweep start, then 8 bytes) for
deskew, and poses.txt (T_map_sensor at sweep start, 3x4) as truth. Reports the process CPU
seconds (all threads), per-frame wall and CPU time of register_frame, and the trajectory error
after a rigid Umeyama alignment (no scale) of the sensor positions, the same measure as
orchard-mapper's summary.json `trajectory_error.rmse_aligned_m`. Used by side_by_side.sh.
"""
import argparse
import glob
import json
import os
import resource
import sys
import time

import numpy as np
from kiss_icp.config import load_config
from kiss_icp.kiss_icp import KissICP


def umeyama_rmse(est, truth):
    """RMSE of est after the rigid transform (R, t) that best maps est onto truth."""
    mu_e, mu_t = est.mean(axis=0), truth.mean(axis=0)
    cov = (truth - mu_t).T @ (est - mu_e) / len(est)
    U, _, Vt = np.linalg.svd(cov)
    D = np.eye(3)
    if np.linalg.det(U @ Vt) < 0:
        D[2, 2] = -1
    R = U @ D @ Vt
    t = mu_t - R @ mu_e
    err = np.linalg.norm((R @ est.T).T + t - truth, axis=1)
    return float(np.sqrt(np.mean(err**2))), err


def read_truth(folder, n):
    path = os.path.join(folder, "poses.txt")
    if not os.path.exists(path):
        return None
    rows = np.loadtxt(path).reshape(-1, 12)[:n]
    return rows[:, [3, 7, 11]]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("folder", help="KITTI-style folder (velodyne/*.bin or *.bin)")
    ap.add_argument("--max-range", type=float, default=100.0, help="KISS-ICP data.max_range [m]")
    ap.add_argument("--min-range", type=float, default=0.5, help="KISS-ICP data.min_range [m]")
    ap.add_argument("--max-frames", type=int, default=0, help="stop after N frames (0: all)")
    ap.add_argument("--threads", type=int, default=0, help="KISS-ICP max_num_threads (0: all)")
    ap.add_argument("--kitti-correct", action="store_true",
                    help="apply KISS-ICP's KITTI scan correction (real KITTI only)")
    a = ap.parse_args()

    vel = os.path.join(a.folder, "velodyne")
    bins = sorted(glob.glob(os.path.join(vel if os.path.isdir(vel) else a.folder, "*.bin")))
    if a.max_frames > 0:
        bins = bins[: a.max_frames]
    if not bins:
        sys.exit(f"{a.folder}: no .bin frames")
    info_dir = os.path.join(a.folder, "point_info")

    cfg = load_config(None)
    cfg.data.max_range = a.max_range
    cfg.data.min_range = a.min_range
    cfg.mapping.voxel_size = a.max_range / 100.0
    cfg.registration.max_num_threads = a.threads
    odom = KissICP(cfg)
    if a.kitti_correct:
        from kiss_icp.pybind import kiss_icp_pybind

    cpu0 = time.process_time()
    wall_ms, cpu_ms, positions = [], [], []
    for f in bins:
        xyzi = np.fromfile(f, dtype=np.float32).reshape(-1, 4)
        points = xyzi[:, :3].astype(np.float64)
        if a.kitti_correct:
            points = np.asarray(kiss_icp_pybind._correct_kitti_scan(
                kiss_icp_pybind._Vector3dVector(points)))
        stamps = np.array([])
        info = os.path.join(info_dir, os.path.basename(f))
        if os.path.exists(info):
            raw = np.fromfile(info, dtype=np.uint8).reshape(-1, 12)
            stamps = raw[:, :4].copy().view(np.float32).ravel().astype(np.float64)
        ok = np.isfinite(points).all(axis=1)
        points = points[ok]
        if stamps.size:
            stamps = stamps[ok]
        c0, w0 = time.process_time(), time.perf_counter()
        odom.register_frame(points, stamps)
        cpu_ms.append(1e3 * (time.process_time() - c0))
        wall_ms.append(1e3 * (time.perf_counter() - w0))
        positions.append(odom.last_pose[:3, 3].copy())
    cpu_s = time.process_time() - cpu0

    out = {
        "frames": len(bins),
        "cpu_s": cpu_s,
        "cpu_ms_per_frame": cpu_s * 1e3 / len(bins),
        "frame_wall_ms_p50": float(np.percentile(wall_ms, 50)),
        "frame_wall_ms_p99": float(np.percentile(wall_ms, 99)),
        "frame_cpu_ms_p50": float(np.percentile(cpu_ms, 50)),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }
    truth = read_truth(a.folder, len(bins))
    if truth is not None and len(truth) == len(positions) and len(positions) >= 3:
        est = np.array(positions)
        out["ate_m"], _ = umeyama_rmse(est, truth)
        # KISS-ICP deskews to the sweep's end pose: score that convention too, keep the better.
        if len(truth) > 3:
            end_rmse, _ = umeyama_rmse(est[:-1], truth[1:])
            out["ate_end_convention_m"] = end_rmse
    print(json.dumps(out))


if __name__ == "__main__":
    main()
