# expect: occupant.joints_override.hip_r.lower_limit: hip_r is a ball joint; lower_limit applies to hinge joints only
occupant:
  joints_override:
    hip_r: {lower_limit: -20 deg}
