physics:
  mass_pole: 0.2
