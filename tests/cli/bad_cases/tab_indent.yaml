# expect: YAML syntax error
simulation:
	duration: 0.1 s
