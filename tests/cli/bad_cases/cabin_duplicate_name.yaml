# expect: cabin.airbags[0].name: duplicate contact plane name 'panel'
cabin:
  planes:
    - {name: panel, point: [1 m, 0 m, 0.5 m], normal: [-1, 0, 0], record_only: true}
  airbags:
    - name: panel
      point: [0.5 m, 0, 0.8 m]
      normal: [-1, 0, 0]
      trigger_time: 30 ms
      force_deflection: {units: [mm, N], points: [[20, 1000], [60, 4000], [100, 20000]]}
