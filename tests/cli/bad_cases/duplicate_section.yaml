# expect: 4:1: crash: duplicate key
crash: {gravity: 9.8 m/s^2}
simulation: {duration: 0.1 s}
crash: {gravity: 9.81 m/s^2}
