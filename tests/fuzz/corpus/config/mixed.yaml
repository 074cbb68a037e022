loop:
  rate_hz: 50
safety:
  gnss_timeout_s: .nan
a: 3
b: true
c: text
origin: [1, 2, .inf]
resolution: 0.05
rows:
  - {name: r0, points: [{x: 1}, {x: .nan}]}
datum: {latitude_deg: 37.07}
typo: 1
