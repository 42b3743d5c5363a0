dimension: 2
spacing: 0.01               # 100 x 30 water particles
supportRadiusRatio: 4       # Wendland C2 needs 4 dp (docs/caseFormat.md)
