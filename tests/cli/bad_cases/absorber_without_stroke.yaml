# expect: seat.energy_absorber: needs stroke_limit
seat:
  energy_absorber: {type: compression, operating_load: 10 kN, stroking_mass: 10 kg}
