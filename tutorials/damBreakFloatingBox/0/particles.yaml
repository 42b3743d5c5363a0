# A water column 0.3 m x 0.3 m collapses along a dry floor onto a box 0.1 m x 0.1 m of density
# 500 kg/m^3 standing on it 0.2 m downstream, and pushes it into the far wall of the tank, 1.2 m
# long. The box touches the floor and the walls through its contact (docs/caseFormat.md):
# restitution 0.5, Coulomb friction 0.3 on the floor.
water:
  type: fluid
  initialPressure: hydrostatic   # p = rho0 g (surface - y) and its density: at rest at t = 0
  shapes:
    - box: {min: [0, 0], max: [0.3, 0.3]}
tank:
  type: wall
  condition: noSlip
  shapes:
    - boxWalls: {min: [0, 0], max: [1.2, 0.6], faces: [xMin, xMax, yMin]}
box:
  type: wall
  condition: noSlip
  motion:
    rigidBody:              # moved by the water's force and moment, gravity and its contacts
      density: 500          # mass, centre of mass and moment of inertia from the box's volume
      contact:              # with the tank's floor and walls (DualSPHysics's DEM keys)
        restitution: 0.5    # the normal speed after an impact over that before (default 0.5)
        friction: 0.3       # Coulomb's coefficient (default 0.3)
  shapes:
    - box: {min: [0.5, 0], max: [0.6, 0.1]}
