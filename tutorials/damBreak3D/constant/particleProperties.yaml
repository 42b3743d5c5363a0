dimension: 3
spacing: 0.025              # 49 x 40 x 22 water particles (cases/damBreak3D's)
supportRadiusRatio: 3       # support radius h = 3 dp (Wendland C2 in 3D: see docs/caseFormat.md)
