# OpenFOAM's interFoam damBreak in 2D: tank 0.584 m x 0.584 m, water column 0.1461 m x 0.292 m
# against the left wall, obstacle 0.024 m wide and 0.048 m high at x = 0.292 m.
water:
  type: fluid
  initialPressure: hydrostatic   # p = rho0 g (surface - y) and its density: at rest at t = 0
  velocity: [0, 0]
  shapes:
    - box: {min: [0, 0], max: [0.1461, 0.292]}
walls:
  type: wall
  condition: noSlip         # noSlip | slip
  shapes:
    - boxWalls: {min: [0, 0], max: [0.584, 0.584], faces: [xMin, xMax, yMin]}
    - box: {min: [0.292, 0], max: [0.316, 0.048]}    # the obstacle, solid wall particles
