# Water. SI units.
rho0: 1000                  # rest density [kg/m^3]
nu: 1.0e-6                  # kinematic viscosity [m^2/s] (used by viscosity model laplacian)
equationOfState:
  model: tait               # p = k1((rho/rho0)^k2 - 1); not clamped with continuity
  c0: 25                    # speed of sound [m/s], about 10 sqrt(2 g H)
  exponent: 7               # k2
