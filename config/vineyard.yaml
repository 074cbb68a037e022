# orchard-vineyard: the simulated vineyard, its Ouster OS1-64 and RTK drive.
# Defaults are the paper's plot (Huantai County, Zibo): 132 m x 144 m, single rows 3 m apart.
# Frame: ENU at the datum (site.yaml), the plot's south-west corner at (0, 0); rows run north.
# The LiDAR mount and the antennas are the robot's (robot.yaml). --set key=value overrides.
world:
  seed: 20260706
  field:
    width_m: 132.0            # east extent (rows = width / row_spacing)
    length_m: 144.0           # north extent, headlands included
    row_spacing_m: 3.0
    headland_m: 8.0           # free strip at both ends
    post_spacing_m: 5.5
    post_radius_m: 0.05
    post_height_m: 2.1
    wire_heights_m: [0.7, 1.1, 1.5, 1.9]
    wire_radius_m: 0.006      # wire plus beam footprint
    trunk_spacing_m: 1.0
    trunk_radius_m: 0.04
    trunk_height_m: 0.7
    canopy_bottom_m: 0.6
    canopy_top_m: 2.0
    canopy_width_m: 0.6
    foliage_clusters_per_m: 7.0
    gap_probability: 0.12     # share of 1 m canopy stretches left empty
    grass_tufts_per_100m2: 12.0
    bins: 6
    tractor: true
    building: true            # a shed west of the plot
    tree_line: true           # trees along the east boundary
    boundary_margin_m: 25.0
  ground:
    slope_east: 0.004
    slope_north: -0.002
    roughness_m: 0.04
    roughness_wavelength_m: 7.0
    cell_m: 0.25

lidar:
  # Ouster metadata JSON (absolute, or relative to this file). Empty: the build's default,
  # ORCHARD_DEFAULT_OUSTER_METADATA (the real OS1-64 file in ../shared/data/lidar/ouster/);
  # where that is absent, or with "nominal", a generic OS1-64 beam geometry (with a warning).
  metadata: ""
  range_noise_sigma_m: 0.015
  max_range_m: 120.0          # for an 80 % reflective target; darker ones reach less
  min_range_m: 0.5
  dropout_probability: 0.005
  intensity_noise: 0.05
  seed: 7
  threads: 2
  record_rate_hz: 0.0         # sweeps recorded per second; 0: every sweep (the OS1's 10 Hz).
                              # Lower: one sweep every 1/rate s (the mission's paper plot:
                              # 0.5, 3 m apart; orchard-mapper seeds registration from RTK)
  scene: {low_cell_m: 1.0, tall_cell_m: 4.0}

drive:
  route: inspection_loop      # inspection_loop (Fig. 16) or coverage
  first_lane: 2               # lane k lies between rows k and k+1
  lanes_apart: 2              # the loop returns two lanes over, around two rows
  coverage_lane_step: 1       # coverage: every n-th lane (and the last); 2 halves the drive
                              # but leaves the lanes between partly unseen (the planner skips them)
  loop_overlap_m: 10.0
  approach_m: 2.0
  speed_mps: 1.0
  accel_mps2: 0.5
  rate_hz: 100.0
  max_duration_s: 0.0         # 0: the whole route
  vehicle: plant              # plant: the simulator's tracked plant under pure pursuit;
                              # kinematic: exactly on the route
  surface: grass              # plant surface: concrete, grass, loose_soil, ideal
  lookahead_m: 1.0
  plant_seed: 3

gnss:
  rate_hz: 10.0
  sigma_horizontal_m: 0.01
  sigma_up_m: 0.02
  correlation_time_s: 5.0
  heading_sigma_deg: 0.2
  seed: 11

grid:
  resolution_m: 0.1
  margin_m: 5.0
  band_low_m: 0.2             # obstacles: standing surfaces 0.2-1.8 m above the ground
  band_high_m: 1.8

output:
  kitti: true
  lcm_log: true
  lcm_organised: false        # true: every pixel (no return = 0,0,0); false: returns only
  truth_rate_hz: 50.0
  start_utime: 1783000000000000
