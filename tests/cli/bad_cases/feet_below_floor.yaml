# expect: seat.floor_height: the feet would start
seat: {floor_height: 0.2 m}
