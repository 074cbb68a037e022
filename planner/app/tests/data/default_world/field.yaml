# Vineyard field: rows as centreline polylines in the map frame (ENU at the datum, metres); written by orchard-vineyard
datum: {latitude_deg: 37.074199999999998, longitude_deg: 117.91777, height_m: 0}
frame: enu
row_spacing_m: 3
headland_m: 6
canopy_width_m: 0.59999999999999998
boundary: [{x: 0, y: 0}, {x: 24, y: 0}, {x: 24, y: 42}, {x: 0, y: 42}]
rows:
  - {name: r0, id: 0, points: [{x: 1.5, y: 6}, {x: 1.5, y: 36}]}
  - {name: r1, id: 1, points: [{x: 4.5, y: 6}, {x: 4.5, y: 36}]}
  - {name: r2, id: 2, points: [{x: 7.5, y: 6}, {x: 7.5, y: 36}]}
  - {name: r3, id: 3, points: [{x: 10.5, y: 6}, {x: 10.5, y: 36}]}
  - {name: r4, id: 4, points: [{x: 13.5, y: 6}, {x: 13.5, y: 36}]}
  - {name: r5, id: 5, points: [{x: 16.5, y: 6}, {x: 16.5, y: 36}]}
  - {name: r6, id: 6, points: [{x: 19.5, y: 6}, {x: 19.5, y: 36}]}
  - {name: r7, id: 7, points: [{x: 22.5, y: 6}, {x: 22.5, y: 36}]}
