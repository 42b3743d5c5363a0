# OpenFOAM's sloshingTank2D (interFoam) at its own scale, in sphFoam's x-y plane (x = OpenFOAM's
# y, y = OpenFOAM's z): a tank 40 m wide from y = -10 m to 20 m, with a 5 m lower and a 10 m
# upper chamfer at 45 degrees (constant/geometry/sloshingTank2D.stl, made by makeTank.py beside
# it), water below y = 0 (10 m deep, 375 m^2), rolled, swayed and heaved by OpenFOAM's SDA ship
# motion about the origin.
#
# The lattice (i + 1/2) dp passes through points of the 45-degree chamfers (x - y = 25 m and
# the others): a point on the surface counts as outside, so those of the lower chamfers are
# wall and the water is 5980 particles of dp^2, 373.75 m^2 (the 20 points on the lower
# chamfers, which the exact area shares half in, half out, are the missing 1.25 m^2).
water:
  type: fluid
  initialPressure: hydrostatic   # start at rest: p = rho0 g (0 - y)
  shapes:
    - fill:
        inside: [surface: {file: constant/geometry/sloshingTank2D.stl}]
        level: 0                 # the still water surface, y = 0
tank:
  type: wall
  condition: noSlip
  motion:                        # OpenFOAM's dynamicMeshDict, solidBodyMotionFunction SDA
    SDA: {CofG: [0, 0], lamda: 50, rollAmax: 0.22654, rollAmin: 0.10472, heaveA: 3.79,
          swayA: 2.34, Q: 2, Tp: 13.93, Tpn: 11.93, dTi: 0.059, dTp: -0.001}
    rampTime: 2                  # not in OpenFOAM's case: one roll period of smooth start.
                                 # Without it the walls jump to 10-14 m/s at t = 0, the water
                                 # leaves the floor at once and slams back by 0.5 s.
  shapes:
    - surface: {file: constant/geometry/sloshingTank2D.stl,
                side: outside}           # layers: 4 by default, the kernel's support
