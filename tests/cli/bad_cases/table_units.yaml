# expect: crash.acceleration.x.units
crash: {acceleration: {x: {units: [s, N], points: [[0, 0], [1, 1]]}}}
