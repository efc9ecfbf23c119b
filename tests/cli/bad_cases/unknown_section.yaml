# expect: 2:1: cockpit: unknown key
cockpit: {}
