rho0: 1000                  # [kg/m^3]
nu: 1.0e-6                  # [m^2/s]
equationOfState:
  model: tait
  c0: 25                    # above 10 sqrt(2 g h) = 20.3 m/s
  exponent: 7
