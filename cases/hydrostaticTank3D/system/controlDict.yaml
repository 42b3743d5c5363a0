# A 3D tank of water at rest: it must settle to p = rho0 g (H - z), with no particle leaving.
application: sphFoam
startTime: 0
endTime: 2.5
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
writeControl: adjustableRunTime
writeInterval: 0.1
