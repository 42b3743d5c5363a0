# A small 2D dam break declaring one of each function object, for bin/sphPlot's test
# (tests/testPlotting.py): every file under postProcessing/ must become a PNG.
application: sphFoam
startTime: 0
endTime: 0.2
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
writeControl: adjustableRunTime
writeInterval: 0.05

functions:
  wallPressure:             # p and U (vector columns) at two points
    type: probes
    writeControl: timeStep
    writeInterval: 10
    fields: [p, U]
    probeLocations: [[0.01, 0.005], [0.195, 0.005]]
  gauges:
    type: surfaceElevation
    writeControl: runTime
    writeInterval: 0.005
    locations: [[0.01, 0], [0.1, 0]]
  surge:
    type: damBreakFront
    writeControl: runTime
    writeInterval: 0.005
    origin: [0, 0]
    direction: [1, 0]
  integrals:
    type: integrals
    writeControl: timeStep
    writeInterval: 10
  wallForce:
    type: forces
    writeControl: timeStep
    writeInterval: 10
    patches: [walls]
    CofR: [0.1, 0]
