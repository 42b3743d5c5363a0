# constant/water.csv (made by ./makeParticles.py): the first mode's tilted surface, at rest.
water:
  type: fluid
  initialPressure: hydrostatic   # the mode at rest: p = rho0 g (surface - y) in each column below the tilt
  shapes:
    - file: constant/water.csv
walls:
  type: wall
  shapes:
    - boxWalls: {min: [0, 0], max: [0.6, 0.4], faces: [xMin, xMax, yMin]}
