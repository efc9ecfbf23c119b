# expect: did you mean 'dormand_prince'?
simulation: {integrator: dormand_prinse}
