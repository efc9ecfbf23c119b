# expect: crash.pulse:
crash: {pulse: {shape: half_sine, peak: 21 g}}
