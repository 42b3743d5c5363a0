# A 2D tank of water at rest: it must settle to p = rho0 g (H - y), with no particle leaving.
application: sphFoam
startTime: 0
endTime: 6
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
writeControl: adjustableRunTime
writeInterval: 0.1

functions:
  bottomPressure:           # the pressure 5 mm above the floor, mid-tank
    type: probes
    writeControl: runTime
    writeInterval: 0.01
    fields: [p]
    probeLocations: [[0.2, 0.005]]
  integrals:
    type: integrals
    writeControl: runTime
    writeInterval: 0.01
