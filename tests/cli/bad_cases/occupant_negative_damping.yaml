# expect: occupant.joints_override.lumbar.damping: must be at least 0 N*m*s/rad, got -2 N*m*s/rad
occupant:
  joints_override:
    lumbar: {damping: -2 N*m*s/rad}
