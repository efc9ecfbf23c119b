# expect: a key must be a plain name
simulation:
  ? [a, b]
  : 1
