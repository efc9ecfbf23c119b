name: airbag
simulation: {duration: 0.1 s, output_interval: 1 ms, integrator: dormand_prince}
crash: {pulse: {shape: half_sine, peak: 16 g, duration: 0.1 s}}
cabin:
  planes:
    - {name: bulkhead, point: [0.75 m, 0, 0.8 m], normal: [-1, 0, 0], u_axis: [0, 1, 0],
       size: {u: 1 m, v: 0.6 m}, force_deflection: [[5 mm, 500 N], [20 mm, 3 kN], [30 mm, 20 kN]]}
  airbags:
    - {name: bag, point: [0.4 m, 0, 0.75 m], normal: [-1, 0, 0], u_axis: [0, 1, 0], size: {u: 0.5 m, v: 0.5 m},
       trigger_time: 40 ms, force_deflection: [[20 mm, 1 kN], [60 mm, 4 kN], [100 mm, 20 kN]],
       rate_coefficient: 0.01 s/m, friction: 0.4, surfaces: head neck chest shoulder_l shoulder_r arms}
