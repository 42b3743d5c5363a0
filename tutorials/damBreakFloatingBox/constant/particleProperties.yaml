dimension: 2
spacing: 0.005              # particle spacing dp [m]: the box 20 x 20, the column 60 x 60
supportRadiusRatio: 4       # support radius h = 4 dp (Wendland C2: see docs/caseFormat.md)
