image: grid.pgm
resolution: 0.10000000000000001
origin: [-20.5, -15.600000381469727, 0.0]
negate: 0
occupied_thresh: 0.65000000000000002
free_thresh: 0.19600000000000001
mode: trinary
