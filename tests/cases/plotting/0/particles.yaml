# A water column 0.05 m wide and 0.1 m high against the left wall of a tank 0.2 m wide.
water:
  type: fluid
  initialPressure: hydrostatic
  shapes:
    - box: {min: [0, 0], max: [0.05, 0.1]}
walls:
  type: wall
  condition: noSlip
  shapes:
    - boxWalls: {min: [0, 0], max: [0.2, 0.15], faces: [xMin, xMax, yMin]}
