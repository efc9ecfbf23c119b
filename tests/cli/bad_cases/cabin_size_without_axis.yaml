# expect: cabin.planes[0].u_axis: is required with size
cabin:
  planes:
    - {name: panel, point: [1 m, 0 m, 0.5 m], normal: [-1, 0, 0], size: {u: 0.5 m, v: 0.5 m}, record_only: true}
