name: bad-key
base: ../../../cases/cami-sled.yaml
parameters:
  - key: occupant.scale
    values: [0.9, 1.1]
