rho0: 1000                  # [kg/m^3]
nu: 1.0e-6                  # [m^2/s]
equationOfState:
  model: tait
  c0: 20                    # about 10 sqrt(2 g h)
  exponent: 7
