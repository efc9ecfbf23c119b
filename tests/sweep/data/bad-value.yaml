name: bad-value
base: ../../../cases/cami-sled.yaml
parameters:
  - key: occupant.stature
    values: [1.75 m, -1 m]
