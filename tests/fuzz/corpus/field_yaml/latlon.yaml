frame: latlon
datum: {latitude_deg: 37.0742, longitude_deg: 117.91777}
rows:
  - points: [{lat: 37.0742, lon: 117.91777}, {lat: 37.0743, lon: 117.91777}]
  - points: [{lat: 37.0742, lon: 117.91787}, {lat: 37.0743, lon: 117.91787}]
