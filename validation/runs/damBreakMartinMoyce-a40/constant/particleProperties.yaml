dimension: 2
spacing: 0.00365            # a / 40
supportRadiusRatio: 3       # support radius h = 3 dp (the seed used 2 dp: see docs/caseFormat.md)
