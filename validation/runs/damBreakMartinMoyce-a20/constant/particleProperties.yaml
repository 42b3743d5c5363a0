dimension: 2
spacing: 0.0073
supportRadiusRatio: 3       # support radius h = 3 dp (the seed used 2 dp: see docs/caseFormat.md)
