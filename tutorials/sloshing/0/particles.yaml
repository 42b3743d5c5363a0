# Tank 1 m x 0.6 m, closed, water 0.3 m deep. First mode: k1 = pi/L, w1^2 = g k1 tanh(k1 h),
# w1 = 4.7638 rad/s (period 1.3189 s). The tank rolls about the centre of the still water
# surface, theta = 3 deg sin(w1 t), and the sloshing builds up at resonance.
water:
  type: fluid
  initialPressure: hydrostatic   # start at rest: p = rho0 g (0.3 m - y)
  shapes:
    - box: {min: [0, 0], max: [1, 0.3]}
tank:
  type: wall
  condition: noSlip
  motion:
    origin: [0.5, 0.3]
    rotation: {amplitude: 3, omega: 4.7638, phase: 0}   # degrees, rad/s, degrees
    rampTime: 1.3189        # one period of smooth start (half-cosine), no jolt at t = 0
  shapes:
    - boxWalls: {min: [0, 0], max: [1, 0.6]}
