name: belted
simulation: {duration: 0.1 s, output_interval: 1 ms, integrator: dormand_prince,
             time_step: {initial: 10 us, min: 1 ns, max: 0.5 ms}, limits: {max_samples: 100000}}
crash:
  pulse: {shape: triangle, peak: 16 g, duration: 0.09 s, direction: {azimuth: 10 deg, elevation: -30 deg}}
  acceleration:
    z: {units: [ms, g], points: [[0, 0], [20, 2], [40, 0]]}
  initial_attitude: {pitch: 5 deg}
occupant: {type: human_50th, stature: 1.8 m, mass: 80 kg, position: {thigh_pitch: 5 deg}}
seat: {pan_angle: 5 deg, back_angle: 12 deg}
restraint:
  type: lap_double_harness
  anchors:
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
    A3: [-0.2 m, 0.1 m, 0.9 m]
    A4: [-0.2 m, -0.1 m, 0.9 m]
  slack: 5 mm
cabin:
  planes:
    - {name: bulkhead, point: [1.2 m, 0 m, 0.6 m], normal: [-1, 0, 0], u_axis: [0, 1, 0],
       size: {u: 1 m, v: 1 m}, force_deflection: [[1 mm, 100 N], [5 mm, 1 kN], [10 mm, 10 kN]]}
    - {name: ceiling, point: [0 m, 0 m, 1.5 m], normal: [0, 0, -1], record_only: true}
injury: {si_until: 0.08 s}
