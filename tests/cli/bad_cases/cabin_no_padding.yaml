# expect: a padded cabin plane needs force_deflection
cabin:
  planes:
    - {name: wall, point: [1 m, 0, 0.8 m], normal: [-1, 0, 0]}
