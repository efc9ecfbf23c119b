# expect: cabin.planes[0].normal: must not be zero
cabin:
  planes:
    - {name: panel, point: [1 m, 0 m, 0.5 m], normal: [0, 0, 0], record_only: true}
