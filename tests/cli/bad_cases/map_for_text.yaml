# expect: name: expected text, got a map
name: {first: a}
