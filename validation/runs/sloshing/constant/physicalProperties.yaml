# Water. SI units.
rho0: 1000                  # rest density [kg/m^3]
nu: 1.0e-6                  # kinematic viscosity [m^2/s] (used by viscosity model laplacian)
equationOfState:
  model: tait
  c0: 25                    # speed of sound [m/s]: above 10 sqrt(2 g h) = 24.3 m/s
  exponent: 7
