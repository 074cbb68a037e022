# orchard-controller configuration: its own tuning. Every key is optional (defaults shown);
# unknown keys are errors. The antenna, speed limits, chassis bus and datum are the robot's and
# the site's: --robot robot.yaml, --site site.yaml (installed in /etc/orchard/). Override any key
# on the command line: --set loop.rate_hz=100, --set robot.limits.max_speed_mps=1.0 (or
# --gnss-device, --can, --rate, --lcm-url).

gnss:
  device: /dev/ttyUSB0          # NMEA 0183 serial port of the RTK receiver
  baud: 115200                  # 4800 .. 921600
  reopen_interval_ms: 500       # retry period while the device is absent

estop:
  chip: none                    # gpiod chip (gpiochip0, /dev/gpiochip0, 0) or none
  line: 17                      # line offset on the chip
  active_low: true              # pressed = electrically low
  debounce_s: 0.02              # release must be stable this long

loop:
  rate_hz: 50                   # 10 .. 500; holds 100 and 200
  rt_priority: 80               # SCHED_FIFO where permitted (warning otherwise); the GNSS and
                                # CAN input threads run at rt_priority - 10
  cpu: -1                       # pin the loop thread to a CPU; -1 = no pinning
  lock_memory: true             # mlockall where permitted (warning otherwise)
  shutdown_timeout_s: 1.0       # on SIGTERM: command zero, wait for the chassis to stop
  stopped_speed_mps: 0.02

pure_pursuit:                   # the paper's law: Ld = clamp(Ld0 + Kv |v|), kappa = 2 sin(a) / l
  lookahead_base_m: 1.0         # Ld0 (paper: 1 m)
  lookahead_gain_s: 1.0         # Kv  (paper: 1)
  lookahead_min_m: 0.5
  lookahead_max_m: 4.0
  lookahead_curvature_ratio: 0.5  # Ld <= ratio / |kappa ahead| (regulated); 0 = the paper's law
  integral_gain: 0.5            # Ki  (paper: 0.5) on the signed lateral error
  integral_limit_m_s: 0.2       # anti-windup clamp
  integral_band_m: 0.1          # integrate only while |e| is below this
  integral_on_lookahead: false  # true: Ki*int(e) shifts the look-ahead point sideways [m] (loop
                                # stable for Ki < 2v/Ld); false: the paper's omega -= Ki*int(e)
                                # (stable for Ki < 4v^2/Ld^3). README: measured, false is better
  integral_reset_on_crossing: true  # empty the integral when e changes sign (bounds the weave)
  integral_leak_per_s: 0.0      # leaky integral dI/dt = e - leak*I [1/s]; 0 = pure integral
  projection_back_m: 1.0        # projection search window around the last position
  projection_ahead_m: 3.0

speed:                          # limits (max speed, yaw rate, accel, decel): robot.yaml
  stop_decel_mps2: 1.5          # controlled stop (pause, stop, faults)
  lateral_accel_max_mps2: 0.5   # v <= sqrt(a_lat / |kappa|)
  curvature_preview_m: 2.0
  heading_slowdown_rad: 0.8     # speed falls to min_speed at this heading error
  min_speed_mps: 0.1
  end_decel_mps2: 0.5           # slowing to a stop at the path end

goal_tolerance_m: 0.15
pose_prediction_max_s: 0.15     # without the estimator: dead-reckon the GNSS pose by its age; 0 = off
control_law: lqr                # lqr (default) | pure_pursuit (the paper's law, section above)

lqr:                            # lateral LQR on (int e, e, heading error, yaw-rate error)
  actuator_lag_s: 0.10          # drive-train first-order lag (model)
  actuator_delay_s: 0.04        # pure delay command -> motion (model)
  weight_integral: 400.0        # Q on int e [1/(m s)^2]
  weight_lateral: 2500.0        # Q on e [1/m^2]
  weight_heading: 100.0         # Q on the heading error [1/rad^2]
  weight_omega: 25.0            # R on the yaw-rate correction [1/(rad/s)^2]
  schedule_min_speed_mps: 0.2   # gains solved for speeds in [min, max], interpolated
  schedule_max_speed_mps: 2.0
  curvature_preview_s: 0.14     # feed-forward curvature this far ahead (lag + delay)
  integral_limit_m_s: 0.2
  integral_band_m: 0.1
  max_correction_radps: 0.6
  projection_back_m: 1.0
  projection_ahead_m: 3.0

