# Column a = 0.146 m wide and 2a = 0.292 m high (n^2 = 2) against the left wall of a tank
# 0.876 m = 6a long, so the surge runs free to x = 6a.
water:
  type: fluid
  initialPressure: hydrostatic   # p = rho0 g (surface - height) and its density: at rest at t = 0
  shapes:
    - box: {min: [0, 0], max: [0.146, 0.292]}
walls:
  type: wall
  shapes:
    - boxWalls: {min: [0, 0], max: [0.876, 0.4], faces: [xMin, xMax, yMin]}
