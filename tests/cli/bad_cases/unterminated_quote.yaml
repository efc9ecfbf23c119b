# expect: YAML syntax error: end of map flow not found
simulation: {duration: 0.1 s
name: "seat
