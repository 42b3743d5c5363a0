# A 2D tank 1 m long, 0.3 m of water, rolled by 3 degrees at its first natural frequency.
application: sphFoam
startFrom: startTime
startTime: 0
endTime: 8                  # six periods of the first mode
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.05
writeFormat: binary
timePrecision: 6

functions:
  wallPressure:             # on both side walls, 5 cm above the floor, moving with the tank
    type: probes
    frame: tank
    writeControl: runTime
    writeInterval: 0.005
    fields: [p]
    probeLocations: [[0, 0.05], [1, 0.05]]
  gauges:                   # free-surface gauges 5 cm from each side wall, in the tank's frame
    type: surfaceElevation
    frame: tank
    writeControl: runTime
    writeInterval: 0.005
    locations: [[0.05, 0], [0.95, 0]]
  integrals:
    type: integrals
    writeControl: runTime
    writeInterval: 0.01
