# expect: occupant.joints_override.upper_neck.limit_positive: joint upper_neck would have per-axis limits limit_negative = (0, 0, 0) deg; give limit_positive and limit_negative together
occupant:
  joints_override:
    upper_neck: {limit_positive: [30 deg, 40 deg, 60 deg]}
