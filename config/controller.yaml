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
  rt_priority: 80               # SCHED_FIFO where permitted (warning otherwise)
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
pose_prediction_max_s: 0.15     # dead-reckon the GNSS pose by its age (chassis v, omega); 0 = off

safety:
  gnss_timeout_s: 0.5           # no GGA for this long -> FAULT (controlled stop)
  heading_timeout_s: 0.5        # no HDT/THS for this long -> FAULT
  min_fix_quality: 4            # 4 = RTK fixed
  allow_rtk_float: false        # accept quality 5 (RTK float)
  max_lateral_error_m: 1.5
  chassis_timeout_s: 0.5        # no 0x211/0x221 for this long -> FAULT
  max_can_write_failures: 5     # consecutive cycles

path_limits:
  max_samples: 200000
  max_step_m: 1.0
  max_speed_mps: 5.0

lcm:
  url: udpm://239.255.76.67:7667?ttl=0
  status_rate_hz: 4

log_level: info
