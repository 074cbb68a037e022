# orchard-planner defaults (every key optional; units in the names). The footprint and the
# minimum turning radius are the robot's (--robot robot.yaml), the datum and the field file the
# site's (--site site.yaml). --set key=value overrides any key.
cost_map:
  occupied_threshold: 50      # cells >= this are obstacles
  unknown_is_obstacle: true
  inflation_margin_m: 0.15    # beyond the half-width
  clearance_weight: 1.0       # A* step cost factor 1 + weight * exp(-d / decay)
  clearance_decay_m: 0.8
astar:
  use_clearance_cost: true
  turn_penalty: 0.0           # per 45 degrees of heading change [cells]
  heuristic_weight: 1.0       # 1 = optimal
field:
  lane_extension_m: 0.8       # lanes continue past the row ends into the headland
smoothing:
  ds_m: 0.05                  # sample spacing
  corner_slack: 1.0           # G2 tangent length / minimal
  max_sharpness_radpm2: 4.0   # |dkappa/ds| bound
speed:
  cruise_speed_mps: 1.0
  turn_speed_mps: 0.6
  transit_speed_mps: 1.0
  lateral_accel_mps2: 0.5
  accel_mps2: 0.5
  decel_mps2: 0.5
  start_speed_mps: 0.2
coverage:
  turn_policy: auto           # auto | u_turn | skip | bulb
  max_lane_skip: 4
  lead_m: 1.5                 # straight after the start and before the first lane
  detour_margin_m: 1.0        # detours leave the lane this far before an obstacle
  max_lane_trim_m: 8.0        # a lane blocked too near an end to detour is entered / left
                              # where free, at most this far from that end (0: skip it)
  replan_margins_m: [0.3, 0.5]
rows:                         # row detection when no field file is given
  occupied_threshold: 50
  min_row_length_m: 5.0
  max_row_width_m: 1.5
  max_row_gap_m: 2.0          # a longer gap along a row ends it (headland objects)
  min_bin_fraction: 0.2       # across-bins with fewer cells than this share are not rows
service:
  lcm_url: "udpm://239.255.76.67:7667?ttl=0"
  republish_period_s: 2.0
map_datum:                    # a map whose datum is not site.yaml's (origins further apart than tolerance)
  convert: true               # true: shift its origin into the site frame (refused if the rotation
                              # between the frames would move a cell by a quarter cell); false: refuse
  tolerance_m: 0.05

security:                       # serve: GRID_MAP and PLAN_REQUEST verified, PATH_CHUNKs signed
  key_file: /etc/orchard/lcm.key  # mode 0600/0400; without it every request is refused
  window_s: 2.0                 # accepted clock skew, both ways [s]
