# sphFoam run control (OpenFOAM's controlDict). Times in seconds.
application: sphFoam
startFrom: startTime        # startTime | latestTime
startTime: 0
endTime: 2
deltaT: 1.0e-5              # first time step; adjusted from then on
adjustTimeStep: yes
maxCo: 0.25                 # acoustic Courant number on the smoothing length
writeControl: adjustableRunTime
writeInterval: 0.05
timePrecision: 6

# Run-time post-processing, written to postProcessing/<name>/<startTime>/. The box's own
# state (centre, orientation, velocities, force and moment, the contacts' force) is written at
# every step to postProcessing/box/0/rigidBody.dat.
functions:
  boxForce:                 # the water's force on the box (its rigidBody.dat has it too)
    type: forces
    writeControl: timeStep
    writeInterval: 10
    patches: [box]
    CofR: [0.55, 0.05]
  surge:                    # the front along the floor
    type: damBreakFront
    writeControl: runTime
    writeInterval: 0.005
    origin: [0, 0]
    direction: [1, 0]
