dimension: 2
spacing: 0.01
supportRadiusRatio: 3       # as the other 2D cases (docs/caseFormat.md)
