# The robot, described once: every orchard program reads this file (installed as
# /etc/orchard/robot.yaml; pass it with --robot FILE). Every key is optional; the values shown are
# the built-in defaults. Frames: base = x forward, y left, z up, origin on the ground at the
# chassis centre. Override a key on any command line: --set robot.limits.max_speed_mps=1.2

frames:
  T_base_lidar:                       # LiDAR in the base frame (the paper: 1 m above the origin)
    xyz_m: [0.0, 0.0, 1.0]
    rpy_rad: [0.0, 0.0, 0.0]
  primary_antenna_base_m: [-0.5, 0.0, 0.8]    # RTK position antenna [m]
  secondary_antenna_base_m: [0.5, 0.0, 0.8]   # heading antenna: 1 m baseline along the axis
  heading_offset_deg: 0.0             # antenna baseline direction minus the chassis axis (CCW)

footprint:
  length_m: 1.0
  width_m: 0.7                        # the planner keeps half of it (+ margin) from obstacles
  track_width_m: 0.55                 # track centre spacing (skid-steer kinematics)
  r_min_m: 0.9                        # minimum turning radius of the planned paths

limits:                               # what the chassis may be commanded
  max_speed_mps: 1.5
  max_yaw_rate_radps: 1.0
  accel_mps2: 0.5
  decel_mps2: 1.0

chassis:
  can_endpoint: can0                  # SocketCAN interface, or unix:/run/orchard/can.sock (simulator)
  protocol: agilex_v2                 # AgileX V2 (Bunker/Scout): 0x111 command, 0x211/0x221 feedback
