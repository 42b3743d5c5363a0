#!/usr/bin/env python3
"""Write sloshingTank2D.stl: the tank of OpenFOAM's sloshingTank2D tutorial as a closed ASCII STL.

The outline, in sphFoam's x-y plane (x = OpenFOAM's y, y = OpenFOAM's z), is a 40 m wide tank
from y = -10 m to 20 m with a lower chamfer of 5 m and an upper one of 10 m, both at 45 degrees.
It is extruded 1 m along z (z from -0.5 to 0.5) and capped, so that the surface is closed: a 2D
case cuts it at the middle of its z extent and uses that outline.

Make your own the same way: change `outline` (counter-clockwise or clockwise, any polygon
without crossings; a non-convex one is triangulated too), run this script with a Python that
has VTK (Debian: /usr/bin/python3 with python3-vtk9; or pip install vtk), and point
0/particles.yaml at the file. Usage: makeTank.py [OUT.stl] (default: sloshingTank2D.stl beside
this script).
"""
import os
import sys

import vtk

outline = [(-20, -5), (-15, -10), (15, -10), (20, -5), (20, 10), (10, 20), (-10, 20), (-20, 10)]
depth = 1.0  # along z, centred on z = 0

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "sloshingTank2D.stl")

# The outline as one polygon at z = -depth/2.
points = vtk.vtkPoints()
polygon = vtk.vtkPolygon()
polygon.GetPointIds().SetNumberOfIds(len(outline))
for i, (x, y) in enumerate(outline):
    points.InsertNextPoint(x, y, -0.5 * depth)
    polygon.GetPointIds().SetId(i, i)
cells = vtk.vtkCellArray()
cells.InsertNextCell(polygon)
section = vtk.vtkPolyData()
section.SetPoints(points)
section.SetPolys(cells)

# Swept along z, with both ends capped: a closed prism.
extrude = vtk.vtkLinearExtrusionFilter()
extrude.SetInputData(section)
extrude.SetExtrusionTypeToVectorExtrusion()
extrude.SetVector(0, 0, 1)
extrude.SetScaleFactor(depth)
extrude.CappingOn()

# STL holds triangles only; each facet's normal (from its corners' order) points out of the tank.
triangles = vtk.vtkTriangleFilter()
triangles.SetInputConnection(extrude.GetOutputPort())
outward = vtk.vtkPolyDataNormals()
outward.SetInputConnection(triangles.GetOutputPort())
outward.ConsistencyOn()
outward.AutoOrientNormalsOn()
outward.SplittingOff()

writer = vtk.vtkSTLWriter()
writer.SetInputConnection(outward.GetOutputPort())
writer.SetHeader("sloshingTank2D: OpenFOAM's tank, 40 m x 30 m, 1 m deep (makeTank.py)")
writer.SetFileTypeToASCII()
writer.SetFileName(out)
writer.Write()
triangles.Update()
print("%s: %d triangles" % (out, triangles.GetOutput().GetNumberOfPolys()))
