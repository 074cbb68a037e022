datum: {latitude_deg: 37.0742, longitude_deg: 117.91777, height_m: 0}
frame: enu
row_spacing_m: 3
headland_m: 8
canopy_width_m: 0.8
boundary: [{x: 0, y: 0}, {x: 9, y: 0}, {x: 9, y: 30}, {x: 0, y: 30}]
rows:
  - {name: r0, id: 0, points: [{x: 3, y: 8}, {x: 3, y: 22}]}
  - {name: r1, id: 1, points: [{x: 6, y: 8}, {x: 6, y: 22}]}
