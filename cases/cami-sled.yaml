# The paper's validation series (Laananen, "Mathematical Simulation for Crashworthy Aircraft Seat
# Design", Results): ten identical CAMI sled tests, 50th-percentile dummy in a lightly padded rigid
# seat, lap belt and diagonal shoulder belt, 13.4 m/s, longitudinal half-sine of about 21 g, 0.1 s.
name: cami-sled
description: >-
  CAMI sled series of the paper: 50th dummy, rigid seat, lap + diagonal belt, 13.4 m/s,
  21 g / 0.1 s longitudinal half-sine.
simulation:
  duration: 0.2 s          # covers the pulse (0.1 s) and the rebound
  output_interval: 0.5 ms
crash:
  pulse:
    shape: half_sine       # "approximately a half-sine wave" (paper)
    peak: 21 g             # paper
    duration: 0.1 s        # paper
    direction: {azimuth: 0 deg, elevation: 0 deg}   # longitudinal
  # initial_velocity defaults to the pulse's velocity change, 2AT/pi = 13.1 m/s; the paper's
  # 13.4 m/s with 21 g / 0.1 s is consistent to 2 % (data.md 6.1). The sled's speed is given:
  initial_velocity: {x: 13.4 m/s, y: 0, z: 0}
