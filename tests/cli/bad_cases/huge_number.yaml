# expect: seat.pan_angle: '1e999 deg': number out of range
seat: {pan_angle: 1e999 deg}
