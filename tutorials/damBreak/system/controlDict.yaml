# sphFoam run control (OpenFOAM's controlDict). Times in seconds.
application: sphFoam
startFrom: startTime        # startTime | latestTime
startTime: 0
endTime: 1
deltaT: 1.0e-5              # first time step; adjusted from then on
adjustTimeStep: yes
maxCo: 0.25                 # acoustic Courant number on the smoothing length
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime   # timeStep | runTime | adjustableRunTime
writeInterval: 0.05
writeFormat: binary         # binary (every ParaView) | ascii | appended (not Debian's ParaView)
writeCompression: on        # zlib: a half to a fifth of the size; off: faster writes
timePrecision: 6

# Run-time post-processing, written to postProcessing/<name>/<startTime>/.
functions:
  wallPressure:             # pressure and velocity at points on the walls
    type: probes
    writeControl: timeStep  # timeStep | runTime | writeTime
    writeInterval: 10
    fields: [p, U]
    # three on the right wall, where the surge hits, and one at the foot of the column
    probeLocations: [[0.584, 0.01], [0.584, 0.05], [0.584, 0.1], [0, 0.01]]
  surge:                    # the front along the floor, the column on the left wall
    type: damBreakFront
    writeControl: runTime
    writeInterval: 0.005
    origin: [0, 0]
    direction: [1, 0]
  gauges:                   # water depth near each side wall
    type: surfaceElevation
    writeControl: runTime
    writeInterval: 0.005
    locations: [[0.02, 0], [0.564, 0]]
  integrals:                # mass, energies, particle count, particles lost
    type: integrals
    writeControl: timeStep
    writeInterval: 10
