# Tank 3.22 x 1 x 1 m, water 1.228 x 1 x 0.55 m at x in [0, 1.228], box 0.16 x 0.4 x 0.161 m
# centred at x = 2.5, y = 0.5 (front face at x = 2.42, where the pressure probes sit).
water:
  type: fluid
  initialPressure: hydrostatic   # p = rho0 g (surface - height) and its density: at rest at t = 0
  shapes:
    - box: {min: [0, 0, 0], max: [1.228, 1, 0.55]}
walls:
  type: wall
  shapes:
    - boxWalls: {min: [0, 0, 0], max: [3.22, 1, 1], faces: [xMin, xMax, yMin, yMax, zMin]}
    - box: {min: [2.42, 0.3, 0], max: [2.58, 0.7, 0.161]}