estimator:                      # EKF: RTK (GST-weighted) + dual-antenna heading + odometry
  enabled: true                 # false: the loop runs on the raw fix (the paper's set-up)
  yaw_noise_rad2pm: 6.0e-5      # heading random walk per metre (terrain yaw roughness)
  lateral_noise_m2pm: 1.5e-5    # across-track per metre
  longitudinal_noise_m2pm: 1.0e-5
  yaw_noise_still_rad2ps: 1.0e-6
  slip_noise_per_s: 1.0e-4      # random walk of the slip parameters
  command_noise_m2ps: 4.0e-3    # extra when predicting on the command (no odometry)
  command_yaw_noise_rad2ps: 4.0e-3
  odometry_timeout_s: 0.1
  rtk_correlated_fraction: 0.91 # share of the GST sigma that is time-correlated
  rtk_correlation_s: 2.0
  rtk_sigma_fixed_m: 0.01       # used without GST
  rtk_sigma_float_m: 0.27
  rtk_sigma_other_m: 1.0
  rtk_sigma_min_m: 0.003
  heading_sigma_deg: 0.2        # 1 m baseline
  position_gate: 30.0           # chi-square gate on the innovation (0 = off)
  heading_gate: 30.0
  gnss_min_latency_s: 0.02      # epoch -> first byte, the part the receive times cannot show
  speed_ratio_initial_sigma: 0.05
  icr_expansion_prior: 1.05
  icr_expansion_initial_sigma: 0.15
  icr_growth_initial_sigma_s: 0.5
  sideslip_initial_sigma_s: 0.05

safety:
  gnss_timeout_s: 0.5           # no GGA for this long -> FAULT (controlled stop); at START always
  heading_timeout_s: 0.5        # no HDT/THS for this long -> FAULT; at START always
  min_fix_quality: 4            # 4 = RTK fixed
  allow_rtk_float: false        # accept quality 5 (RTK float)
  max_lateral_error_m: 1.5
  chassis_timeout_s: 0.5        # no 0x211/0x221 for this long -> FAULT
  max_can_write_failures: 5     # consecutive cycles
  commander_timeout_s: 0.0      # > 0: stop when CONTROL_REQUEST heartbeats from the commander
                                # (mission, orchard-sim-drive) stop this long mid-path; 0 = off
  # with the estimator (estimator.enabled) while following: its sigmas decide, the age
  # timeouts above become this hard backstop
  max_position_sigma_m: 0.10    # 1-sigma, largest axis -> FAULT "position uncertain"
  max_position_sigma_float_m: 0.5   # the same on RTK float with allow_rtk_float
  max_heading_sigma_rad: 0.035  # -> FAULT "heading uncertain" (2 deg)
  estimator_gnss_timeout_s: 2.0
  estimator_heading_timeout_s: 2.0

path_limits:
  max_samples: 1000000          # longest path held (56 B a sample, locked memory: up to 4 copies)
  max_step_m: 1.0
  max_speed_mps: 5.0

path_delivery:                  # PATH_CHUNK assembly (docs/operations.md, "Path delivery")
  resend_after_s: 0.2           # no chunk this long while incomplete -> PATH_REQUEST (missing list)
  stall_timeout_s: 5.0          # still incomplete this long after the last chunk -> dropped

lcm:
  url: udpm://239.255.76.67:7667?ttl=0
  status_rate_hz: 4

security:                       # signed PATH, PATH_CHUNK, CONTROL_REQUEST (docs/operations.md)
  key_file: /etc/orchard/lcm.key  # mode 0600/0400; without it every command is refused
  window_s: 2.0                 # accepted clock skew between sender and controller, both ways

log_level: info
