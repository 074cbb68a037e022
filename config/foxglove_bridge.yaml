# orchard-foxglove-bridge: the robot's LCM channels live in Foxglove (subscribe-only).
# Every key is optional; the values below are the defaults. `--set key=value` overrides any
# key; the flags --address, --port, --lcm-url and --log-level are shorthands for it.
# Topics and schemas: tools/foxglove_bridge/README.md.
bind:
  address: 127.0.0.1        # interface address to listen on; the robot's WLAN address to let
                            # an operator's laptop in; 0.0.0.0 = every interface
  port: 8765                # Foxglove's default port
lcm:
  url: ""                   # "" = LCM's default (udpm://239.255.76.67:7667?ttl=0)
limits:
  max_buffered_mb: 16       # per client: messages are dropped (counted) beyond this backlog
  lidar_max_rate_hz: 2      # LIDAR_POINTS sweeps forwarded at most this often (0 = all)
log_level: info
