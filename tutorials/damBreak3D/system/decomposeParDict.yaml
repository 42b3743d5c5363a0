# The split of a parallel run (Allrun-parallel: mpirun -np 4 sphFoam -parallel), as OpenFOAM's
# decomposePar reads it; a serial run (Allrun) reads it only to report the split (-dry-run).
numberOfSubdomains: 4
method: hierarchical
hierarchicalCoeffs:
  n: [4, 1, 1]        # the tank is long in x: cuts across it leave the smallest halos
  order: xyz
maxImbalance: 0.1     # repartition when a subdomain's work exceeds the mean by 10 %
