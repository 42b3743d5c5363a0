# Column a = 0.146 m wide and 2a = 0.292 m high (n^2 = 2) against the left wall of a tank
# 0.876 m = 6a long, so the surge runs free to x = 6a.
water:
  type: fluid
  shapes:
    - box: {min: [0, 0], max: [0.146, 0.292]}
walls:
  type: wall
  shapes:
    - boxWalls: {min: [0, 0], max: [0.876, 0.4], faces: [xMin, xMax, yMin]}
