#!/usr/bin/python3
"""Write constant/water.csv: water 0.2 m deep in a 0.6 m tank, its surface tilted into the
first sloshing mode, eta = A cos(pi x / L), A = 15 mm, on the lattice of spacing 0.01 m."""
import math
import os

L, h, A, dp = 0.6, 0.2, 0.015, 0.01
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "constant", "water.csv"), "w") as out:
    out.write("x,y\n")
    for i in range(round(L / dp)):
        x = (i + 0.5) * dp
        surface = h + A * math.cos(math.pi * x / L)
        j = 0
        while (j + 0.5) * dp < surface:
            out.write("%.6g,%.6g\n" % (x, (j + 0.5) * dp))
            j += 1
