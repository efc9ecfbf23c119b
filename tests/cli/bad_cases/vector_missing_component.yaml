# expect: seat.reference_point.z: missing component
seat: {reference_point: {x: 0 m, y: 0 m}}
