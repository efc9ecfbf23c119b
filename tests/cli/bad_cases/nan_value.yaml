# expect: seat.pan_angle: 'nan deg': the number is not finite
seat: {pan_angle: nan deg}
