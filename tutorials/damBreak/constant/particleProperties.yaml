dimension: 2
spacing: 0.00365            # particle spacing dp [m]: 160 across the tank
supportRadiusRatio: 4       # support radius h = 4 dp (Wendland C2: see docs/caseFormat.md)
