# Martin & Moyce (1952) dam break: the surge front along a dry floor, to T = t sqrt(2g/a) = 4.
application: sphFoam
startTime: 0
endTime: 0.35
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
writeControl: adjustableRunTime
writeInterval: 0.01

functions:
  surge:                    # the front along the floor and the column on the left wall
    type: damBreakFront
    writeControl: runTime
    writeInterval: 0.002
    origin: [0, 0]
    direction: [1, 0]
