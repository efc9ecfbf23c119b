# expect: YAML syntax error: the referenced anchor is not defined
simulation:
  duration: *missing
