dimension: 3
spacing: 0.02               # 10 x 10 x 10 water particles
supportRadiusRatio: 3       # support radius h = 3 dp (Wendland C2 in 3D: see docs/caseFormat.md)
