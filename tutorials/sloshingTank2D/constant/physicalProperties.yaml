# Water. SI units.
rho0: 1000                  # rest density [kg/m^3]
nu: 1.0e-6                  # kinematic viscosity [m^2/s] (viscosity models laplacian, morris)
equationOfState:
  model: tait
  # Speed of sound [m/s]: 10 times the walls' fastest speed. The SDA roll is 12.5-13 degrees at a
  # period Tp_i that falls from 1.97 s to 1.29 s over the 40 s, so the tank turns at up to
  # 0.72 rad/s at the start and 1.05 rad/s at the end: its walls, 20-22 m from the roll centre,
  # move at 14-24 m/s, and the water beside them as fast (10 sqrt(2 g H) = 140 m/s for the
  # 10 m of water is less). Measured over the 40 s (Allrun, 400 writes): 99 % of the water
  # below 18-25 m/s (the median write, rising with the roll's frequency), below 48 m/s at the
  # hardest slam; the jets where a cavity closes against a wall reach 35 m/s (median write)
  # to 100 m/s (the worst) for a moment, too few and too brief to size c0 on (c0 = 1000 m/s
  # would take 4 times as long); compression 1-3 % (median write), 15 % at the hardest slams.
  c0: 250
  exponent: 7
