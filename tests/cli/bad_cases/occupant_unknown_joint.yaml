# expect: occupant.joints_override.elbow: unknown key (did you mean 'elbow_l'?); expected one of: lumbar, lower_neck, upper_neck
occupant:
  joints_override:
    elbow: {damping: 1 N*m*s/rad}
