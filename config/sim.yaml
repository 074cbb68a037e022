# orchard-sim: the simulated robot (tools/sim). Every key is optional; the values here are the
# defaults. Units are in the key names. The robot's track width, speed limit and antennas come
# from robot.yaml (--robot), the datum from site.yaml (--site). Any key: --set rtk.rate_hz=20
# (the flags --can, --pty-link, --lcm-url, --duration, --seed, --start-* are shorthands for it).

start:                      # initial pose of the base frame in the map
  x_m: 0.0
  y_m: 0.0
  yaw_deg: 0.0              # ENU, counter-clockwise from east

plant:                      # tracked chassis (skid steer); track width, max speed: robot.yaml
  max_yaw_rate_radps: 2.0
  max_accel_mps2: 1.0
  max_yaw_accel_radps2: 4.0
  speed_lag_s: 0.10         # first-order lag of the drive train
  yaw_rate_lag_s: 0.10
  delay_s: 0.04             # pure delay from CAN command to actuation
  surface:
    preset: grass           # ideal | concrete | grass | loose_soil; keys below override it
    # icr_expansion_base: 1.05         # effective / nominal track spacing at zero turn rate
    # icr_expansion_per_radps: 0.30    # growth of that factor with turn rate
    # sideslip_gain_s: 0.02            # outward slide v_y = -k * v * omega
    # longitudinal_slip: 0.01
    # roughness_yaw_rate_sigma_radps: 0.01
    # roughness_lateral_sigma_mps: 0.005
    # roughness_correlation_s: 0.3

rtk:                        # dual-antenna RTK receiver on the pseudo-terminal
  rate_hz: 10.0             # 1..20
  latency_s: 0.02
  fixed:
    sigma_h_correlated_m: 0.009
    sigma_h_white_m: 0.004
    sigma_v_m: 0.02
    correlation_s: 2.0
    heading_sigma_deg: 0.2
  float:
    sigma_h_correlated_m: 0.25
    sigma_h_white_m: 0.1
    sigma_v_m: 0.4
    correlation_s: 8.0
    heading_sigma_deg: 0.8
  speed_sigma_mps: 0.01
  satellites: 24
  hdop: 0.7
  age_of_corrections_s: 1.0
  ground_height_m: 0.0
  talker: GN
  geoid_separation_m: 0.0
  station_id: 1

chassis:                    # AgileX V2 behaviour
  command_timeout_s: 0.5
  system_state_hz: 20.0     # 0x211
  motion_state_hz: 50.0     # 0x221
  odometry_hz: 50.0         # 0x311
  actuator_hz: 10.0         # 0x251, 0x252
  battery_v: 26.4

can_endpoint: unix:/tmp/orchard-sim-can.sock
pty_link_file: ""           # also write the pty slave path here ("" = only print it)
lcm_url: udpm://239.255.76.67:7667?ttl=0
truth_rate_hz: 50.0         # SIM_TRUTH
physics_step_s: 0.002
duration_s: 0.0             # 0 = run until SIGINT/SIGTERM
seed: 1

# Scripted events on the simulated time line (seconds since start):
#   kind: rtk_float | rtk_no_fix | rtk_silence | rtk_garbage | estop | chassis_link_loss
# events:
#   - {kind: rtk_float, at_s: 30, duration_s: 5}
#   - {kind: estop, at_s: 60, duration_s: 3}
events: []
