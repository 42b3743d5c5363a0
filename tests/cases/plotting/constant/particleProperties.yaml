dimension: 2
spacing: 0.005              # 10 x 20 fluid particles
supportRadiusRatio: 4       # support radius h = 4 dp (Wendland C2 in 2D: see docs/caseFormat.md)
