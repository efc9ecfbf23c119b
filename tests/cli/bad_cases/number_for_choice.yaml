# expect: occupant.type: '5' is not one of: hybrid2_50th, human_50th
occupant: {type: 5}
