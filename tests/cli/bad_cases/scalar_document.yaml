# expect: must be a map of sections
just some words
