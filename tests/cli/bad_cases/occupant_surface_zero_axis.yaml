# expect: occupant.surfaces.head.semi_axes: surface head would have semi-axes (0.1, 0, 0.115) m; each must be finite and > 0
occupant:
  surfaces:
    head: {semi_axes: [100 mm, 0 mm, 115 mm]}
