# Water 0.3 m deep in a tank 0.4 m wide (walls on both sides and the floor).
water:
  type: fluid
  initialPressure: hydrostatic   # p = rho0 g (surface - height) and its density: at rest at t = 0
  shapes:
    - box: {min: [0, 0], max: [0.4, 0.3]}
walls:
  type: wall
  shapes:
    - boxWalls: {min: [0, 0], max: [0.4, 0.5], faces: [xMin, xMax, yMin]}
