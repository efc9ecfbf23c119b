# expect: occupant.segments.hed: unknown key (did you mean 'head'?); expected one of: pelvis, chest, neck, head, upper_arm_l
occupant:
  segments:
    hed: {mass: 5 kg}
