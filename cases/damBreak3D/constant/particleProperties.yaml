dimension: 3
spacing: 0.025              # 49 x 40 x 22 water particles; 0.01 is the usual validation spacing
supportRadiusRatio: 2       # the seed's ratio; in 3D the cubic spline at 3 dp pairs up (docs/caseFormat.md)
