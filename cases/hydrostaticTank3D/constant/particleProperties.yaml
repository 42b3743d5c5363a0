dimension: 3
spacing: 0.02               # 10 x 10 x 10 water particles
supportRadiusRatio: 3
