# expect: crash.pulse: give exactly two of peak, duration and velocity_change
crash: {pulse: {shape: half_sine, peak: 21 g, duration: 0.1 s, velocity_change: 13 m/s}}
