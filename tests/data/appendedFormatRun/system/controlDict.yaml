# A small tank of water at rest whose time directories 0 and 0.02 were written by sphFoam at
# commit 4280ff8, when writeFormat binary meant raw appended data (<AppendedData
# encoding="raw">). tests/testVtkFormats.cpp restarts from them: old runs must go on.
application: sphFoam
startFrom: latestTime
startTime: 0
endTime: 0.04
deltaT: 1.0e-5
adjustTimeStep: yes
maxCo: 0.25
writeControl: adjustableRunTime
writeInterval: 0.02
