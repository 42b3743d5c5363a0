# Water 0.2 m deep in a 0.2 x 0.2 m tank, open at the top.
water:
  type: fluid
  initialPressure: hydrostatic   # p = rho0 g (surface - height) and its density: at rest at t = 0
  shapes:
    - box: {min: [0, 0, 0], max: [0.2, 0.2, 0.2]}
walls:
  type: wall
  shapes:
    - boxWalls: {min: [0, 0, 0], max: [0.2, 0.2, 0.3], faces: [xMin, xMax, yMin, yMax, zMin]}
