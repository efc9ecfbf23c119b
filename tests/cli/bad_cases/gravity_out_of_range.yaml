# expect: crash.gravity: must be at most 100 m/s^2
crash: {gravity: 200 m/s^2}
