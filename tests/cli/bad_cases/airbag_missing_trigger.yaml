# expect: missing required key 'trigger_time'
cabin:
  airbags:
    - name: bag
      point: [0.5 m, 0, 0.8 m]
      normal: [-1, 0, 0]
      force_deflection: {units: [mm, N], points: [[20, 1000], [60, 4000], [100, 20000]]}
