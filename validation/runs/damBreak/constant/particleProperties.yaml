dimension: 2
spacing: 0.00365            # particle spacing dp [m]: 160 across the tank
supportRadiusRatio: 3       # support radius h = 3 dp (the seed used 2 dp: see docs/caseFormat.md)
