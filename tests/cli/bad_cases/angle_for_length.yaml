# expect: seat.pan_length: '30 deg': expected length
seat:
  pan_length: 30 deg
