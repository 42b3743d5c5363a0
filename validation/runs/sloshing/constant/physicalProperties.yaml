# Water. SI units.
rho0: 1000                  # rest density [kg/m^3]
nu: 1.0e-6                  # kinematic viscosity [m^2/s] (used by viscosity model laplacian)
equationOfState:
  model: tait
  c0: 20                    # speed of sound [m/s]: 10 x the largest sloshing velocities
  exponent: 7
