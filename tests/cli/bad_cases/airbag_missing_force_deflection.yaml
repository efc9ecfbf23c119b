# expect: missing required key 'force_deflection'
cabin:
  airbags:
    - {name: bag, point: [0.5 m, 0, 0.8 m], normal: [-1, 0, 0], trigger_time: 30 ms}
