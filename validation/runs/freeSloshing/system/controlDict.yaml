# Free sloshing: the first mode released from rest; its period against linear theory,
# T1 = 2 pi / w1, w1^2 = g k1 tanh(k1 h), k1 = pi / L: 0.9927 s for L = 0.6 m, h = 0.2 m.
application: sphFoam
startTime: 0
endTime: 4
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
writeControl: adjustableRunTime
writeInterval: 0.1

functions:
  gauges:                   # 5 cm from each side wall
    type: surfaceElevation
    writeControl: runTime
    writeInterval: 0.005
    locations: [[0.05, 0], [0.55, 0]]
  integrals:
    type: integrals
    writeControl: runTime
    writeInterval: 0.01
