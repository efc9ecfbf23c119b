simulation: {duration: 0.1 s, outputs: {joints: false, positions: false}}
crash:
  pulse: {shape: trapezoid, peak: 10 g, duration: 0.1 s, rise_time: 10 ms, fall_time: 20 ms}
  acceleration:
    roll: [[0 s, 0 rad/s^2], [0.05 s, 10 rad/s^2]]
    y: [[0 s, 0 m/s^2], [0.02 s, 5 m/s^2], [0.04 s, 0 m/s^2]]
  initial_rates: {yaw: 0.1 rad/s}
  initial_velocity: {x: 10 m/s, y: 0 m/s, z: -1 m/s}
restraint:
  type: lap_diagonal_right
  anchors: {A1: [-0.05 m, 0.25 m, 0.08 m], A2: [-0.05 m, -0.25 m, 0.08 m], A3: [-0.15 m, -0.2 m, 0.85 m]}
  preload: 50 N
  webbing: {force_strain: {units: ['%', lbf], points: [[2, 600], [4, 1200], [8, 2500]]}}
cushions:
  pan: {force_deflection: {units: [in, lbf], points: [[0.4, 45], [2, 270], [2.6, 2250]]}, rate_coefficient: 0.1 s/m}
