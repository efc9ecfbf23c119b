# expect: seat.structure.beams[0].nodes: no node named 'b2' (did you mean 'b1'?)
seat:
  type: finite_element
  structure:
    materials: [{name: steel, youngs_modulus: 200 GPa, yield_strength: 250 MPa}]
    sections: [{name: bar, shape: solid_round, diameter: 20 mm}]
    nodes:
      - {name: a, position: [0, 0, -0.4 m]}
      - {name: b1, position: [0, 0, 0]}
    beams: [{nodes: a b2, section: bar, material: steel, orientation: [1, 0, 0]}]
    supports: [{node: a}]
    pan_nodes: b1
    back_left_nodes: a b1
    back_right_nodes: a b1
