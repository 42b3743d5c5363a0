dimension: 3
spacing: 0.02               # 10 x 10 x 10 water particles
supportRadiusRatio: 2       # the seed's ratio; in 3D the cubic spline at 3 dp pairs up (docs/caseFormat.md)
