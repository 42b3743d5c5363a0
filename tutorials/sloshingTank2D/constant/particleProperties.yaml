dimension: 2
spacing: 0.25               # particle spacing dp [m]: 160 across the tank, 40 down the water
supportRadiusRatio: 4       # Wendland C2 needs 4 dp (docs/caseFormat.md)
