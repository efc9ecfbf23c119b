# expect: occupant.joints_override.knee_l.upper_limit: joint knee_l would have lower limit 40 deg not below its upper limit 30 deg
occupant:
  joints_override:
    knee_l: {lower_limit: 40 deg, upper_limit: 30 deg}
