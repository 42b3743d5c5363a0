# OpenFOAM's sloshingTank2D: a 40 m tank, 10 m of water, 40 s of SDA ship motion.
application: sphFoam
startFrom: startTime
startTime: 0
endTime: 40                 # as OpenFOAM's
deltaT: 1.0e-4              # first time step; adjusted from then on
adjustTimeStep: yes
maxCo: 0.25                 # acoustic: dt = 0.25 h_s / (c0 + |U|max), 3.3e-4 to 5e-4 s
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.1
writeFormat: binary
timePrecision: 6

functions:
  probes:                   # OpenFOAM's (0 +-9.95 19.77): under the lid, moving with the tank
    type: probes
    frame: tank
    writeControl: runTime
    writeInterval: 0.01
    fields: [p]
    probeLocations: [[-9.95, 19.77], [9.95, 19.77]]
  gauges:                   # the water's depth along the tank's "up" 2 m from each side wall
    type: surfaceElevation
    frame: tank
    writeControl: runTime
    writeInterval: 0.01
    locations: [[-18, -10], [18, -10]]
  tankForces:               # the water's force on the tank and its moment about the roll centre
    type: forces
    patches: [tank]
    CofR: [0, 0]
    frame: tank
    writeControl: runTime
    writeInterval: 0.01
  integrals:                # mass, energies, particle count, particles lost
    type: integrals
    writeControl: runTime
    writeInterval: 0.05
