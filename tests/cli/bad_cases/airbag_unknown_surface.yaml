# expect: cabin.airbags[0].surfaces: no body surface 'hed' (did you mean 'head'?)
cabin:
  airbags:
    - name: bag
      point: [0.5 m, 0, 0.8 m]
      normal: [-1, 0, 0]
      trigger_time: 30 ms
      force_deflection: {units: [mm, N], points: [[20, 1000], [60, 4000], [100, 20000]]}
      surfaces: hed chest
