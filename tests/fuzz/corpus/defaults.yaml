simulation: {duration: 0.05 s}
