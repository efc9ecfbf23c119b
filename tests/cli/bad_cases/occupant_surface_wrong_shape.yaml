# expect: occupant.surfaces.hand_l.semi_axes: the hand_l surface is a sphere (give radius)
occupant:
  surfaces:
    hand_l: {semi_axes: [50 mm, 40 mm, 40 mm]}
