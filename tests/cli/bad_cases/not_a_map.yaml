# expect: must be a map
- a
- b
