# orchard-mapper configuration: its own tuning. Every key is optional (the defaults are shown);
# an unknown key is an error naming this file and its line. The LiDAR mount (T_base_lidar) and
# the RTK antenna lever arm are the robot's (--robot robot.yaml), the map datum the site's
# (--site site.yaml; replaying a log, the log's GNSS_FIX fixes it). --set key=value overrides.

sensor:
  model: os1-64          # os1-64 | kitti-hdl64e | uniform; an Ouster --meta file overrides it
  columns: 1024          # range image columns
  beams: 64              # uniform: beams
  fov_up_deg: 16.6       # uniform: top beam [deg]
  fov_down_deg: -16.6    # uniform: bottom beam [deg]
  min_range_m: 0.5
  max_range_m: 120.0

slam:
  deskew: true
  enable_loop_closure: true
  loop:
    mode: improved       # improved (descriptor cosine + SVD-ICP) | plain (LeGO-LOAM)
    search_radius_m: 7.0
    min_time_gap_s: 30.0
    min_similarity: 0.6
    max_fitness_m2: 0.3
    min_inlier_ratio: 0.3
  mapping:
    enable_scan_to_map: true
    local_map_keyframes: 20
    keyframe_distance_m: 1.0
    keyframe_angle_rad: 0.1745
    keyframe_voxel_m: 0.1
    local_map_voxel_m: 0.3
  gnss_max_time_offset_s: 0.15
  gnss_min_quality: 4    # worst GGA quality used: 4 RTK fixed only; 5 adds RTK float
  gnss_seed:             # each sweep's registration guess from the RTK poses around it
    enabled: true        # false (or use_gnss: false, or no fix near): constant velocity
    max_time_offset_s: 0.15  # fixes within this of the sweep are interpolated (else nearest)
    min_quality: 4       # worst GGA quality (as above), with a valid dual-antenna heading
  ground_tilt:           # with RTK: each keyframe levelled onto the ground at the keyframes
    enabled: true        # around it (nothing else observes roll; no IMU); off with use_gnss: false
    max_range_m: 15.0    # neighbours' ground points used out to this range [m]
    sigma_rad: 0.0035    # attitude factor 1-sigma per tilt axis (0.2 deg)
  backend:               # keyframes, loop search, graph, local map: off the sweep thread
    threaded: true       # false: inline at the keyframe (same output offline)
    apply_after_frames: 2          # a keyframe's result is applied this many frames later
    max_outstanding_keyframes: 4   # more unapplied: the keyframe waits a frame (counted)
    thread_nice: 5                 # back-end thread below the sweep thread (Linux nice)
    # A loop that moves the keyframe less than both of these adds its edges without optimising
    # the graph now (the next larger loop, the max_deferred_loops-th, or the finish does);
    # 0 and 0: optimise on every loop.
    optimise_min_correction_m: 0.05
    optimise_min_correction_rad: 0.01
    max_deferred_loops: 25

use_gnss: true           # RTK position factors from GNSS_FIX (georeferences the map)

memory:                  # budgets [MB], 0 = unbounded; over one, its clouds are re-voxelised
                         # at twice the voxel side (said in the log and summary.json)
  # Sized for the paper plot (132 x 144 m, 3,155 m coverage drive, ~3,200 keyframes): measured
  # on the small world, 0.335 MB of grid scans and, under the point cap, a store that grows
  # with the area (35k cap voxels, 8.5 MB for 30 x 40 m) -> ~110 MB and ~1.07 GB on the plot.
  keyframe_store_mb: 192 # keyframe clouds (loops, final map); the plot fits without coarsening
  grid_scans_mb: 512     # full keyframe scans for the grid; the whole plot holds 467 MB
  grid_scans_voxel_m: 0.03  # their voxel side [m]; 0.05 loses sparse foliage (IoU 0.78 vs 0.81)
  max_points_per_voxel: 20  # a keyframe leaving the local-map window keeps only points whose
  point_cap_voxel_m: 0.3    # ... map voxel holds fewer than this (0: no cap) [m]

grid:
  resolution_m: 0.1
  obstacle_min_height_m: 0.3   # obstacle band above the local ground [m]: above grass (0.24 m)
  obstacle_max_height_m: 1.8
  ground_cell_m: 1.0
  ground_search_radius_m: 2.0
  ground_max_slope: 0.2
  ground_step_slope: 0.2       # the ground grows from the robot: rise allowed per metre where seen
  ground_unseen_slope: 0.05    # ... and per metre where hidden (a crown over the rows is no ground)
  sensor_height_m: 1.0         # fallback ground below the sensor [m]
  max_ray_range_m: 30.0
  min_ray_range_m: 0.3
  ray_bins: 1440
  occupied_threshold: 0.65
  free_threshold: 0.35
  margin_m: 2.0
  occupied_evidence_weight: 6.0  # one hit outweighs this many free passes
  fill_enclosed_m: 0.8         # unknown insides enclosed within this on both sides are obstacles
  occlusion_fill_m: 0.4        # unknown cells this far behind a wide occluder are obstacles [m]
  occlusion_min_width_m: 0.3   # ... wider than this (a canopy, a bin; not a post or trunk) [m]

output:
  map_voxel_m: 0.1       # global map PCD voxel filter [m]

input:
  ouster:
    lidar_port: 7502     # 0: any UDP port
    min_column_fraction: 0.5   # frames with fewer columns are skipped (reported)
  kitti:
    frame_period_s: 0.1  # when there is no times.txt

online:
  lcm_url: "udpm://239.255.76.67:7667?ttl=0"
  grid_period_s: 5.0
  status_period_s: 1.0
  max_queue: 4
