# Water 0.3 m deep in a tank 0.4 m wide (walls on both sides and the floor).
water:
  type: fluid
  shapes:
    - box: {min: [0, 0], max: [0.4, 0.3]}
walls:
  type: wall
  shapes:
    - boxWalls: {min: [0, 0], max: [0.4, 0.5], faces: [xMin, xMax, yMin]}
