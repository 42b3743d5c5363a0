dimension: 2
spacing: 0.01
supportRadiusRatio: 4       # support radius h = 4 dp (Wendland C2 in 2D: see docs/caseFormat.md)
