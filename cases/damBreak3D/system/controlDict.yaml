# SPHERIC benchmark test 2 (Kleefsman et al. 2005): a 3D dam break onto a box.
application: sphFoam
startTime: 0
endTime: 2
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
writeControl: adjustableRunTime
writeInterval: 0.05
