# expect: 'seat back ahead' must be made of letters, digits and _
cabin:
  planes:
    - {name: seat back ahead, point: [1 m, 0 m, 0.5 m], normal: [-1, 0, 0], record_only: true}
