# expect: cabin.planes[0].name: missing required key
cabin:
  planes:
    - point: [1 m, 0, 0.8 m]
      normal: [-1, 0, 0]
