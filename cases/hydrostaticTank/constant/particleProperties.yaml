dimension: 2
spacing: 0.01               # 40 x 30 fluid particles
supportRadiusRatio: 4       # support radius h = 4 dp (Wendland C2 in 2D: see docs/caseFormat.md)
