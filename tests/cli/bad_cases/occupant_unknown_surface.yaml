# expect: occupant.surfaces.fist_l: unknown key (did you mean 'foot_l'?); expected one of: head, neck, chest, shoulder_l
occupant:
  surfaces:
    fist_l: {radius: 50 mm}
