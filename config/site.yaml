# The site, described once: every orchard program reads this file (installed as
# /etc/orchard/site.yaml; pass it with --site FILE). Every key is optional; the values shown are
# the built-in defaults. Override on any command line: --set site.datum.latitude_deg=37.1

datum:                                # map frame origin (local ENU); the paper's vineyard
  latitude_deg: 37.07420
  longitude_deg: 117.91777
  height_m: 0.0                       # ellipsoidal [m]

# Ellipsoid minus geoid over the field [m] (constant to centimetres across a field). Used when
# the receiver leaves the GGA/GNS geoid separation empty; absent = unknown, and such heights are
# flagged orthometric in GNSS_FIX (height_source). Look it up once for the site (EGM2008).
# geoid_separation_m: -7.1

field_file: ""                        # field YAML (rows, boundary) for the planner; "" = detect rows
