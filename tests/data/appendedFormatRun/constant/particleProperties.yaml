dimension: 2
spacing: 0.02               # 20 x 15 fluid particles
supportRadiusRatio: 3       # support radius h = 3 dp (the seed used 2 dp: see docs/caseFormat.md)
