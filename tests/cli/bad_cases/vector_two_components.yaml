# expect: seat.reference_point: expected 3 components [x, y, z], got 2
seat: {reference_point: [0 m, 0 m]}
