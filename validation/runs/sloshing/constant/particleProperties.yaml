dimension: 2
spacing: 0.01               # 100 x 30 water particles
supportRadiusRatio: 3
