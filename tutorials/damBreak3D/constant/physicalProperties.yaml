# Water. SI units.
rho0: 1000                  # rest density [kg/m^3]
nu: 1.0e-6                  # kinematic viscosity [m^2/s] (viscosity model laplacian)
equationOfState:
  model: tait
  # Speed of sound [m/s]: about 10 sqrt(2 g H) = 32.8 m/s, H = 0.55 m (docs/caseFormat.md), as
  # cases/damBreak3D. Measured (Allrun): |U| max 8.6 m/s, the jets off the box at 0.5 s, a
  # quarter of c0 as in tutorials/damBreak; the compression's max 6.4 % (log.sphFoam).
  c0: 35
  exponent: 7
