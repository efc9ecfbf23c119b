# expect: cushions.pan.friction: must be at least 0
cushions:
  pan: {friction: -0.1}
