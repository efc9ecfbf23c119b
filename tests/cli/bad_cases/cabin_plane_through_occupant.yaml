# expect: inside cabin plane 'bulkhead'
cabin:
  planes:
    - {name: bulkhead, point: [0.2 m, 0 m, 0.5 m], normal: [-1, 0, 0], record_only: true}
