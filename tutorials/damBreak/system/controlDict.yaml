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
writeFormat: binary         # ascii | binary
timePrecision: 6
