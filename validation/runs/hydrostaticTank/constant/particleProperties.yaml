dimension: 2
spacing: 0.01               # 40 x 30 fluid particles
supportRadiusRatio: 3       # support radius h = 3 dp (the seed used 2 dp: see docs/caseFormat.md)
