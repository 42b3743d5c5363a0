# Render the damBreak tutorial's output as ParaView opens it: load <case>.pvd, colour the water
# by velocity magnitude, and save a PNG per chosen time. Run it in Debian 12's ParaView through
# bin/paraviewCheck (its own root beside the build, whose libvtk9-dev conflicts with paraview):
#   bin/paraviewCheck --pvbatch bin/renderDamBreak.py tutorials/damBreak docs/images [t ...]
# or with any ParaView's pvbatch: pvbatch bin/renderDamBreak.py tutorials/damBreak docs/images
import os
import sys

from paraview.simple import *

case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "tutorials/damBreak")
outdir = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else "docs/images")
times = [float(t) for t in sys.argv[3:]] or [0.0, 0.2, 0.4, 0.6]
os.makedirs(outdir, exist_ok=True)

pvd = os.path.join(case, os.path.basename(case) + ".pvd")
reader = PVDReader(FileName=pvd)
print("time steps:", reader.TimestepValues)
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [900, 900]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

water = ExtractBlock(Input=reader)
water.Selectors = ["/Root/water"]
walls = ExtractBlock(Input=reader)
walls.Selectors = ["/Root/walls"]

wd = Show(walls, view)
wd.SetRepresentationType("Points")
wd.PointSize = 3
ColorBy(wd, None)
wd.AmbientColor = wd.DiffuseColor = [0.45, 0.45, 0.45]

fd = Show(water, view)
fd.SetRepresentationType("Points")
fd.PointSize = 3
ColorBy(fd, ("POINTS", "velocity", "Magnitude"))
lut = GetColorTransferFunction("velocity")
lut.ApplyPreset("Cool to Warm", True)
lut.RescaleTransferFunction(0.0, 3.0)
bar = GetScalarBar(lut, view)
bar.Title = "|U| [m/s]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
fd.SetScalarBarVisibility(view, True)

text = Text()
td = Show(text, view)
td.Color = [0, 0, 0]
td.WindowLocation = "Upper Center"

view.CameraPosition = [0.292, 0.29, 2.0]
view.CameraFocalPoint = [0.292, 0.29, 0.0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.33

for t in times:
    view.ViewTime = t
    text.Text = "damBreak  t = %g s" % t
    Render(view)
    name = os.path.join(outdir, "damBreak_t%03d.png" % round(100 * t))
    SaveScreenshot(name, view, ImageResolution=[900, 900])
    print("wrote", name)
